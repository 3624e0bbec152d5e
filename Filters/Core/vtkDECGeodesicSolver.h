// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECGeodesicSolver
 * @brief   the heat method for geodesic distance (Crane et al. 2013), factored once and
 *          solved for many source sets
 *
 * Private to DEC::Core (not wrapped, Eigen); the solver of vtkDECGeodesicDistance, usable
 * outside the pipeline. Heat (M + t K) u = M u0 from the sources, in underflow-free rescaled
 * pieces; X = -grad u / |grad u| per triangle; Poisson K phi = -div X with one vertex pinned
 * per component and phi shifted to 0 at its source, or phi = 0 held at every source when a
 * component has several. The operator is that of the triangulation (the intrinsic Delaunay
 * one with IntrinsicDelaunay, the mesh's own otherwise; cotangents from edge lengths). See
 * vtkDECGeodesicDistance.h for the maths and the boundary conditions.
 *
 * The mesh-dependent pieces (cotangents, layouts, unknowns) are kept between calls while the
 * complex and the options are unchanged; the factors come from vtkDECFactorizationCache and
 * are held by this object. The Poisson factor, known from the sources alone, is made on a
 * second thread while the heat is factored and solved. Nothing here warns: Result says what a filter may tell its user.
 */

#ifndef vtkDECGeodesicSolver_h
#define vtkDECGeodesicSolver_h

#include "DECCoreModule.h" // For export macro

#include "vtkType.h"

#include <Eigen/Dense>

#include <functional>
#include <memory>
#include <string>
#include <vector>

class vtkDECComplex;

class DECCORE_EXPORT vtkDECGeodesicSolver
{
public:
  enum class BoundaryType
  {
    Neumann = 0,
    Dirichlet = 1,
    Average = 2 ///< the mean of the Neumann and Dirichlet heat
  };
  struct Options
  {
    double TimeFactor = 1.0; ///< t = TimeFactor h^2, h the mean edge length
    BoundaryType Boundary = BoundaryType::Average;
    bool IntrinsicDelaunay = true;
    bool AvoidUnderflow = true;
  };
  struct Result
  {
    Eigen::MatrixXd Distance;      ///< V x 1; NaN on components without a source
    int Factorizations = 0;        ///< factorizations this call had to do
    int HeatSolves = 0;
    vtkIdType Clamped = 0;         ///< points whose negative phi was clamped to 0
    vtkIdType Orphans = 0;         ///< points of components without a source
    vtkIdType Unresolved = 0;      ///< triangles of components with a source that got no heat
    vtkIdType Flips = 0;           ///< intrinsic Delaunay edge flips
    vtkIdType NegativeWeights = 0; ///< negative cotan weights (plain operator only)
    bool Aborted = false;          ///< `progress` asked to stop
  };

  vtkDECGeodesicSolver();
  ~vtkDECGeodesicSolver();

  /**
   * The distance from the vertices with isSource[v] != 0 (referenced vertices, at least one).
   * `progress` gets the fraction done and returns false to stop. False with `error`.
   */
  bool Compute(vtkDECComplex* complex, const Options& options,
    const std::vector<unsigned char>& isSource, const std::function<bool(double)>& progress,
    Result& result, std::string& error);

  /**
   * One triangle of the heat method: X = -grad u / |grad u| from the heat `value` at its
   * corners in its 2-D layout `p` (corner k at p[2k], p[2k+1]), and what the divergence of X
   * gets at each corner (`cot`: the corner cotangents), added to `divergence`. False, and
   * nothing added, where grad u is 0. Shared with the distributed solver.
   */
  static bool AddUnitGradientDivergence(
    const double* p, const double* cot, const double value[3], double divergence[3]);

private:
  struct Internals;
  std::unique_ptr<Internals> Cache;
};

#endif
// VTK-HeaderTest-Exclude: vtkDECGeodesicSolver.h
