// SPDX-License-Identifier: BSD-3-Clause
// vtkDECPoissonSolver outside the pipeline: linear functions are discrete harmonic on a planar
// mesh (held on the boundary, f = 0: exact); the solution satisfies K u = -M f on the unknowns;
// on a closed sphere f = -2 z gives u close to z, with f's mean removed and mean-zero gauge.
#include "TestDECMeshes.h"

#include "vtkDECComplexPrivate.h"
#include "vtkDECPoissonSolver.h"

#include <string>

using TestDEC::Check;

int TestDECPoissonSolver(int, char*[])
{
  std::string error;
  // Dirichlet on a grid: u = 2x - y + 1 held on the boundary, f = 0.
  {
    auto grid = TestDEC::Complex(TestDEC::Grid(7, 0.2));
    auto& core = grid->GetPrivate();
    const vtkIdType nv = core.NumberOfVertices;
    vtkDECPoissonSolver solver;
    Check(solver.SetSystem(grid, vtkDECLaplaceOptions(), error), "Poisson system on the grid");
    std::vector<unsigned char> held(core.VertexIsBoundary.begin(), core.VertexIsBoundary.end());
    Eigen::MatrixXd linear(nv, 1);
    for (vtkIdType v = 0; v < nv; ++v)
    {
      linear(v, 0) = 2.0 * core.Point(v)[0] - core.Point(v)[1] + 1.0;
    }
    vtkDECPoissonSolver::Result result;
    Check(solver.Solve(held, Eigen::MatrixXd::Zero(nv, 1), linear, result, error), error.c_str());
    Check((result.Solution - linear).lpNorm<Eigen::Infinity>() < 1e-12,
      "a linear function held on the boundary is the discrete harmonic solution");
    Check(result.NumberOfHeld == core.NumberOfBoundaryEdges, "a closed boundary loop holds as many vertices as edges");
    Check(result.Correction.rows() == 0, "no floating component when the boundary is held");

    // K u = -M f on the unknowns for a source f = x y (an identity of the solve).
    Eigen::MatrixXd f(nv, 1);
    for (vtkIdType v = 0; v < nv; ++v)
    {
      f(v, 0) = core.Point(v)[0] * core.Point(v)[1];
    }
    Check(solver.Solve(held, f, linear, result, error), "solve with a source");
    const Eigen::VectorXd residual = solver.GetSystem().Stiffness * result.Solution.col(0) +
      solver.GetSystem().Mass.cwiseProduct(f.col(0));
    double worst = 0.0;
    for (vtkIdType v = 0; v < nv; ++v)
    {
      if (!held[v])
      {
        worst = std::max(worst, std::abs(residual[v]));
      }
    }
    Check(worst < 1e-13, "K u = -M f at every unknown");
  }

  // Neumann on the unit sphere: f = -2 z + 5 (mean 5 is removed), u is close to z.
  {
    auto sphere = TestDEC::Complex(TestDEC::Icosphere(3));
    auto& core = sphere->GetPrivate();
    const vtkIdType nv = core.NumberOfVertices;
    vtkDECPoissonSolver solver;
    Check(solver.SetSystem(sphere, vtkDECLaplaceOptions(), error), "Poisson system on the sphere");
    Eigen::MatrixXd f(nv, 1), z(nv, 1);
    for (vtkIdType v = 0; v < nv; ++v)
    {
      z(v, 0) = core.Point(v)[2];
      f(v, 0) = -2.0 * z(v, 0) + 5.0;
    }
    vtkDECPoissonSolver::Result result;
    Check(solver.Solve(std::vector<unsigned char>(nv, 0), f, Eigen::MatrixXd(), result, error),
      error.c_str());
    Check(result.Correction.rows() == 1 && std::abs(result.Correction(0, 0) - 5.0) < 1e-12,
      "the compatibility correction is the mean of f (z has mean zero by symmetry)");
    Check(result.NonZeroMeans.size() == 1, "a source with a mean is reported");
    const Eigen::VectorXd& mass = solver.GetSystem().Mass;
    Check(std::abs(mass.dot(result.Solution.col(0))) < 1e-12 * mass.sum(), "gauge: mean zero");
    Check((result.Solution - z).lpNorm<Eigen::Infinity>() < 0.02,
      "u is close to z, the continuum solution");
  }

  if (TestDEC::Failures() == 0)
  {
    std::printf("all checks passed\n");
  }
  return TestDEC::Failures() == 0 ? 0 : 1;
}

int main(int argc, char* argv[])
{
  return TestDECPoissonSolver(argc, argv);
}
