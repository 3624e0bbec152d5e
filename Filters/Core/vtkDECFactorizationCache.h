// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECFactorizationCache
 * @brief   one process-wide cache of factored Laplace-type systems, keyed by the system itself
 *
 * Private to DEC::Core (not wrapped, Eigen). A vtkDECSystemKey names a matrix completely:
 * the complex (identity and MTime), the kind of matrix, the Laplace options, the shift and
 * the unknowns. Assemble() builds the matrix from the key and nothing else, so a key
 * cannot miss an option that changes the matrix: every solver (heat, Poisson, geodesics,
 * Hodge; on surfaces and, for the ShiftedLaplace and Stiffness kinds, on volumes) asks
 * Acquire() for its factor and gets the one already factored for an equal key,
 * or a new one.
 *
 * The cache holds its factors weakly: a factor lives as long as a solver holds the
 * shared pointer Acquire() returned, and is shared with every other solver that asks for
 * the same system meanwhile. The complex is held by a weak pointer too, so a freed complex
 * (whose address a new one may reuse) never matches. At most MaximumEntries entries are
 * kept, least recently used first out. Thread safe.
 */

#ifndef vtkDECFactorizationCache_h
#define vtkDECFactorizationCache_h

#include "DECCoreModule.h" // For export macro

#include "vtkDECLaplaceSystem.h"
#include "vtkDECLinearSolver.h"
#include "vtkType.h"

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

class vtkDECComplex;

/// A stage's progress: a fraction in [0, 1]; returns false when the user aborted.
using vtkDECProgress = std::function<bool(double)>;

/// `outer` seen from a stage that fills [begin, end] of its range (null stays null).
inline vtkDECProgress vtkDECStageProgress(const vtkDECProgress& outer, double begin, double end)
{
  if (!outer)
  {
    return nullptr;
  }
  return [outer, begin, end](double fraction) { return outer(begin + (end - begin) * fraction); };
}

/// Everything a factored matrix depends on. Built by Make() only.
struct DECCORE_EXPORT vtkDECSystemKey
{
  enum class Kind
  {
    ShiftedLaplace, ///< M + Shift K on the unknowns (implicit heat steps)
    Stiffness,      ///< K on the unknowns (Poisson, pinned K; the mass does not enter)
    CoexactHodge,   ///< d1 *1^-1 d1^T on the unknown triangles (Hodge; *1 of the formulation)
    /// M + Shift K of the triangulation (vtkDECIntrinsicTriangulation: the intrinsic Delaunay
    /// one with IntrinsicDelaunay, the mesh's own otherwise; cotangents from edge lengths,
    /// mixed mass), as the heat method uses it
    TriangulationShiftedLaplace,
    TriangulationStiffness, ///< K of that triangulation on the unknowns
  };

  vtkDECComplex* Complex = nullptr; ///< identity only; the cache guards it with a weak pointer
  vtkMTimeType ComplexTime = 0;
  Kind MatrixKind = Kind::Stiffness;
  vtkDECLaplaceOptions Laplace;
  double Shift = 1.0;
  std::vector<int> Unknowns; ///< index[v] >= 0: unknown number index[v]; -1: not an unknown
  int NumberOfUnknowns = 0;
  std::size_t Hash = 0;

  /**
   * The key of the matrix of `kind` for `complex`: options that do not change that kind of
   * matrix are normalized away (the mass and the shift of Stiffness and CoexactHodge), so
   * changing them shares the factor. `unknowns` as for vtkDECLaplaceSystem::Restrict(), over
   * the vertices (over the triangles for CoexactHodge).
   */
  static vtkDECSystemKey Make(vtkDECComplex* complex, Kind kind,
    const vtkDECLaplaceOptions& laplace, double shift, std::vector<int> unknowns);

  bool operator==(const vtkDECSystemKey& o) const;
  bool operator!=(const vtkDECSystemKey& o) const { return !(*this == o); }
};

class DECCORE_EXPORT vtkDECFactorizationCache
{
public:
  static constexpr std::size_t MaximumEntries = 32;

  /**
   * The solver of the system `key` names, shared with every holder of an equal key.
   * `factored` is true when this call had to factor (the caller counts it). Returns nullptr
   * with `error` when the matrix cannot be built or factored. `progress` (optional)
   * hears the assembly (0.2), the ordering (0.52) and the end of the factorization (1);
   * when it returns false the work stops there and Acquire returns nullptr with an
   * empty `error` (aborted).
   *
   * `method`: Direct (a factor), Iterative (conjugate gradients, no factorization, when
   * the matrix is diagonally dominant after Jacobi scaling; a factor otherwise), or
   * Automatic: vtkDECLinearSolver::ChooseMethod() for `solves` solves. A factor held for
   * the key is always returned (its solves are the cheapest); an iterative solver to
   * Iterative requests, and to Automatic ones while iterating stays cheaper for their
   * `solves`. A new solver for a key replaces the one held for it.
   */
  static std::shared_ptr<const vtkDECLinearSolver> Acquire(const vtkDECSystemKey& key,
    bool& factored, std::string& error, const vtkDECProgress& progress = nullptr,
    vtkDECLinearSolver::Method method = vtkDECLinearSolver::Method::Direct,
    long long solves = 1);

  /// The matrix `key` names, built from the key alone (on a volume complex the ShiftedLaplace
  /// and Stiffness kinds only; the others are refused with `error`).
  static vtkDECLaplaceSystem::SparseMatrix Assemble(const vtkDECSystemKey& key, std::string& error);

  /// Factorizations done by Acquire() in this process (tests).
  static long long GetNumberOfFactorizations();
  /// Live entries (tests).
  static std::size_t GetNumberOfEntries();
  /// Forget every entry (the holders keep their factors).
  static void Clear();
};

#endif
// VTK-HeaderTest-Exclude: vtkDECFactorizationCache.h
