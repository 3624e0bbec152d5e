// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECTopology
 * @brief   topology and triangle-quality analysis of a triangle mesh
 *
 * vtkDECTopology tells what a triangle mesh is before any DEC operator is
 * trusted on it: its counts and Euler characteristic, connected components,
 * boundary loops, genus and Betti numbers, manifoldness and orientability, and
 * the triangle and edge quality that decides whether the cotan Laplacian is a
 * positive-weight (M-matrix) operator. The output is a shallow copy of the
 * input with the arrays below added. Everything is computed on the complex of
 * vtkDECComplex (same vertices, edges and triangles, see docs/conventions.md), in
 * time near-linear in the mesh size.
 *
 * Definitions (V = referenced vertices, i.e. used by a triangle; isolated
 * points are reported but belong to no component):
 * - Components: vertices connected through edges (a bow-tie vertex joins its
 *   pieces), union-find. Per component c: chi_c = V_c - E_c + F_c and b_c, its
 *   boundary loops.
 * - Boundary loops: connected pieces of the graph of boundary edges (edges
 *   with exactly one triangle); a loop through a bow-tie vertex counts once.
 * - Manifold: no edge with more than two triangles (edge-manifold) and no
 *   vertex whose triangles form more than one fan (vertex-manifold; fans are
 *   the groups of the vertex's triangles connected through shared edges).
 * - Orientable: decided from the connectivity, not from the stored vertex
 *   order: every triangle gets a flip bit such that every edge with exactly
 *   two triangles is crossed in opposite directions once the flips are
 *   applied (a union-find over the triangles whose parity bit is the relative
 *   flip); a contradiction (an odd cycle) makes the component non-orientable.
 *   Edges with more than two triangles impose no constraint.
 *   IsConsistentlyOriented tells whether the stored orientation
 *   already is such a choice: no directed edge (i -> j) occurs in two
 *   triangles (an edge with more than two triangles always conflicts).
 * - Genus: the sum over components of (2 - chi_c - b_c) / 2, defined only when
 *   the mesh is manifold (edges and vertices) and orientable; otherwise -1 and
 *   the summary says "genus n/a" with the reason. (The shared test meshes'
 *   SOURCES.md also asks for a consistent stored orientation; here the stored
 *   orientation does not matter, IsConsistentlyOriented reports it.)
 * - Betti numbers over the rationals, b_k = dim H_k(mesh; Q), the numbers that
 *   the ranks of the exterior derivatives give: b0 = V - rank d0, b1 = E -
 *   rank d0 - rank d1, b2 = F - rank d1. They are computed without
 *   factorizing d0 or d1: rank d0 = V - (number of components) exactly (d0 is
 *   the incidence matrix of the edge graph), so b0 = components; b2 = dim ker
 *   boundary2, the dimension of the space of 2-cycles (weights on triangles
 *   whose boundary cancels), found by (1) peeling: a triangle on an edge that
 *   has only one remaining triangle has weight 0 in every cycle, so it is
 *   removed, repeatedly; (2) the remaining triangles joined through edges with
 *   exactly two remaining triangles form patches whose weights are one value
 *   times a fixed sign per triangle (the parity union-find again), and a patch
 *   whose signs contradict (a Moebius band or Klein bottle in it) must have
 *   weight 0 and is removed, then back to (1); (3) edges with three or more
 *   remaining triangles give one linear equation each in the patch values;
 *   b2 = patches - rank of that small integer system, computed by sparse
 *   Gaussian elimination modulo two 31-bit primes, keeping the larger rank
 *   (the rank modulo p is the rational rank r unless p divides every r x r
 *   minor, so this is exact unless both primes do).
 *   Finally b1 = b0 + b2 - chi (Euler-Poincare), i.e. E - rank d0 - rank d1.
 *   For a surface (manifold, possibly with boundary) step (3) is empty and
 *   b2 is the number of closed orientable components. The elimination in step
 *   (3) is abandoned after MaximumRankWork elementary operations: b1 and b2
 *   are then -1 and a warning says so.
 * - Valence: number of edges at a vertex. Regular (IsRegular 1): valence 6 at
 *   an interior vertex, 4 at a boundary vertex, the valence of a regular
 *   triangulation of the plane and half-plane; isolated points are not
 *   regular.
 * - Obtuse triangle: a corner whose cotangent is below -1e-12 (angle above
 *   90 degrees); well-centered: every corner's cotangent above 1e-12 (all
 *   angles below 90 degrees, the circumcenter strictly inside); a right
 *   triangle (|cot| <= 1e-12, within 6e-11 degrees of 90) is neither, so that
 *   rounding does not decide for rectangles split along a diagonal. Angles
 *   come from atan2 (accurate for needles), in degrees in the arrays.
 * - Cotan weight of edge e: (1/2) sum over its triangles of the cotangent of
 *   the angle opposite e, i.e. (cot a + cot b) / 2 inside, cot a / 2 on the
 *   boundary: the circumcentric Hodge star *1 and minus the off-diagonal entry
 *   of the cotan Laplacian. CotanWeightSign is its sign, 0 for |weight| <=
 *   1e-12 (the weight is dimensionless; a cocircular pair of triangles, e.g. a
 *   rectangle's diagonal, has weight 0 up to rounding). Locally Delaunay: sign
 *   >= 0, i.e. a + b <= 180 degrees for an edge with two triangles and a <= 90
 *   degrees on the boundary. "Non-Delaunay interior edges" counts edges with
 *   two triangles and a negative sign (the count of the shared test meshes'
 *   SOURCES.md, which it reproduces).
 * - Zero-area triangles (the test of vtkDECComplex: area <= 1e-12 times the
 *   squared longest edge) have no cotangents: the edges touching them get
 *   CotanWeight 0 and CotanWeightSign 0, their local Delaunay flag comes from
 *   the angles (a + b <= 180, a <= 90 degrees; 0 on an edge with more than two
 *   triangles), they are neither obtuse nor well-centered unless an angle says
 *   so, and a warning names the first one. AngleRange (and the summary) is
 *   the smallest and largest corner angle over all triangles, zero-area ones
 *   included: their angles are about 0, 0 and 180 degrees (exactly so for
 *   collinear corners), so a needle gives a range reaching 180.
 *
 * Output arrays (added to the shallow copy of the input):
 * - point data: "Valence" (int), "IsRegular", "IsBoundary" (on an edge with
 *   one triangle), "IsNonManifold" (more than one fan, or on an edge with more
 *   than two triangles) (unsigned char 0/1), "ComponentId" (int, -1 for
 *   isolated points);
 * - cell data of the triangles (verts and lines get 0, ComponentId -1):
 *   "IsObtuse", "IsWellCentered" (unsigned char), "MinimumAngle",
 *   "MaximumAngle" (degrees), "Area" (marked as a primal 2-form),
 *   "ComponentId";
 * - field data with E tuples in DECEdges order (DECEdges is added):
 *   "EdgeIsBoundary", "EdgeIsNonManifold", "EdgeIsOrientationConflict",
 *   "EdgeIsLocallyDelaunay" (unsigned char), "CotanWeight" (double),
 *   "CotanWeightSign" (signed char -1, 0, +1). They are not marked as forms
 *   (flags and weights are not integrated quantities); vtkDECEdgeMesh shows
 *   them on the edges;
 * - field data with one tuple each: "NumberOfVertices" (referenced),
 *   "NumberOfIsolatedVertices", "NumberOfEdges", "NumberOfTriangles",
 *   "EulerCharacteristic", "NumberOfComponents", "BoundaryLoops",
 *   "NumberOfBoundaryEdges", "NumberOfNonManifoldEdges",
 *   "NumberOfNonManifoldVertices" (IsNonManifold points), "Genus" (-1: n/a),
 *   "BettiNumbers" (3 components b0, b1, b2), "NumberOfOrientationConflicts"
 *   (directed edges that occur more than once), "NumberOfDegenerateTriangles",
 *   "NumberOfObtuseTriangles", "NumberOfNonDelaunayEdges",
 *   "NumberOfNonDelaunayInteriorEdges" (vtkIdType); "IsManifold",
 *   "IsOrientable", "IsConsistentlyOriented" (int 0/1); "MeanValence" (2E / V)
 *   and "AngleRange" (2 components Minimum, Maximum: the extreme corner
 *   angles over all triangles, in degrees) (double); "Summary", a
 *   vtkStringArray holding one multi-line human-readable text, which
 *   ParaView's Information panel lists with the field arrays.
 * Arrays of these names already on the input are replaced.
 *
 * Output port 1 ("Summary"): a vtkTable of those one-tuple numbers, one row
 * each (BettiNumbers and AngleRange one row per component), columns
 * "Quantity" and "Value": ParaView shows it in a spreadsheet view, where χ,
 * genus and the Betti numbers are seen at a glance.
 *
 * Bad input: triangle strips, non-triangle polys, out-of-range ids and NaN
 * points are errors; an input without polys gives the shallow copy and a
 * warning. Non-manifold meshes, zero-area triangles and isolated points are
 * analysed (that is the point of the filter), with the warnings of the other
 * DEC filters about isolated points and non-manifold edges, and one naming the
 * first zero-area triangle.
 *
 * @sa vtkDECEdgeMesh vtkDECComplex vtkDECAngleDefect
 */

#ifndef vtkDECTopology_h
#define vtkDECTopology_h

#include "DECFiltersModule.h" // For export macro
#include "vtkDECAlgorithm.h"

class DECFILTERS_EXPORT vtkDECTopology : public vtkDECAlgorithm
{
public:
  static vtkDECTopology* New();
  vtkTypeMacro(vtkDECTopology, vtkDECAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Budget of elementary operations for the exact rank computation on the
   * triangles joined at non-manifold edges (step (3) of the Betti numbers).
   * When it is exceeded b1 and b2 are reported as -1 with a warning. Surfaces
   * need no work. Default 100000000 (about a second).
   */
  virtual void SetMaximumRankWork(vtkIdType value); // clamped to [0, VTK_ID_MAX] with a warning
  vtkGetMacro(MaximumRankWork, vtkIdType);
  ///@}

protected:
  /// The Betti numbers are global: gathered to one rank on a split mesh (see vtkDECAlgorithm).
  bool SolvesGlobally() override { return true; }
  const char* GatherReason() override
  {
    return "the Betti numbers and the summary are computed on the whole mesh (not yet reduced "
           "over the pieces)";
  }
  vtkDECTopology();
  /// Port 1: the summary table (vtkTable).
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  ~vtkDECTopology() override = default;

  int Execute(vtkDECExecution& execution) override;
  // Topology needs no metric; zero-area triangles are reported, not refused.
  bool NeedsMetric() override { return false; }
  bool ReadsInputForm() override { return false; }

  vtkIdType MaximumRankWork = 100000000;

private:
  vtkDECTopology(const vtkDECTopology&) = delete;
  void operator=(const vtkDECTopology&) = delete;
};

#endif
