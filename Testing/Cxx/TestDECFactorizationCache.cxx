// SPDX-License-Identifier: BSD-3-Clause
// vtkDECFactorizationCache: changing any one field of the system key refactors, changing
// anything else (the right-hand side, held values, a field the kind of matrix ignores) does not;
// a freed complex never matches; the assembled matrix is the one the key names.
#include "TestDECMeshes.h"

#include "vtkDECComplexPrivate.h"
#include "vtkDECFactorizationCache.h"
#include "vtkDECLaplaceSystem.h"
#include "vtkDECLinearSolver.h"
#include "vtkDECPoissonSolver.h"

#include <memory>
#include <string>

using TestDEC::Check;
using Key = vtkDECSystemKey;
using Options = vtkDECLaplaceOptions;

namespace
{
std::vector<int> AllVertices(vtkDECComplex* complex)
{
  std::vector<int> index(complex->GetNumberOfVertices());
  for (std::size_t v = 0; v < index.size(); ++v)
  {
    index[v] = static_cast<int>(v);
  }
  return index;
}

/// Acquire `key`; true when the cache had to factor. The factor is kept in `held`.
bool Factors(const Key& key, std::vector<std::shared_ptr<const vtkDECLinearSolver>>& held)
{
  bool factored = false;
  std::string error;
  auto solver = vtkDECFactorizationCache::Acquire(key, factored, error);
  Check(solver != nullptr, error.c_str());
  held.push_back(solver);
  return factored;
}
}

int TestDECFactorizationCache(int, char*[])
{
  auto sphere = TestDEC::Icosphere(2);
  auto complex = TestDEC::Complex(sphere);
  std::vector<std::shared_ptr<const vtkDECLinearSolver>> held;
  const Options base;
  const Key shifted = Key::Make(complex, Key::Kind::ShiftedLaplace, base, 0.01, AllVertices(complex));

  // The same key: factored once, then shared.
  Check(Factors(shifted, held), "a new system is factored");
  Check(!Factors(shifted, held), "the same system is not factored again");
  Check(held[0] == held[1], "the same system shares one factor");
  Check(!Factors(Key::Make(complex, Key::Kind::ShiftedLaplace, base, 0.01, AllVertices(complex)), held),
    "a key made again from the same fields matches");

  // One test per key field: changing it refactors.
  {
    auto other = TestDEC::Complex(sphere); // same mesh, another complex
    Check(Factors(Key::Make(other, Key::Kind::ShiftedLaplace, base, 0.01, AllVertices(other)), held),
      "key field Complex: another complex refactors");
  }
  {
    auto edited = TestDEC::Complex(sphere);
    const Key before = Key::Make(edited, Key::Kind::ShiftedLaplace, base, 0.01, AllVertices(edited));
    Factors(before, held);
    edited->Modified();
    Check(Factors(Key::Make(edited, Key::Kind::ShiftedLaplace, base, 0.01, AllVertices(edited)), held),
      "key field ComplexTime: a modified complex refactors");
  }
  Check(Factors(Key::Make(complex, Key::Kind::Stiffness, base, 0.01, [&] {
    std::vector<int> index = AllVertices(complex);
    index[0] = -1; // pinned: K alone is singular on a closed surface
    for (std::size_t v = 1; v < index.size(); ++v)
    {
      index[v] = static_cast<int>(v) - 1;
    }
    return index;
  }()), held), "key field MatrixKind: K instead of M + s K refactors");
  {
    Options o = base;
    o.Formulation = Options::FormulationType::BarycentricDEC;
    Check(Factors(Key::Make(complex, Key::Kind::ShiftedLaplace, o, 0.01, AllVertices(complex)), held),
      "key field Formulation refactors");
  }
  {
    Options o = base;
    o.Mass = Options::MassType::Barycentric;
    Check(Factors(Key::Make(complex, Key::Kind::ShiftedLaplace, o, 0.01, AllVertices(complex)), held),
      "key field Mass refactors M + s K");
  }
  {
    Options o = base;
    o.IntrinsicDelaunay = true;
    Check(Factors(Key::Make(complex, Key::Kind::ShiftedLaplace, o, 0.01, AllVertices(complex)), held),
      "key field IntrinsicDelaunay refactors");
  }
  Check(Factors(Key::Make(complex, Key::Kind::ShiftedLaplace, base, 0.02, AllVertices(complex)), held),
    "key field Shift refactors");
  {
    std::vector<int> index = AllVertices(complex);
    index.back() = -1; // one vertex held
    Check(Factors(Key::Make(complex, Key::Kind::ShiftedLaplace, base, 0.01, index), held),
      "key field Unknowns: another unknown set refactors");
  }

  // Fields a kind of matrix ignores: K does not depend on the mass nor on a shift.
  {
    std::vector<int> index = AllVertices(complex);
    index[0] = -1;
    for (std::size_t v = 1; v < index.size(); ++v)
    {
      index[v] = static_cast<int>(v) - 1;
    }
    Options o = base;
    o.Mass = Options::MassType::Barycentric;
    Check(!Factors(Key::Make(complex, Key::Kind::Stiffness, o, 5.0, index), held),
      "the mass and the shift do not refactor K");
  }

  // The matrix is the one the key names: (M + s K) 1 = M (K 1 = 0), whose sum is the area of the
  // triangles, computed here from the points.
  {
    std::string error;
    const auto m = vtkDECFactorizationCache::Assemble(shifted, error);
    const Eigen::VectorXd rowSums = m * Eigen::VectorXd::Ones(m.cols());
    double area = 0.0;
    auto& core = complex->GetPrivate();
    for (const auto& t : core.Triangles)
    {
      const double* a = core.Point(t[0]);
      const double* b = core.Point(t[1]);
      const double* c = core.Point(t[2]);
      const Eigen::Vector3d u(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
      const Eigen::Vector3d w(c[0] - a[0], c[1] - a[1], c[2] - a[2]);
      area += 0.5 * u.cross(w).norm();
    }
    Check(std::abs(rowSums.sum() - area) < 1e-12 * area, "sum of (M + s K) 1 is the total area");
    Check((rowSums.array() > 0.0).all(), "(M + s K) 1 = M is positive");
  }

  // The co-exact Hodge matrix d1 *1^-1 d1^T: the constants on the triangles of a closed oriented
  // surface are its kernel (d1^T 1 = 0: every edge is crossed once each way).
  {
    std::vector<int> triangles(complex->GetNumberOfTriangles());
    for (std::size_t t = 0; t < triangles.size(); ++t)
    {
      triangles[t] = static_cast<int>(t);
    }
    const Key coexact = Key::Make(complex, Key::Kind::CoexactHodge, base, 1.0, triangles);
    std::string error;
    const auto s = vtkDECFactorizationCache::Assemble(coexact, error);
    const Eigen::VectorXd ones = Eigen::VectorXd::Ones(s.cols());
    Check(s.rows() == complex->GetNumberOfTriangles() && (s * ones).lpNorm<Eigen::Infinity>() <
        1e-12 * s.diagonal().maxCoeff(),
      "d1 *1^-1 d1^T 1 = 0 on a closed oriented surface");
    triangles[0] = -1; // pinned: positive definite
    for (std::size_t t = 1; t < triangles.size(); ++t)
    {
      triangles[t] = static_cast<int>(t) - 1;
    }
    Check(Factors(Key::Make(complex, Key::Kind::CoexactHodge, base, 1.0, triangles), held),
      "key field MatrixKind: the co-exact Hodge matrix is its own system");
  }

  // What is not in the key does not refactor: new right-hand sides and held values (Poisson).
  {
    auto disk = TestDEC::Grid(8);
    auto grid = TestDEC::Complex(disk);
    vtkDECPoissonSolver poisson;
    std::string error;
    Check(poisson.SetSystem(grid, Options(), error), "Poisson system");
    const std::vector<unsigned char> boundary(grid->GetPrivate().VertexIsBoundary.begin(),
      grid->GetPrivate().VertexIsBoundary.end());
    const Eigen::Index nv = grid->GetNumberOfVertices();
    vtkDECPoissonSolver::Result r1, r2, r3;
    Check(poisson.Solve(boundary, Eigen::MatrixXd::Ones(nv, 1), Eigen::MatrixXd(), r1, error) &&
        r1.Factored,
      "the first Poisson solve factors");
    Check(poisson.Solve(boundary, Eigen::MatrixXd::Constant(nv, 1, 3.0),
            Eigen::MatrixXd::Constant(nv, 1, 2.0), r2, error) &&
        !r2.Factored,
      "a new source and new held values do not refactor");
    vtkDECPoissonSolver second; // another solver of the same system shares the factor
    Check(second.SetSystem(grid, Options(), error) &&
        second.Solve(boundary, Eigen::MatrixXd::Zero(nv, 1), Eigen::MatrixXd(), r3, error) &&
        !r3.Factored,
      "two solvers of the same system share the factor");
  }

  // Iterative entries: conjugate gradients are prepared without a factorization, solve like the
  // factor, and give way to a factor that a Direct request makes for the same key.
  {
    using Method = vtkDECLinearSolver::Method;
    auto fresh = TestDEC::Complex(sphere);
    const Key key = Key::Make(fresh, Key::Kind::ShiftedLaplace, base, 1e-4, AllVertices(fresh));
    bool factored = true;
    std::string error;
    auto iterative = vtkDECFactorizationCache::Acquire(key, factored, error, nullptr, Method::Iterative);
    Check(iterative && !factored && iterative->GetMethod() == Method::Iterative,
      "an Iterative request on M + s K (small s) prepares conjugate gradients, no factor");
    Check(iterative->GetPredictedIterations() > 0, "M + s K with a small s has an iteration bound");
    auto again = vtkDECFactorizationCache::Acquire(key, factored, error, nullptr, Method::Automatic);
    Check(again == iterative && !factored, "an Automatic request shares the iterative solver");
    auto direct = vtkDECFactorizationCache::Acquire(key, factored, error, nullptr, Method::Direct);
    Check(direct && factored && direct->GetMethod() == Method::Direct,
      "a Direct request factors the system that was only iterated");
    auto later = vtkDECFactorizationCache::Acquire(key, factored, error, nullptr, Method::Iterative);
    Check(later == direct && !factored, "the factor then serves every request");
    const Eigen::MatrixXd rhs = Eigen::MatrixXd::Random(fresh->GetNumberOfVertices(), 2);
    const Eigen::MatrixXd x1 = iterative->Solve(rhs);
    const Eigen::MatrixXd x2 = direct->Solve(rhs);
    Check((x1 - x2).lpNorm<Eigen::Infinity>() < 1e-11 * x2.lpNorm<Eigen::Infinity>(),
      "conjugate gradients and the factor solve alike");
    Check(iterative->GetLastIterations() > 0 && direct->GetLastIterations() == 0,
      "iterations are counted for conjugate gradients only");

    // K with one vertex pinned is not diagonally dominant: no bound, so an Iterative request
    // factors it.
    std::vector<int> index = AllVertices(fresh);
    index[0] = -1;
    for (std::size_t v = 1; v < index.size(); ++v)
    {
      index[v] = static_cast<int>(v) - 1;
    }
    auto pinned = vtkDECFactorizationCache::Acquire(
      Key::Make(fresh, Key::Kind::Stiffness, base, 0.0, index), factored, error, nullptr,
      Method::Iterative);
    Check(pinned && factored && pinned->GetMethod() == Method::Direct,
      "an Iterative request on a system without an iteration bound factors it");
  }

  // The cache holds factors weakly and complexes by weak pointers: a freed complex never matches.
  {
    const std::size_t entries = vtkDECFactorizationCache::GetNumberOfEntries();
    held.clear();
    Check(vtkDECFactorizationCache::GetNumberOfEntries() < entries,
      "released factors leave the cache");
    auto complexA = TestDEC::Complex(sphere);
    std::vector<std::shared_ptr<const vtkDECLinearSolver>> keep;
    Factors(Key::Make(complexA, Key::Kind::ShiftedLaplace, base, 0.01, AllVertices(complexA)), keep);
    const Key stale = Key::Make(complexA, Key::Kind::ShiftedLaplace, base, 0.01, AllVertices(complexA));
    complexA = nullptr; // freed while its factor is still held
    auto complexB = TestDEC::Complex(sphere);
    Check(Factors(Key::Make(complexB, Key::Kind::ShiftedLaplace, base, 0.01, AllVertices(complexB)), keep),
      "a new complex (perhaps at the freed one's address) refactors");
    (void)stale;
  }

  if (TestDEC::Failures() == 0)
  {
    std::printf("all checks passed\n");
  }
  return TestDEC::Failures() == 0 ? 0 : 1;
}

int main(int argc, char* argv[])
{
  return TestDECFactorizationCache(argc, argv);
}
