// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkDECQuadraturePrivate.h
 * @brief  private: Gauss rules on [0, 1] and the collapsed (Duffy) rules they give on a
 *         segment, a triangle and a tetrahedron
 *
 * Not wrapped. Shared by vtkDECDeRham (surfaces) and vtkDECVolumeDeRham (tetrahedra), which
 * integrate the same expressions over the same kinds of elements: one copy of the tables and
 * of the loops keeps both maps exact to the same degree, point for point.
 *
 * With n points per direction (1 to 6) every rule is exact for polynomial integrands of
 * degree <= 2n - 1: Gauss-Legendre along the edge; on a triangle, Gauss-Jacobi (1 - u) times
 * Gauss-Legendre on the unit square collapsed onto it; on a tetrahedron, Gauss-Jacobi
 * (1 - u)^2 times Gauss-Jacobi (1 - v) times Gauss-Legendre on the collapsed unit cube.
 *
 * A rule calls `field(where, result)` at each quadrature point `where` (3 coordinates); the
 * field writes its value into `result` (3 components for the line integral and the flux, 1
 * for the volume integral) and returns false when it cannot be evaluated there, which stops
 * the rule with `where` left at the failing point.
 */

#ifndef vtkDECQuadraturePrivate_h
#define vtkDECQuadraturePrivate_h

namespace vtkDECQuadrature
{
/// The largest number of points per direction the tables hold.
constexpr int MaximumPoints = 6;

/**
 * n-point Gauss-Legendre rules on [0, 1] as {node, weight} (weights sum to 1),
 * n = 1 .. 6; exact for polynomials of degree <= 2n - 1. Computed once with
 * mpmath at 40 digits (Newton on the Legendre polynomial, started from
 * numpy.polynomial.legendre.leggauss; w = 1 / ((1 - x^2) P_n'(x)^2) on [0, 1])
 * and rounded to 21 significant digits.
 */
inline constexpr double GaussLegendre[6][6][2] = {
  { { 0.5, 1.0 } },
  { { 0.211324865405187117745, 0.5 }, { 0.788675134594812882255, 0.5 } },
  { { 0.112701665379258311482, 0.277777777777777777778 }, { 0.5, 0.444444444444444444444 },
    { 0.887298334620741688518, 0.277777777777777777778 } },
  { { 0.069431844202973712388, 0.173927422568726928687 },
    { 0.330009478207571867599, 0.326072577431273071313 },
    { 0.669990521792428132401, 0.326072577431273071313 },
    { 0.930568155797026287612, 0.173927422568726928687 } },
  { { 0.0469100770306680036012, 0.118463442528094543757 },
    { 0.230765344947158454482, 0.239314335249683234021 }, { 0.5, 0.284444444444444444444 },
    { 0.769234655052841545518, 0.239314335249683234021 },
    { 0.953089922969331996399, 0.118463442528094543757 } },
  { { 0.0337652428984239860938, 0.0856622461895851725201 },
    { 0.169395306766867743169, 0.180380786524069303785 },
    { 0.380690406958401545685, 0.233956967286345523695 },
    { 0.619309593041598454315, 0.233956967286345523695 },
    { 0.830604693233132256831, 0.180380786524069303785 },
    { 0.966234757101576013906, 0.0856622461895851725201 } },
};

/**
 * n-point Gauss-Jacobi rules for the weight (1 - u) on [0, 1] as {node, weight}
 * (weights sum to 1/2), n = 1 .. 6; exact for p(u) (1 - u) with deg p <= 2n - 1.
 * Nodes: roots of the Jacobi polynomial P_n^(1,0)(2u - 1) (mpmath, 40 digits,
 * started from scipy.special.roots_jacobi); weights from the moment equations
 * sum_i w_i u_i^k = 1 / ((k + 1)(k + 2)), k < n; rounded to 21 digits.
 */
inline constexpr double GaussJacobi10[6][6][2] = {
  { { 0.333333333333333333333, 0.5 } },
  { { 0.15505102572168219018, 0.318041381743977169394 },
    { 0.64494897427831780982, 0.181958618256022830606 } },
  { { 0.0885879595127039473955, 0.200931913738959630772 },
    { 0.409466864440734710865, 0.229241106359586246694 },
    { 0.787659461760847056025, 0.0698269799014541225339 } },
  { { 0.0571041961145176821931, 0.135506913431488116208 },
    { 0.27684301363812382768, 0.203464568010271360791 },
    { 0.583590432368916820057, 0.129847547608232440826 },
    { 0.860240135656219447848, 0.0311809709500080821739 } },
  { { 0.0398098570514687423408, 0.0967815902266516792744 },
    { 0.198013417873608172536, 0.167174638094369565492 },
    { 0.437974810247386144005, 0.146386987084669808698 },
    { 0.695464273353636094515, 0.0739088700726166703506 },
    { 0.901464914201173573877, 0.0157479145216922761853 } },
  { { 0.0293164271597848919721, 0.0723103307255086836555 },
    { 0.14807859966848429185, 0.135542497231518616841 },
    { 0.336984690281154299097, 0.140792553788198928119 },
    { 0.558671518771550132081, 0.0986611508906552641206 },
    { 0.769233862030054500917, 0.0439551655505089755082 },
    { 0.926945671319741114852, 0.00873830181360953175602 } },
};

/**
 * n-point Gauss-Jacobi rules for the weight (1 - u)^2 on [0, 1] as {node, weight} (weights
 * sum to 1/3), n = 1 .. 6; exact for p(u) (1 - u)^2 with deg p <= 2n - 1. Nodes: roots of the
 * Jacobi polynomial P_n^(2,0)(2u - 1) (mpmath, 40 digits, Newton started from
 * scipy.special.roots_jacobi); weights from the moment equations
 * sum_i w_i u_i^k = 2 / ((k + 1)(k + 2)(k + 3)), k < n, checked up to k = 2n - 1; rounded to
 * 21 digits.
 */
inline constexpr double GaussJacobi20[6][6][2] = {
  { { 0.25, 0.333333333333333333333 } },
  { { 0.122514822655441377867, 0.23254745125350790275 },
    { 0.5441518440112252888, 0.100785882079825430583 } },
  { { 0.0729940240731497321558, 0.157136361064886613318 },
    { 0.347003766038351884722, 0.146246269259866022004 },
    { 0.705002209888498383122, 0.0299507030085806980115 } },
  { { 0.0485005494469973292971, 0.110888415611277983683 },
    { 0.238600737551862305059, 0.143458789799214209048 },
    { 0.517047295104367502341, 0.0686338871729230753174 },
    { 0.795851417896772863303, 0.0103522407499180652844 } },
  { { 0.0345789399182150915245, 0.0817647842857709179049 },
    { 0.173480320771695723105, 0.126198961899911488029 },
    { 0.389886387065519328241, 0.0892001612215900001863 },
    { 0.634333472630886772347, 0.0320556007229619192547 },
    { 0.851054212947016418116, 0.00411382520309900795862 } },
  { { 0.0259045550936671927546, 0.0625387027265809378785 },
    { 0.131563941657985133987, 0.107376499736780632606 },
    { 0.30243691802289123275, 0.0945771867485412035683 },
    { 0.509036413164752084011, 0.0512895711296162102201 },
    { 0.715681127311713918768, 0.0157202971849450513279 },
    { 0.886805616177561866301, 0.00183107580686929773278 } },
};

/**
 * The line integral of the vector field F . dr along the segment a -> b with the n-point
 * Gauss-Legendre rule, added to `value`; false (with the point in `where`) on failure.
 */
template <typename Field>
bool IntegrateAlongSegment(const double a[3], const double b[3], int points, Field&& field,
  double& value, double where[3], double result[3])
{
  const double d[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double(*rule)[2] = GaussLegendre[points - 1];
  for (int q = 0; q < points; ++q)
  {
    const double s = rule[q][0];
    for (int i = 0; i < 3; ++i)
    {
      where[i] = a[i] + s * d[i];
    }
    if (!field(where, result))
    {
      return false;
    }
    value += rule[q][1] * (result[0] * d[0] + result[1] * d[1] + result[2] * d[2]);
  }
  return true;
}

/**
 * The flux of the vector field F through the triangle a -> b -> c (normal (b - a) x (c - a)),
 * with n x n points, added to `value`; false (with the point in `where`) on failure.
 */
template <typename Field>
bool IntegrateThroughTriangle(const double a[3], const double b[3], const double c[3],
  int points, Field&& field, double& value, double where[3], double result[3])
{
  const double ab[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double ac[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  // Area-weighted normal: F . n dA = F . (ab x ac) ds dt on the reference triangle.
  const double n[3] = { ab[1] * ac[2] - ab[2] * ac[1], ab[2] * ac[0] - ab[0] * ac[2],
    ab[0] * ac[1] - ab[1] * ac[0] };
  const double(*outer)[2] = GaussJacobi10[points - 1];
  const double(*inner)[2] = GaussLegendre[points - 1];
  for (int i = 0; i < points; ++i)
  {
    // (s, t) = (u, (1 - u) v): the unit square collapsed onto the triangle at corner b.
    const double s = outer[i][0];
    double sum = 0.0;
    for (int j = 0; j < points; ++j)
    {
      const double t = (1.0 - s) * inner[j][0];
      for (int m = 0; m < 3; ++m)
      {
        where[m] = a[m] + s * ab[m] + t * ac[m];
      }
      if (!field(where, result))
      {
        return false;
      }
      sum += inner[j][1] * (result[0] * n[0] + result[1] * n[1] + result[2] * n[2]);
    }
    value += outer[i][1] * sum;
  }
  return true;
}

/**
 * The signed integral of the scalar field f over the tetrahedron (a, b, c, d), with
 * n x n x n points, into `value` (det[b - a, c - a, d - a] > 0 for a positive one, so an
 * inverted cell integrates to -f); false (with the point in `where`) on failure.
 */
template <typename Field>
bool IntegrateOverTetrahedron(const double* const corners[4], int points, Field&& field,
  double& value, double where[3], double result[3])
{
  const double* a = corners[0];
  double edge[3][3]; // ab, ac, ad
  for (int e = 0; e < 3; ++e)
  {
    const double* p = corners[e + 1];
    for (int m = 0; m < 3; ++m)
    {
      edge[e][m] = p[m] - a[m];
    }
  }
  // Signed: dx dy dz = det[ab, ac, ad] ds dt dr, so an inverted cell integrates to -f.
  const double det = edge[0][0] * (edge[1][1] * edge[2][2] - edge[1][2] * edge[2][1]) -
    edge[0][1] * (edge[1][0] * edge[2][2] - edge[1][2] * edge[2][0]) +
    edge[0][2] * (edge[1][0] * edge[2][1] - edge[1][1] * edge[2][0]);
  const double(*first)[2] = GaussJacobi20[points - 1];
  const double(*second)[2] = GaussJacobi10[points - 1];
  const double(*third)[2] = GaussLegendre[points - 1];
  double sum = 0.0;
  for (int i = 0; i < points; ++i)
  {
    // (s, t, r) = (u, (1 - u) v, (1 - u)(1 - v) w), Jacobian (1 - u)^2 (1 - v): the unit
    // cube collapsed onto the unit tetrahedron.
    const double s = first[i][0];
    for (int j = 0; j < points; ++j)
    {
      const double t = (1.0 - s) * second[j][0];
      for (int q = 0; q < points; ++q)
      {
        const double r = (1.0 - s) * (1.0 - second[j][0]) * third[q][0];
        for (int m = 0; m < 3; ++m)
        {
          where[m] = a[m] + s * edge[0][m] + t * edge[1][m] + r * edge[2][m];
        }
        if (!field(where, result))
        {
          return false;
        }
        sum += first[i][1] * second[j][1] * third[q][1] * result[0];
      }
    }
  }
  value = det * sum;
  return true;
}
}

#endif
