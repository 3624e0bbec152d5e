// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECLaplaceSystem
 * @brief   the pieces of Delta = -M^-1 K: stiffness K, lumped mass M, and their restriction
 *          to a set of unknowns
 *
 * Private to DEC::Core (not wrapped, Eigen). Shared by the Laplacian, curvature, heat,
 * Poisson, geodesic and Hodge code:
 * - K = d0^T *1 d0 (V x V, symmetric positive semi-definite when the weights are
 *   non-negative, K 1 = 0), from the circumcentric *1 (cotan weights), the barycentric *1,
 *   or the cotan weights of the intrinsic Delaunay triangulation;
 * - M, the lumped mass (V values; 0 at isolated points): barycentric, signed circumcentric
 *   (Voronoi) or mixed (Meyer et al. 2003) dual areas.
 * On a volume complex (Dimension 3) K comes from the volume *1 (Cotan: the P1 stiffness)
 * and M is the volume *0 (barycentric or circumcentric dual volumes); IntrinsicDelaunay and
 * the Mixed mass are refused there.
 *
 * Nothing here warns: Build() returns counts (NegativeWeights, Flips) and the filters say
 * what they mean to a user.
 */

#ifndef vtkDECLaplaceSystem_h
#define vtkDECLaplaceSystem_h

#include "DECCoreModule.h" // For export macro

#include "vtkDECComplexPrivate.h"

#include <Eigen/Dense>

#include <string>
#include <vector>

class vtkDECLinearSolver;

/// The options that change K or M. The filters convert their properties into these once.
struct vtkDECLaplaceOptions
{
  enum class FormulationType
  {
    Cotan,         ///< circumcentric *1: cotan weights
    BarycentricDEC ///< *1 from barycentric duals
  };
  enum class MassType
  {
    Barycentric,
    Circumcentric, ///< signed Voronoi area (negative next to obtuse triangles)
    Mixed          ///< Meyer et al. 2003: Voronoi, clamped on obtuse triangles
  };
  FormulationType Formulation = FormulationType::Cotan;
  MassType Mass = MassType::Mixed;
  bool IntrinsicDelaunay = false; ///< cotan weights of the intrinsic Delaunay triangulation

  bool operator==(const vtkDECLaplaceOptions& o) const
  {
    return this->Formulation == o.Formulation && this->Mass == o.Mass &&
      this->IntrinsicDelaunay == o.IntrinsicDelaunay;
  }
  bool operator!=(const vtkDECLaplaceOptions& o) const { return !(*this == o); }
};

class DECCORE_EXPORT vtkDECLaplaceSystem
{
public:
  using SparseMatrix = vtkDECComplexPrivate::SparseMatrix;

  SparseMatrix Stiffness;        ///< K, V x V
  Eigen::VectorXd Mass;          ///< M, V values
  vtkIdType Flips = 0;           ///< edge flips done for IntrinsicDelaunay
  vtkIdType NegativeWeights = 0; ///< edges with a negative cotan weight (plain cotan only)

  /**
   * Build K and M of `core` for `options`; false with `error` when it cannot (the
   * intrinsic Delaunay triangulation with the barycentric formulation). NegativeWeights
   * counts the negative cotan weights when the plain cotan operator is used (Cotan without
   * IntrinsicDelaunay), 0 otherwise.
   */
  bool Build(vtkDECComplexPrivate& core, const vtkDECLaplaceOptions& options, std::string& error);

  /**
   * x = M^-1 x in place, row by row (rows: vertices) where the mass is positive;
   * rows with a non-positive mass become 0. Returns how many of those are
   * vertices of the complex (isolated points have mass 0 and are not counted),
   * the first in `first` (-1 if none).
   */
  static vtkIdType DivideByMass(const vtkDECComplexPrivate& core,
    const Eigen::Ref<const Eigen::VectorXd>& mass,
    Eigen::Ref<Eigen::MatrixXd> x, vtkIdType& first);

  /**
   * shift * k + diag(mass) restricted to the unknowns: the rows and columns v with
   * index[v] >= 0, numbered index[v] in 0 .. n-1 (`mass` may be empty: no diagonal). The
   * shape of every implicit solve: heat, Poisson, Hodge, geodesics.
   */
  static SparseMatrix Restrict(const SparseMatrix& k, double shift, const Eigen::VectorXd& mass,
    const std::vector<int>& index, int n);

  /**
   * Solve with a factor of a Restrict() matrix: the rows of `rhs` gathered onto the unknowns,
   * the solution scattered back, 0 on the other rows.
   */
  static Eigen::MatrixXd SolveOnUnknowns(const vtkDECLinearSolver& solver,
    const Eigen::MatrixXd& rhs, const std::vector<int>& index, int n);

  /**
   * Edges with a negative weight in the stiffness K (V x V, K_ij = -w_ij): the vertex pairs
   * i < j with K_ij > 1e-12 sqrt(K_ii K_jj) (the tolerance keeps the right angles of a regular
   * grid, whose weights are 0 up to rounding, out of the count). A positive count means K is
   * not an M-matrix: no discrete maximum principle, and heat can go negative.
   */
  static vtkIdType CountNegativeWeights(const SparseMatrix& k);
};

#endif
// VTK-HeaderTest-Exclude: vtkDECLaplaceSystem.h
