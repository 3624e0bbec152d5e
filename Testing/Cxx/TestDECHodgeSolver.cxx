// SPDX-License-Identifier: BSD-3-Clause
// vtkDECHodgeSolver outside the pipeline, on a torus: an exact form d0 f is its own exact part;
// the parts add up to omega and are *1-orthogonal; the harmonic space has dimension b1 = 2 and
// its basis is closed (d1 h = 0) and co-closed (d0^T *1 h = 0); a second form reuses the factors.
#include "TestDECMeshes.h"

#include "vtkDECComplexPrivate.h"
#include "vtkDECHodgeSolver.h"

#include <string>

using TestDEC::Check;

int main(int, char*[])
{
  auto complex = TestDEC::Complex(TestDEC::Torus(16, 10));
  auto& core = complex->GetPrivate();
  const auto& d0 = core.D0();
  const auto& d1 = core.D1();
  const vtkIdType nv = core.NumberOfVertices;
  auto always = [](double) { return true; };
  std::string error;
  vtkDECHodgeSolver solver;

  // omega = d0 f + (a form with a curl): f = x y, plus a rotation-like 1-form.
  Eigen::MatrixXd f(nv, 1);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    f(v, 0) = core.Point(v)[0] * core.Point(v)[1];
  }
  const Eigen::MatrixXd exactInput = d0 * f;
  vtkDECHodgeSolver::Result r;
  Check(solver.Decompose(complex, vtkDECComplex::Barycentric, true, exactInput, always, r, error),
    error.c_str());
  const double scale = exactInput.lpNorm<Eigen::Infinity>();
  Check((r.Exact - exactInput).lpNorm<Eigen::Infinity>() < 1e-10 * scale,
    "an exact form is its own exact part");
  Check(r.Coexact.lpNorm<Eigen::Infinity>() < 1e-10 * scale &&
      r.Harmonic.lpNorm<Eigen::Infinity>() < 1e-10 * scale,
    "an exact form has no co-exact or harmonic part");
  Check(r.Factorizations == 2, "the exact and co-exact systems are factored once each");
  Check(r.HarmonicSize == 2 && r.Basis.size() == 2, "the torus has two harmonic forms (b1 = 2)");
  for (const Eigen::VectorXd& h : r.Basis)
  {
    const double hs = h.lpNorm<Eigen::Infinity>();
    Check((d1 * h).lpNorm<Eigen::Infinity>() < 1e-10 * hs, "a harmonic basis form is closed");
    Check((d0.transpose() * r.Star1.cwiseProduct(h)).lpNorm<Eigen::Infinity>() < 1e-9 * hs *
        r.Star1.maxCoeff(),
      "a harmonic basis form is co-closed");
  }

  // A general form: the parts add up and are orthogonal in the *1 inner product.
  Eigen::MatrixXd omega(core.NumberOfEdges(), 1);
  for (vtkIdType e = 0; e < core.NumberOfEdges(); ++e)
  {
    omega(e, 0) = std::sin(1.0 + 3.0 * e) + 0.5 * std::cos(0.7 * e);
  }
  vtkDECHodgeSolver::Result g;
  Check(solver.Decompose(complex, vtkDECComplex::Barycentric, false, omega, always, g, error),
    error.c_str());
  Check(g.Factorizations == 0, "a new form reuses the held factors");
  Check((g.Exact + g.Coexact + g.Harmonic - omega).lpNorm<Eigen::Infinity>() < 1e-12,
    "omega = exact + co-exact + harmonic");
  auto inner = [&](const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
    return a.col(0).dot(g.Star1.cwiseProduct(b.col(0)));
  };
  const double n2 = inner(omega, omega);
  Check(std::abs(inner(g.Exact, g.Coexact)) < 1e-10 * n2 &&
      std::abs(inner(g.Exact, g.Harmonic)) < 1e-10 * n2 &&
      std::abs(inner(g.Coexact, g.Harmonic)) < 1e-10 * n2,
    "the three parts are *1-orthogonal");
  Check((d1 * g.Exact).lpNorm<Eigen::Infinity>() < 1e-10, "d1 of the exact part is 0");

  if (TestDEC::Failures() == 0)
  {
    std::printf("all checks passed\n");
  }
  return TestDEC::Failures() == 0 ? 0 : 1;
}
