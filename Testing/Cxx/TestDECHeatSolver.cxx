// SPDX-License-Identifier: BSD-3-Clause
// vtkDECHeatSolver outside the pipeline: a discrete eigenfunction phi of K phi = lambda M phi
// (found here with a dense generalized eigensolver) decays by the scheme's exact amplification
// factor per step; the heat sum M u is conserved on a closed surface; Dirichlet vertices keep
// their values; a second run reuses the factor.
#include "TestDECMeshes.h"

#include "vtkDECComplexPrivate.h"
#include "vtkDECHeatSolver.h"

#include <Eigen/Dense>

#include <string>

using TestDEC::Check;

namespace
{
bool Run(vtkDECHeatSolver& solver, Eigen::MatrixXd& u, int steps)
{
  bool aborted = false;
  std::string error;
  const Eigen::MatrixXd u0 = u;
  const bool ok = solver.Advance(u, u0, 0, steps, [](double) { return true; }, aborted, error);
  Check(ok && !aborted, error.c_str());
  return ok;
}
}

int TestDECHeatSolver(int, char*[])
{
  auto sphere = TestDEC::Icosphere(2);
  auto complex = TestDEC::Complex(sphere);
  const Eigen::Index nv = complex->GetNumberOfVertices();

  vtkDECHeatSolver solver;
  vtkDECHeatSolver::Options options;
  options.DiffusionCoefficient = 0.5;
  options.TimeStep = 0.01;
  std::string error;
  Check(solver.Setup(complex, options, error), "setup");

  // A discrete eigenpair, independent of the solver: K phi = lambda M phi.
  const Eigen::MatrixXd k = Eigen::MatrixXd(solver.GetSystem().Stiffness);
  const Eigen::MatrixXd m = solver.GetSystem().Mass.asDiagonal();
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eigen(k, m);
  const double lambda = eigen.eigenvalues()[1]; // the first non-constant mode (l = 1)
  const Eigen::VectorXd phi = eigen.eigenvectors().col(1);
  Check(std::abs(eigen.eigenvalues()[0]) < 1e-10, "the constants are the kernel of K");
  Check(std::abs(lambda - 2.0) < 0.1, "lambda_1 is near l (l + 1) = 2 on the unit sphere");

  const int steps = 7;
  const double a = options.DiffusionCoefficient * options.TimeStep;
  struct Case
  {
    vtkDECHeatSolver::SchemeType Scheme;
    double Factor;
    const char* What;
  };
  const Case cases[] = {
    { vtkDECHeatSolver::SchemeType::BackwardEuler, 1.0 / (1.0 + a * lambda),
      "backward Euler decays an eigenfunction by 1 / (1 + a lambda) per step" },
    { vtkDECHeatSolver::SchemeType::CrankNicolson,
      (1.0 - 0.5 * a * lambda) / (1.0 + 0.5 * a * lambda),
      "Crank-Nicolson decays an eigenfunction by (1 - a lambda / 2) / (1 + a lambda / 2)" },
    { vtkDECHeatSolver::SchemeType::ForwardEuler, 1.0 - a * lambda,
      "forward Euler decays an eigenfunction by 1 - a lambda per step" },
  };
  for (const Case& c : cases)
  {
    options.Scheme = c.Scheme;
    vtkDECHeatSolver s;
    Check(s.Setup(complex, options, error), "setup of a scheme");
    Eigen::MatrixXd u = phi;
    Run(s, u, steps);
    const double expected = std::pow(c.Factor, steps);
    Check((u.col(0) - expected * phi).lpNorm<Eigen::Infinity>() <
        1e-10 * phi.lpNorm<Eigen::Infinity>(),
      c.What);
  }

  // Conservation: sum M u is the same after any number of steps (closed surface, Neumann),
  // with long steps (M + a K nearly singular along the constants) and with steps so long
  // that the mass is below the rounding of a K (the long-time path).
  for (const double dt : { 1e4, 1e12 })
  {
    options.Scheme = vtkDECHeatSolver::SchemeType::BackwardEuler;
    options.TimeStep = dt;
    vtkDECHeatSolver s;
    Check(s.Setup(complex, options, error), "setup for conservation");
    Eigen::MatrixXd u(nv, 2);
    for (Eigen::Index v = 0; v < nv; ++v)
    {
      u(v, 0) = (v % 7) - 3.0;
      u(v, 1) = v == 0 ? 1.0 : 0.0; // a spike
    }
    const Eigen::VectorXd& mass = s.GetSystem().Mass;
    const Eigen::RowVectorXd before = mass.transpose() * u;
    Run(s, u, 5);
    const Eigen::RowVectorXd after = mass.transpose() * u;
    Check((after - before).lpNorm<Eigen::Infinity>() < 1e-13, "the heat sum M u is conserved");
    // After a long time the heat is its mean everywhere.
    const double mean = before[1] / mass.sum();
    Check((u.col(1).array() - mean).abs().maxCoeff() < 1e-9,
      "after a long time the heat is its mean");
    // Running again reuses the factor held by the solver.
    Run(s, u, 1);
    Check(s.GetDiagnostics().Factorizations == 0, "a second run does not refactor");
  }

  // Dirichlet on a grid: the boundary keeps its values, the interior is the harmonic extension
  // of a linear function after a long time (K x = 0 at interior vertices of a planar mesh).
  {
    auto grid = TestDEC::Complex(TestDEC::Grid(6));
    vtkDECHeatSolver s;
    vtkDECHeatSolver::Options o;
    o.Boundary = vtkDECHeatSolver::BoundaryType::Dirichlet;
    o.TimeStep = 1e3;
    Check(s.Setup(grid, o, error), "setup on the grid");
    auto& core = grid->GetPrivate();
    Eigen::MatrixXd u = Eigen::MatrixXd::Zero(core.NumberOfVertices, 1);
    for (vtkIdType v = 0; v < core.NumberOfVertices; ++v)
    {
      const double* p = core.Point(v);
      u(v, 0) = core.VertexIsBoundary[v] ? 2.0 * p[0] - p[1] : 0.0;
    }
    const Eigen::MatrixXd boundary = u;
    Run(s, u, 20);
    double boundaryError = 0.0, interiorError = 0.0;
    for (vtkIdType v = 0; v < core.NumberOfVertices; ++v)
    {
      const double* p = core.Point(v);
      if (core.VertexIsBoundary[v])
      {
        boundaryError = std::max(boundaryError, std::abs(u(v, 0) - boundary(v, 0)));
      }
      else
      {
        interiorError = std::max(interiorError, std::abs(u(v, 0) - (2.0 * p[0] - p[1])));
      }
    }
    Check(boundaryError == 0.0, "Dirichlet vertices keep their values exactly");
    Check(interiorError < 1e-9, "the long-time Dirichlet heat is the linear harmonic function");
  }

  if (TestDEC::Failures() == 0)
  {
    std::printf("all checks passed\n");
  }
  return TestDEC::Failures() == 0 ? 0 : 1;
}

int main(int argc, char* argv[])
{
  return TestDECHeatSolver(argc, argv);
}
