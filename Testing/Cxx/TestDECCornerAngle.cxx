// SPDX-License-Identifier: BSD-3-Clause
// vtkDECCornerAngle against the C library's atan2: within 2 units in the last place over the
// whole half plane sine >= 0 (random directions, each quadrant's edges, needles down to 1e-300
// and angles near pi), and exact where the value is: 0, pi/2, pi, and 0 for (0, 0).
#include "TestDECMeshes.h"
#include "vtkDECCornerAngle.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>

namespace
{
using TestDEC::Check;

/// Distance in units in the last place between two non-negative finite doubles.
std::int64_t UlpDistance(double a, double b)
{
  std::int64_t ia, ib;
  std::memcpy(&ia, &a, sizeof a);
  std::memcpy(&ib, &b, sizeof b);
  return ia > ib ? ia - ib : ib - ia;
}

std::int64_t WorstOver(int n, std::mt19937_64& random, double (*sineOf)(double, std::mt19937_64&))
{
  std::uniform_real_distribution<double> angle(0.0, 3.14159265358979323846);
  std::int64_t worst = 0;
  for (int i = 0; i < n; ++i)
  {
    const double theta = angle(random);
    const double length = sineOf(theta, random);
    const double s = length * std::sin(theta), c = length * std::cos(theta);
    const std::int64_t d = UlpDistance(vtkDECCornerAngle(s, c), std::atan2(s, c));
    worst = d > worst ? d : worst;
  }
  return worst;
}
}

int main()
{
  std::mt19937_64 random(20261225);
  const std::int64_t unitLength = WorstOver(
    2000000, random, [](double, std::mt19937_64&) { return 1.0; });
  const std::int64_t anyLength = WorstOver(2000000, random, [](double, std::mt19937_64& r) {
    return std::ldexp(1.0, static_cast<int>(r() % 200) - 100);
  });
  std::printf("worst distance from atan2: %lld ulp (unit vectors), %lld ulp (any length)\n",
    static_cast<long long>(unitLength), static_cast<long long>(anyLength));
  Check(unitLength <= 2, "within 2 ulp of atan2 for directions of the half plane");
  Check(anyLength <= 2, "within 2 ulp of atan2 at any scale");

  // Needles: tiny angles keep their relative accuracy, on both sides (near 0 and near pi).
  std::int64_t needles = 0;
  for (int e = -300; e <= -1; ++e)
  {
    for (double m : { 1.0, 1.37, 1.99 })
    {
      const double s = m * std::pow(10.0, e);
      for (double c : { 1.0, 0.3, -1.0, -0.3 })
      {
        const std::int64_t d = UlpDistance(vtkDECCornerAngle(s, c), std::atan2(s, c));
        needles = d > needles ? d : needles;
      }
    }
  }
  std::printf("worst distance from atan2 for needles: %lld ulp\n", static_cast<long long>(needles));
  Check(needles <= 2, "needles within 2 ulp of atan2");

  // Near the reduction's break points (tan(pi/8)-ish 0.66 and tan(3 pi/8)) and right angles.
  std::int64_t breaks = 0;
  for (double x : { 0.66, 2.41421356237309504880, 1.0, 1e-300, 1e300 })
  {
    for (int k = -64; k <= 64; ++k)
    {
      const double s = x * (1.0 + k * 1e-15);
      for (double c : { 1.0, -1.0 })
      {
        breaks = std::max(breaks, UlpDistance(vtkDECCornerAngle(s, c), std::atan2(s, c)));
      }
    }
  }
  std::printf("worst distance from atan2 at the break points: %lld ulp\n",
    static_cast<long long>(breaks));
  Check(breaks <= 2, "break points within 2 ulp of atan2");

  const double pi = 3.14159265358979323846;
  Check(vtkDECCornerAngle(0.0, 0.0) == 0.0, "(0, 0) gives 0, as atan2");
  Check(vtkDECCornerAngle(0.0, 2.0) == 0.0, "a zero angle is 0");
  Check(vtkDECCornerAngle(3.0, 0.0) == 0.5 * pi, "a right angle is pi/2");
  Check(vtkDECCornerAngle(0.0, -2.0) == pi, "a straight angle is pi");
  Check(UlpDistance(vtkDECCornerAngle(1.0, 1.0), 0.25 * pi) <= 1, "(1, 1) is pi/4");
  return TestDEC::Failures() == 0 ? 0 : 1;
}
