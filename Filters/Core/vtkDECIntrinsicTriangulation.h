// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECIntrinsicTriangulation
 * @brief   a triangulation given by connectivity and edge lengths only, with
 *          intrinsic Delaunay edge flips (Fisher, Springborn, Schroeder, Bobenko 2007)
 *
 * Private to DEC::Filters (not wrapped). Build() copies the triangles of a
 * vtkDECComplexPrivate and their edge lengths; with `flip` it then flips
 * every interior edge that is not locally Delaunay (cot a + cot b < 0, a and b
 * the angles opposite the edge, computed from the lengths alone) until none is
 * left. A flip replaces the diagonal (i, j) of the two triangles (k, i, j) and
 * (l, j, i) by (k, l), of the length of that diagonal in the two triangles laid
 * out flat. The surface metric does not change: the vertices, the total area
 * and every geodesic distance stay what they are; only the triangulation
 * used for the cotan weights changes, and on an intrinsic Delaunay
 * triangulation every cotan weight is non-negative (the stiffness is an
 * M-matrix, so heat stays positive and the discrete maximum principle holds).
 *
 * Representation: face, edge and length arrays, no vertex-pair lookup, so the
 * multi-edges (two edges between the same two vertices) that intrinsic
 * triangulations may contain are handled like any other edge. Edges are not
 * flipped (and are counted in SkippedFlips) when the flip is undefined in this
 * representation: both sides in the same triangle, both opposite corners at
 * the same vertex (the new edge would be a loop), the two triangles crossing
 * the edge the same way (inconsistent orientation), or an edge of a triangle
 * that touches a non-manifold edge. Boundary edges are never flipped.
 *
 * Each flip is O(1) and re-examines the four outer edges of its quad; in
 * practice the number of flips is a small multiple of the number of
 * non-Delaunay edges (and 0 on a Delaunay mesh such as the icosphere). A cap of
 * 100 E flips guards against floating-point cycling.
 */

#ifndef vtkDECIntrinsicDelaunay_h
#define vtkDECIntrinsicDelaunay_h

#include "DECCoreModule.h" // For export macro

#include "vtkDECComplexPrivate.h"
#include "vtkDECOptions.h" // For the mass codes

#include <array>
#include <mutex> // For the stiffness, assembled once
#include <vector>

class DECCORE_EXPORT vtkDECIntrinsicTriangulation
{
public:
  using SparseMatrix = vtkDECComplexPrivate::SparseMatrix;

  vtkIdType NumberOfVertices = 0;
  using Index = vtkDECComplexPrivate::Index;
  vtkDECComplexPrivate::Table<std::array<Index, 3>> Triangles; ///< vertex ids, oriented as the input
  vtkDECComplexPrivate::Table<std::array<Index, 3>> TriangleEdges; ///< edge k is opposite corner k
  vtkDECComplexPrivate::Table<std::array<Index, 2>> Edges; ///< endpoints (not sorted after flips)
  std::vector<double> EdgeLengths;
  vtkIdType Flips = 0;        ///< edge flips done
  vtkIdType SkippedFlips = 0; ///< non-Delaunay edges left because the flip is undefined here

  /// Copy `core`'s triangulation; with `flip`, make it intrinsic Delaunay.
  void Build(vtkDECComplexPrivate& core, bool flip);

  vtkIdType NumberOfTriangles() const { return static_cast<vtkIdType>(this->Triangles.size()); }

  /// Area of each triangle (Heron, in Kahan's stable form), computed by Build.
  const std::vector<double>& TriangleAreas() const { return this->Areas; }
  /// Cotangent of the angle at corner k of triangle t (index 3t + k), from the lengths
  /// (0 in a triangle of zero area), computed by Build.
  const std::vector<double>& CornerCotangents() const { return this->Cotangents; }
  /**
   * Cotan stiffness K = sum over edges of (cot a + cot b) / 2 (e_i - e_j)(e_i - e_j)^T, V x V.
   * Assembled on the first call and kept (thread-safe): every system built on
   * this triangulation (heat, Poisson, geodesic steps) shares it.
   */
  const SparseMatrix& Stiffness() const;
  /// Lumped mass on these triangles, a vtkDECOptions code: Barycentric, Circumcentric (signed Voronoi), Mixed.
  Eigen::VectorXd Mass(int massType) const;

  /// Triangle t laid out in the plane: corner 0 at the origin, corner 1 on +x.
  void Layout(vtkIdType t, double xy[3][2]) const;

  /// Kahan's stable Heron formula for the area of a triangle with side lengths a, b, c.
  static double HeronArea(double a, double b, double c);

private:
  /// The triangles, their edges and lengths; the flips.
  void Connect(vtkDECComplexPrivate& core, bool flip);

  std::vector<double> Areas;
  std::vector<double> Cotangents;
  mutable std::mutex StiffnessMutex;
  mutable bool StiffnessAssembled = false;
  mutable SparseMatrix StiffnessMatrix;
};

#endif
// VTK-HeaderTest-Exclude: vtkDECIntrinsicTriangulation.h
