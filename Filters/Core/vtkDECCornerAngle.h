// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkDECCornerAngle.h
 * @brief  the angle atan2(sine, cosine) of a triangle's corner, for sine >= 0 (private)
 *
 * The complex computes two corner angles per triangle (CornerAngles: the angle defect, the
 * mixed areas, the curvature filters); glibc's atan2 took two thirds of that pass (57 ms of
 * which 37 in atan2 at 1.31M triangles on 2 threads; 40 ms with this). This is the argument
 * reduction and rational approximation of Moshier's Cephes library (atan.c; also Go's
 * math.Atan): atan(x) for |x| <= 0.66 by a (4, 5) rational function of x^2, larger x reduced
 * through tan(pi/8) and tan(3 pi/8), pi/2 and pi/4 carried in two parts. Measured against
 * std::atan2 over the whole range (TestDECCornerAngle): within 2 units in the last place, and
 * the small angles of needles keep their relative accuracy. Inline, no table.
 */

#ifndef vtkDECCornerAngle_h
#define vtkDECCornerAngle_h

namespace vtkDECCornerAngleDetail
{
/// atan(x) for |x| <= 0.66 (odd in x).
inline double SmallArctangent(double x)
{
  const double z = x * x;
  const double p =
    ((((-8.750608600031904122785e-01 * z - 1.615753718733365076637e+01) * z -
        7.500855792314704667340e+01) *
         z -
       1.228866684490136173410e+02) *
        z -
      6.485021904942025371773e+01) *
    z;
  const double q = ((((z + 2.485846490142306297962e+01) * z + 1.650270098316988542046e+02) * z +
                      4.328810604912902668951e+02) *
                       z +
                     4.853903996359136964868e+02) *
      z +
    1.945506571482613964425e+02;
  return x + x * (p / q);
}

/// atan(x) for x >= 0 (x may be +inf). The reduction is chosen by selects, not branches: in a
/// loop over corners its three cases come in random order.
inline double Arctangent(double x)
{
  constexpr double tan3PiOver8 = 2.41421356237309504880;
  constexpr double piOver2 = 1.57079632679489661923;         // pi/2 rounded ...
  constexpr double piOver2Low = 6.123233995736765886130e-17; // ... and what rounding left off
  const bool large = x > tan3PiOver8; // atan(x) = pi/2 + atan(-1/x)
  const bool middle = x > 0.66;       // atan(x) = pi/4 + atan((x - 1)/(x + 1))
  const double numerator = large ? -1.0 : (middle ? x - 1.0 : x);
  const double denominator = large ? x : (middle ? x + 1.0 : 1.0);
  const double base = large ? piOver2 : (middle ? 0.5 * piOver2 : 0.0);
  const double low = large ? piOver2Low : (middle ? 0.5 * piOver2Low : 0.0);
  return base + (SmallArctangent(numerator / denominator) + low);
}
}

/// atan2(sine, cosine) for sine >= 0 (a corner angle, in [0, pi]); 0 when both are 0.
inline double vtkDECCornerAngle(double sine, double cosine)
{
  constexpr double pi = 3.14159265358979323846;
  constexpr double piLow = 1.2246467991473531772e-16; // pi - (double)pi
  if (cosine > 0.0)
  {
    return vtkDECCornerAngleDetail::Arctangent(sine / cosine);
  }
  if (cosine < 0.0)
  {
    return pi - vtkDECCornerAngleDetail::Arctangent(sine / -cosine) + piLow;
  }
  return sine > 0.0 ? 0.5 * pi : 0.0;
}

#endif
// VTK-HeaderTest-Exclude: vtkDECCornerAngle.h
