// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECOptions
 * @brief   the option codes shared by every DEC filter, the complex and the ParaView plugin
 *
 * vtkDECOptions holds only enums (as vtkDataObject holds the attribute
 * enums): each meaning has exactly one integer code, whichever filter or
 * property uses it, and the Plugin XML EnumerationDomains use the same codes.
 * The per-class names (vtkDECComplex::Barycentric,
 * vtkDECLaplacian::MASS_MIXED, vtkDECHodgeDecomposition::BARYCENTRIC,
 * vtkDECCurl::COTAN, ...) are aliases of these values.
 *
 * Geometry (which dual, which mass, which *1):
 *
 * | code | name          | DualType | Mass | Formulation            |
 * |------|---------------|----------|------|------------------------|
 * | 0    | Barycentric   | yes      | yes  | yes (BARYCENTRIC_DEC)  |
 * | 1    | Circumcentric | yes      | yes  | yes (COTAN, default)   |
 * | 2    | Incentric     | yes      | no   | no                     |
 * | 3    | Mixed         | no       | yes  | no                     |
 *
 * Formulation is the dual whose *1 builds the stiffness d0^T *1 d0: the cotan
 * formulation is the circumcentric *1, the barycentric DEC the barycentric *1.
 * A setter refuses a code its property does not list (warning, the property
 * keeps its value).
 *
 * Boundary conditions, output locations and linear solvers are shared the same way
 * (Neumann 0, Dirichlet 1, Average 2; Triangles 0, Vertices 1, Both 2; Automatic 0,
 * Direct 1, Iterative 2).
 *
 * The meaning of each choice (where the dual vertex sits, what the masses
 * are) is stated once in docs/conventions.md.
 *
 * @sa vtkDECComplex
 */

#ifndef vtkDECOptions_h
#define vtkDECOptions_h

#include "DECCoreModule.h" // For export macro
#include "vtkObject.h"

class DECCORE_EXPORT vtkDECOptions : public vtkObject
{
public:
  static vtkDECOptions* New();
  vtkTypeMacro(vtkDECOptions, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Dual geometry: DualType, Mass and Formulation codes (one code per meaning).
  enum Geometries
  {
    Barycentric = 0,   ///< dual vertex at the barycenter; mass = one third of each triangle
    Circumcentric = 1, ///< dual vertex at the circumcenter (signed Voronoi); the cotan *1
    Incentric = 2,     ///< dual vertex at the incenter (DualType only)
    Mixed = 3          ///< Voronoi area clamped on obtuse triangles, Meyer 2003 (Mass only)
  };

  /// Boundary conditions of the solvers (each filter documents which it accepts).
  enum BoundaryConditions
  {
    Neumann = 0,
    Dirichlet = 1,
    Average = 2
  };

  /// How a solver filter solves its linear systems (LinearSolver property).
  enum LinearSolvers
  {
    AutomaticSolver = 0, ///< conjugate gradients where predicted cheaper, a factorization otherwise
    DirectSolver = 1,    ///< sparse Cholesky (CHOLMOD), factored once and reused
    IterativeSolver = 2  ///< Jacobi-preconditioned conjugate gradients (well-conditioned systems)
  };

  /// Where a vector-calculus filter writes its result.
  enum Locations
  {
    Triangles = 0, ///< cell data of the triangles
    Vertices = 1,  ///< point data
    Both = 2
  };

  /// "Barycentric", "Circumcentric", "Incentric", "Mixed"; "Unknown" otherwise.
  static const char* GetGeometryName(int code);

  /// True when code is a DualType (Barycentric, Circumcentric, Incentric).
  static bool IsDualType(int code);
  /// True when code is a Mass (Barycentric, Circumcentric, Mixed).
  static bool IsMass(int code);
  /// True when code is a Formulation (Barycentric, Circumcentric).
  static bool IsFormulation(int code);

protected:
  vtkDECOptions() = default;
  ~vtkDECOptions() override = default;

private:
  vtkDECOptions(const vtkDECOptions&) = delete;
  void operator=(const vtkDECOptions&) = delete;
};

#endif
