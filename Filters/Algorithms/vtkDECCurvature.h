// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECCurvature
 * @brief   discrete mean, Gaussian and principal curvatures of a triangle mesh
 *
 * Point arrays (pointwise values, primal 0-forms, in 1/length or 1/length^2):
 *
 * - "MeanCurvatureNormal" (3 components): Hn = -(1/2) Delta x, the cotan
 *   Laplacian of the coordinates (Delta = -M^-1 d0^T *1 d0 with the
 *   circumcentric *1, weights (cot a + cot b)/2, and the lumped mass M chosen by
 *   Mass; the analyst's sign, as vtkDECLaplacian). On a smooth surface
 *   Delta x = -2 H n, so this is the mean curvature times the unit normal.
 * - "MeanCurvature": H = <Hn, n_v>, with n_v the unit area-weighted vertex
 *   normal (the sum of the triangles' cross products (b - a) x (c - a), i.e.
 *   the normals the triangles' vertex order gives). The sign therefore follows
 *   the orientation: a sphere of radius r whose triangles are oriented outward
 *   has H = +1/r, the same sphere oriented inward has H = -1/r (and Hn is the
 *   same vector in both cases: it points away from the centre of a sphere,
 *   i.e. it is minus half the "mean curvature vector" Delta x, which points
 *   towards the centre). H is the mean of the principal curvatures
 *   (not their sum). Projecting onto n_v discards the tangential part that Hn
 *   has on irregular meshes. A vertex whose normal sum is zero gets H = 0.
 * - "GaussianCurvature": K = angle defect / M (one definition with
 *   vtkDECAngleDefect's GaussianCurvature, whose area is its DualType's *0:
 *   Mass Barycentric or Circumcentric gives the same number as that DualType
 *   at every computed vertex; see docs/conventions.md), with the angle defect of
 *   vtkDECAngleDefect: 2 pi - sum(theta) - (pi/2) sum over the incident edges
 *   of (2 - triangles at the edge), i.e. 2 pi - sum(theta) inside and
 *   pi - sum(theta) at a manifold boundary vertex, and the same mass M as H
 *   (default Mixed, whereas vtkDECAngleDefect defaults to Barycentric). The
 *   sign of K does not depend on the orientation. Wherever M > 0,
 *   K M is the angle defect, so sum(K M) = 2 pi chi exactly (up to rounding)
 *   on every mesh (discrete Gauss-Bonnet) with the values computed (on a
 *   mesh with boundary this needs BOUNDARY_COMPUTE: the other modes replace
 *   the boundary vertices' values).
 * - "PrincipalCurvature1", "PrincipalCurvature2": kappa1,2 = H +- sqrt(max(H^2
 *   - K, 0)), so kappa1 >= kappa2 and kappa1 + kappa2 = 2 H always. The
 *   discrete H and K are independent estimates, so H^2 - K may come out
 *   slightly negative where the surface is umbilic (a sphere: H^2 = K) and is
 *   then clamped to 0 (kappa1 = kappa2 = H; kappa1 kappa2 = H^2 != K there).
 *   A vertex where max(H^2, |K|) <= 1e-10 / (mean edge length)^2 is flat up
 *   to rounding: there H^2 - K is taken as 0 whatever its sign (so that the
 *   square root does not turn rounding noise of 1e-16 into 1e-8), and it is
 *   not counted as clamped. (Curvature radii above 1e5 mean edge lengths are
 *   below this floor.)
 *   The field data array "NumberOfClampedVertices" counts the vertices where
 *   H^2 - K < 0 (among the vertices whose values are computed, i.e. the
 *   interior ones unless BoundaryHandling is BOUNDARY_COMPUTE), and
 *   "MaximumClampedAmount" holds the largest relative clamp
 *   (K - H^2) / max(H^2, |K|) over them (0 when none). The clamp is a
 *   routine part of the estimator (H^2 - K of a discrete surface is noise
 *   of both signs wherever k1 is close to k2, and the relative amount is
 *   large wherever both are small, as on the flat parts of a real model), so
 *   by default it is never a warning: ClampWarningTolerance defaults to 1,
 *   which no clamp exceeds (the relative amount is at most 1). Set it below
 *   1 (e.g. 0.1) to be warned when an interior vertex is clamped by more
 *   than that; boundary vertices (BOUNDARY_COMPUTE: a flat polygon's corner
 *   has H = 0 < K) never warn.
 * - "IsBoundary" (unsigned char): 1 on the vertices of boundary edges.
 *
 * MeanCurvature is the active scalars, MeanCurvatureNormal the active vectors.
 *
 * Boundary vertices: their dual cell is cut by the boundary, so the values
 * computed there are not curvatures of the surface: the angle defect
 * pi - sum(theta) is the integral of K over the half cell plus the geodesic
 * curvature of the boundary integrated along the cell's piece of it (only a
 * geodesic boundary, such as a hemisphere's equator, leaves K right), and the
 * cotan Laplacian of x at a boundary vertex is dominated by the boundary
 * terms, not the surface's curvature. BoundaryHandling chooses what the four
 * curvature arrays and MeanCurvatureNormal hold there:
 * - BOUNDARY_INTERIOR_AVERAGE (default): the average of the values at the
 *   interior vertices that share an edge with it (each array averaged on its
 *   own, so kappa1 >= kappa2 and kappa1 + kappa2 = 2 H still hold; K is not
 *   kappa1 kappa2 there); 0 where there are none.
 * - BOUNDARY_COMPUTE: the values computed by the formulas above (useful to
 *   study the boundary terms; Gauss-Bonnet sum(K M) = 2 pi chi holds with them).
 * - BOUNDARY_ZERO: 0.
 * - BOUNDARY_NAN: NaN, with a warning on every execution that gives NaNs.
 * Vertices of non-manifold edges are treated as interior (with the defect
 * correction above); AcquireComplex warns about such meshes.
 *
 * Accuracy (measured in Testing/Python/test_curvature.py, max error over the
 * vertices): on icospheres H, K, kappa1 and kappa2 converge at order 2 in h;
 * on the (u, v) grid torus at order 2 as well. On an icosphere scaled into an
 * ellipsoid the median and mean errors converge at order ~2, but the max
 * error stalls at ~5% at a fixed handful of vertices whose 1-ring is not
 * symmetric (the 12 valence-5 vertices, and a few of the first subdivision
 * levels): pointwise convergence of the cotan mean curvature and of the angle
 * defect needs (nearly) symmetric vertex rings.
 *
 * Points that no triangle uses get 0 everywhere. Meshes with a zero-area
 * triangle are refused (error). Where the mass is not positive (Circumcentric
 * on obtuse triangles) all values are set to 0 with a warning. A mesh with
 * negative cotan weights (non-Delaunay edges) gets one warning with their
 * count: the mean curvature normal is the standard cotan Laplacian of the
 * coordinates all the same (the intrinsic Delaunay triangulation does not
 * carry the embedding, so there is no IntrinsicDelaunay option here); only
 * remeshing the input removes them.
 *
 * @sa vtkDECLaplacian vtkDECAngleDefect
 */

#ifndef vtkDECCurvature_h
#define vtkDECCurvature_h

#include "DECFiltersModule.h" // For export macro
#include "vtkDECOptions.h" // For the option codes
#include "vtkDECAlgorithm.h"

class DECFILTERS_EXPORT vtkDECCurvature : public vtkDECAlgorithm
{
public:
  static vtkDECCurvature* New();
  vtkTypeMacro(vtkDECCurvature, vtkDECAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Mass codes: aliases of vtkDECOptions (Mixed is 3; 2, Incentric, is not a mass).
  enum MassTypes
  {
    MASS_BARYCENTRIC = vtkDECOptions::Barycentric,
    MASS_CIRCUMCENTRIC = vtkDECOptions::Circumcentric,
    MASS_MIXED = vtkDECOptions::Mixed
  };
  enum BoundaryHandlingTypes
  {
    BOUNDARY_INTERIOR_AVERAGE = 0,
    BOUNDARY_COMPUTE = 1,
    BOUNDARY_ZERO = 2,
    BOUNDARY_NAN = 3
  };

  ///@{
  /// Lumped mass (dual cell areas) dividing both the Laplacian of x and the
  /// angle defect. Default MASS_MIXED (Meyer et al. 2003; as vtkDECLaplacian).
  virtual void SetMass(int value); // MASS_BARYCENTRIC, MASS_CIRCUMCENTRIC or MASS_MIXED; else a warning, unchanged
  vtkGetMacro(Mass, int);
  void SetMassToBarycentric() { this->SetMass(MASS_BARYCENTRIC); }
  void SetMassToCircumcentric() { this->SetMass(MASS_CIRCUMCENTRIC); }
  void SetMassToMixed() { this->SetMass(MASS_MIXED); }
  ///@}

  ///@{
  /// What boundary vertices get (see the class documentation).
  /// Default BOUNDARY_INTERIOR_AVERAGE.
  virtual void SetBoundaryHandling(int value); // clamped to [BOUNDARY_INTERIOR_AVERAGE, BOUNDARY_NAN] with a warning
  vtkGetMacro(BoundaryHandling, int);
  void SetBoundaryHandlingToInteriorAverage() { this->SetBoundaryHandling(BOUNDARY_INTERIOR_AVERAGE); }
  void SetBoundaryHandlingToCompute() { this->SetBoundaryHandling(BOUNDARY_COMPUTE); }
  void SetBoundaryHandlingToZero() { this->SetBoundaryHandling(BOUNDARY_ZERO); }
  void SetBoundaryHandlingToNaN() { this->SetBoundaryHandling(BOUNDARY_NAN); }
  ///@}

  ///@{
  /// Relative clamp (K - H^2) / max(H^2, |K|) above which the clamping of
  /// H^2 - K to 0 is reported as a warning. Default 1 (never: the clamp is routine).
  virtual void SetClampWarningTolerance(double value); // clamped to [0.0, VTK_DOUBLE_MAX] with a warning
  vtkGetMacro(ClampWarningTolerance, double);
  ///@}

protected:
  vtkDECCurvature() = default;
  ~vtkDECCurvature() override = default;

  int Execute(vtkDECExecution& execution) override;
  bool ReadsInputForm() override { return false; }
  /// The shape operator at a vertex uses its neighbours' normals: two rings of ghosts.
  int GhostLevels() override { return 2; }

  int Mass = MASS_MIXED;
  int BoundaryHandling = BOUNDARY_INTERIOR_AVERAGE;
  double ClampWarningTolerance = 1.0;

private:
  vtkDECCurvature(const vtkDECCurvature&) = delete;
  void operator=(const vtkDECCurvature&) = delete;
};

#endif
