// SPDX-License-Identifier: BSD-3-Clause
// vtkDECGeodesicSolver outside the pipeline: on the unit sphere the distance from a vertex is
// close to the great-circle distance (acos of the dot product); it is 0 at the source and >= 0;
// a new source reuses the factors; two sources give the minimum of the two distances.
#include "TestDECMeshes.h"

#include "vtkDECComplexPrivate.h"
#include "vtkDECGeodesicSolver.h"

#include <string>

using TestDEC::Check;

int main(int, char*[])
{
  auto complex = TestDEC::Complex(TestDEC::Icosphere(4));
  auto& core = complex->GetPrivate();
  const vtkIdType nv = core.NumberOfVertices;
  auto always = [](double) { return true; };
  auto greatCircle = [&](vtkIdType a, vtkIdType b) {
    const double* p = core.Point(a);
    const double* q = core.Point(b);
    return std::acos(std::max(-1.0, std::min(1.0, p[0] * q[0] + p[1] * q[1] + p[2] * q[2])));
  };
  vtkDECGeodesicSolver solver;
  vtkDECGeodesicSolver::Options options;
  std::string error;
  double worst[2] = { 0.0, 0.0 };
  const vtkIdType sources[2] = { 0, 100 };
  for (int k = 0; k < 2; ++k)
  {
    std::vector<unsigned char> isSource(nv, 0);
    isSource[sources[k]] = 1;
    vtkDECGeodesicSolver::Result r;
    Check(solver.Compute(complex, options, isSource, always, r, error), error.c_str());
    Check(r.Distance(sources[k], 0) == 0.0, "the distance is 0 at the source");
    Check((r.Distance.array() >= 0.0).all(), "the distance is non-negative");
    if (k == 1)
    {
      Check(r.Factorizations == 0, "a new source reuses the factors");
    }
    double sumError = 0.0;
    for (vtkIdType v = 0; v < nv; ++v)
    {
      const double exact = greatCircle(sources[k], v);
      sumError += std::abs(r.Distance(v, 0) - exact);
      // Away from the antipode (where the distance has its cut locus).
      if (exact < 0.8 * 3.14159265358979)
      {
        worst[k] = std::max(worst[k], std::abs(r.Distance(v, 0) - exact));
      }
    }
    std::printf("mean error from source %lld: %g\n", static_cast<long long>(sources[k]), sumError / nv);
    Check(sumError / nv < 0.02, "the mean error against the great-circle distance is below 2%");
  }
  std::printf("largest error off the cut locus: %g, %g\n", worst[0], worst[1]);
  Check(worst[0] < 0.05 && worst[1] < 0.05,
    "the distance is within 0.05 of the great-circle distance off the cut locus");

  // Two sources: close to the smaller of the two great-circle distances.
  {
    std::vector<unsigned char> isSource(nv, 0);
    isSource[sources[0]] = isSource[sources[1]] = 1;
    vtkDECGeodesicSolver::Result r;
    Check(solver.Compute(complex, options, isSource, always, r, error), error.c_str());
    Check(r.Distance(sources[0], 0) == 0.0 && r.Distance(sources[1], 0) == 0.0,
      "the distance is 0 at both sources");
    double sumError = 0.0;
    for (vtkIdType v = 0; v < nv; ++v)
    {
      sumError += std::abs(
        r.Distance(v, 0) - std::min(greatCircle(sources[0], v), greatCircle(sources[1], v)));
    }
    Check(sumError / nv < 0.03, "two sources: the distance to the nearer one");
  }

  if (TestDEC::Failures() == 0)
  {
    std::printf("all checks passed\n");
  }
  return TestDEC::Failures() == 0 ? 0 : 1;
}
