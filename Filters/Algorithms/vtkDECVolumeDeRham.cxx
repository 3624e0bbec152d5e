// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECVolumeDeRham.h"
#include "vtkDECPropertyRange.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDECComplex.h"
#include "vtkDECFilterUtilities.h"
#include "vtkDECVolumeUtilities.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkFunctionParser.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <sstream>
#include <string>

vtkStandardNewMacro(vtkDECVolumeDeRham);

vtkDECSetClampedPropertyMacro(vtkDECVolumeDeRham, Degree, int, 0, 3);
vtkDECSetClampedPropertyMacro(vtkDECVolumeDeRham, QuadraturePoints, int, 1, 6);

// The expression machinery (parser, division check, evaluator) and the Gauss-Legendre and
// Gauss-Jacobi (1 - u) tables are those of vtkDECDeRham.cxx, where they are file-local: the
// volume map evaluates the same expressions the same way.
namespace
{
namespace volume = vtkDECVolumeUtilities;
using Core = vtkDECComplexPrivate;

/**
 * n-point Gauss-Legendre rules on [0, 1] as {node, weight} (weights sum to 1),
 * n = 1 .. 6; exact for polynomials of degree <= 2n - 1. Computed once with
 * mpmath at 40 digits (Newton on the Legendre polynomial, started from
 * numpy.polynomial.legendre.leggauss; w = 1 / ((1 - x^2) P_n'(x)^2) on [0, 1])
 * and rounded to 21 significant digits.
 */
constexpr double GaussLegendre[6][6][2] = {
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
constexpr double GaussJacobi10[6][6][2] = {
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

/// vtkFunctionParser with its Parse() reachable, to tell syntax errors from evaluation errors.
class DeRhamParser : public vtkFunctionParser
{
public:
  static DeRhamParser* New();
  vtkTypeMacro(DeRhamParser, vtkFunctionParser);
  int ParseFunction() { return this->Parse(); }
  /// True when the parsed function divides a vector by a scalar somewhere.
  bool DividesVectors() const
  {
    for (int i = 0; i < this->ByteCodeSize; ++i)
    {
      if (this->ByteCode[i] == VTK_PARSER_VECTOR_OVER_SCALAR)
      {
        return true;
      }
    }
    return false;
  }

protected:
  DeRhamParser() = default;
  ~DeRhamParser() override = default;

private:
  DeRhamParser(const DeRhamParser&) = delete;
  void operator=(const DeRhamParser&) = delete;
};
vtkStandardNewMacro(DeRhamParser);

/// The text of a VTK error message without its "ERROR: In file, line / class (ptr): " prefix.
std::string StripVTKPrefix(const char* text)
{
  std::string message = text ? text : "";
  const std::string::size_type colon = message.rfind("): ");
  if (colon != std::string::npos)
  {
    message = message.substr(colon + 3);
  }
  while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back())))
  {
    message.pop_back();
  }
  return message;
}

/// End of the operand of a '/' that starts at `i`: an optional sign, then a
/// number, a name (with its call's parentheses) or a parenthesized group, then
/// any '^' power (which binds tighter than '/').
std::size_t OperandEnd(const std::string& text, std::size_t i)
{
  auto skipSpaces = [&]() {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i])))
    {
      ++i;
    }
  };
  auto skipGroup = [&]() { // text[i] == '('
    int depth = 0;
    for (; i < text.size(); ++i)
    {
      depth += text[i] == '(' ? 1 : (text[i] == ')' ? -1 : 0);
      if (depth == 0)
      {
        ++i;
        return;
      }
    }
  };
  skipSpaces();
  if (i < text.size() && (text[i] == '-' || text[i] == '+'))
  {
    ++i;
    skipSpaces();
  }
  if (i < text.size() && text[i] == '(')
  {
    skipGroup();
  }
  else if (i < text.size() && (std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '.'))
  {
    while (i < text.size() && (std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '.'))
    {
      ++i;
    }
    if (i < text.size() && (text[i] == 'e' || text[i] == 'E'))
    {
      ++i;
      if (i < text.size() && (text[i] == '-' || text[i] == '+'))
      {
        ++i;
      }
      while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])))
      {
        ++i;
      }
    }
  }
  else
  {
    while (i < text.size() && (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '_'))
    {
      ++i;
    }
    skipSpaces();
    if (i < text.size() && text[i] == '(')
    {
      skipGroup();
    }
  }
  skipSpaces();
  if (i < text.size() && text[i] == '^')
  {
    return OperandEnd(text, i + 1);
  }
  return i;
}

/**
 * The expression with every division a / b written a * (1 / (b)). VTK 9.2's
 * parser divides a vector by a zero scalar without a word (x*iHat/0 gives
 * x*iHat), but checks a scalar division; the rewritten expression divides only
 * scalars, so evaluating it tells whether any divisor is 0.
 */
std::string ScalarDivisions(const std::string& text)
{
  std::string result;
  for (std::size_t i = 0; i < text.size(); ++i)
  {
    if (text[i] != '/')
    {
      result += text[i];
      continue;
    }
    const std::size_t end = OperandEnd(text, i + 1);
    result += "*(1/(" + ScalarDivisions(text.substr(i + 1, end - i - 1)) + "))";
    i = end - 1;
  }
  return result;
}

/// One parser for one thread: the expression with the point variables bound.
class Evaluator
{
public:
  /// Parse; false with `error` when the expression is not valid.
  bool Initialize(const std::string& expression, std::string& error)
  {
    this->Observer->SetClientData(&this->Message);
    this->Observer->SetCallback(
      [](vtkObject*, unsigned long, void* clientData, void* callData) {
        auto* message = static_cast<std::string*>(clientData);
        if (message->empty())
        {
          *message = StripVTKPrefix(static_cast<const char*>(callData));
        }
      });
    this->Parser->AddObserver(vtkCommand::ErrorEvent, this->Observer);
    this->Parser->AddObserver(vtkCommand::WarningEvent, this->Observer);
    this->Parser->SetReplaceInvalidValues(false);
    const char* scalars[6] = { "x", "y", "z", "coordsX", "coordsY", "coordsZ" };
    for (int i = 0; i < 6; ++i)
    {
      this->Parser->SetScalarVariableValue(scalars[i], 0.0);
      this->Scalar[i] = this->Parser->GetScalarVariableIndex(scalars[i]);
    }
    this->Parser->SetVectorVariableValue("coords", 0.0, 0.0, 0.0);
    this->Coords = this->Parser->GetVectorVariableIndex("coords");
    this->Parser->SetFunction(expression.c_str());
    this->Message.clear();
    if (expression.empty() || !this->Parser->ParseFunction())
    {
      error = this->Message.empty() ? std::string("empty expression") : this->Message;
      return false;
    }
    // Only the variables the expression uses are set at every point.
    for (int i = 0; i < 6; ++i)
    {
      if (!this->Parser->GetScalarVariableNeeded(this->Scalar[i]))
      {
        this->Scalar[i] = -1;
      }
    }
    if (!this->Parser->GetVectorVariableNeeded(this->Coords))
    {
      this->Coords = -1;
    }
    if (this->Parser->DividesVectors())
    {
      this->Divisors = vtkSmartPointer<DeRhamParser>::New();
      this->Divisors->AddObserver(vtkCommand::ErrorEvent, this->Observer);
      this->Divisors->AddObserver(vtkCommand::WarningEvent, this->Observer);
      this->Divisors->SetReplaceInvalidValues(false);
      for (int i = 0; i < 6; ++i)
      {
        this->Divisors->SetScalarVariableValue(scalars[i], 0.0);
      }
      this->Divisors->SetVectorVariableValue("coords", 0.0, 0.0, 0.0);
      this->Divisors->SetFunction(ScalarDivisions(expression).c_str());
      if (!this->Divisors->ParseFunction())
      {
        this->Divisors = nullptr; // cannot check (should not happen): evaluate as VTK does
        this->Message.clear();
      }
    }
    return true;
  }

  /**
   * F(p) into out (1 value for scalar results, 3 for vectors); false on
   * failure (Reason() tells why). The result type must have been checked with
   * ResultType(): a result of the other type is an evaluation error here.
   */
  bool Evaluate(const double p[3], bool vector, double out[3])
  {
    this->SetPoint(p);
    if (this->Divisors)
    {
      // Only to see that no divisor is 0; the values come from the expression as written.
      for (int i = 0; i < 6; ++i)
      {
        this->Divisors->SetScalarVariableValue(i, p[i % 3]);
      }
      this->Divisors->SetVectorVariableValue(0, p[0], p[1], p[2]);
      if (this->Divisors->IsVectorResult())
      {
        this->Divisors->GetVectorResult();
      }
      else
      {
        this->Divisors->GetScalarResult();
      }
      if (!this->Message.empty())
      {
        out[0] = out[1] = out[2] = 0.0;
        return false;
      }
    }
    // One evaluation per point: Get*Result() evaluates (Is*Result() would do it again).
    if (vector)
    {
      const double* r = this->Parser->GetVectorResult();
      out[0] = r[0];
      out[1] = r[1];
      out[2] = r[2];
      return this->Message.empty() && std::isfinite(out[0]) && std::isfinite(out[1]) &&
        std::isfinite(out[2]);
    }
    out[0] = this->Parser->GetScalarResult();
    return this->Message.empty() && std::isfinite(out[0]);
  }

  /// The type of F(p): 1 scalar, 3 vector, 0 when the evaluation fails there.
  int ResultType(const double p[3])
  {
    this->SetPoint(p);
    if (this->Parser->IsScalarResult())
    {
      return 1;
    }
    return this->Message.empty() && this->Parser->IsVectorResult() ? 3 : 0;
  }

  /// Why the last Evaluate() failed (call right after it).
  std::string Reason(bool vector, const double out[3])
  {
    if (!this->Message.empty())
    {
      return this->Message;
    }
    std::ostringstream msg;
    msg.precision(17);
    msg << "non-finite value (" << out[0];
    if (vector)
    {
      msg << ", " << out[1] << ", " << out[2];
    }
    msg << ")";
    return msg.str();
  }

private:
  void SetPoint(const double p[3])
  {
    for (int i = 0; i < 6; ++i)
    {
      if (this->Scalar[i] >= 0)
      {
        this->Parser->SetScalarVariableValue(this->Scalar[i], p[i % 3]);
      }
    }
    if (this->Coords >= 0)
    {
      this->Parser->SetVectorVariableValue(this->Coords, p[0], p[1], p[2]);
    }
    this->Message.clear();
  }

  vtkNew<DeRhamParser> Parser;
  vtkSmartPointer<DeRhamParser> Divisors; // set when the expression divides a vector
  vtkNew<vtkCallbackCommand> Observer;
  std::string Message;
  int Scalar[6] = { -1, -1, -1, -1, -1, -1 };
  int Coords = -1;
};

/**
 * n-point Gauss-Jacobi rules for the weight (1 - u)^2 on [0, 1] as {node, weight} (weights
 * sum to 1/3), n = 1 .. 6; exact for p(u) (1 - u)^2 with deg p <= 2n - 1. Nodes: roots of the
 * Jacobi polynomial P_n^(2,0)(2u - 1) (mpmath, 40 digits, Newton started from
 * scipy.special.roots_jacobi); weights from the moment equations
 * sum_i w_i u_i^k = 2 / ((k + 1)(k + 2)(k + 3)), k < n, checked up to k = 2n - 1; rounded to
 * 21 digits.
 */
constexpr double GaussJacobi20[6][6][2] = {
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

/// Whether a form of this degree is the integral of a vector field (1, 2) or of a scalar (0, 3).
bool IsVectorDegree(int degree)
{
  return degree == 1 || degree == 2;
}

/// The elements of one degree and the quadrature of the expression over each of them.
struct Integrator
{
  const Core& Complex;
  int Degree = 1;
  int Points = 4;

  vtkIdType Count() const
  {
    switch (this->Degree)
    {
      case 0:
        return this->Complex.NumberOfVertices;
      case 1:
        return this->Complex.NumberOfEdges();
      case 2:
        return this->Complex.NumberOfTriangles();
      default:
        return this->Complex.NumberOfTetrahedra();
    }
  }

  /// Integral of the expression over element k; false (with the point in `where`) on failure.
  bool Integrate(Evaluator& evaluator, vtkIdType k, double& value, double where[3],
    double result[3]) const
  {
    value = 0.0;
    switch (this->Degree)
    {
      case 0:
        return this->Sample(evaluator, k, value, where, result);
      case 1:
        return this->Edge(evaluator, k, value, where, result);
      case 2:
        return this->Triangle(evaluator, k, value, where, result);
      default:
        return this->Tetrahedron(evaluator, k, value, where, result);
    }
  }

private:
  bool Sample(Evaluator& evaluator, vtkIdType k, double& value, double where[3],
    double result[3]) const
  {
    if (!this->Complex.VertexIsReferenced[k])
    {
      return true; // not part of the complex: 0
    }
    const double* p = this->Complex.Point(k);
    std::copy(p, p + 3, where);
    if (!evaluator.Evaluate(p, false, result))
    {
      return false;
    }
    value = result[0];
    return true;
  }

  bool Edge(Evaluator& evaluator, vtkIdType k, double& value, double where[3],
    double result[3]) const
  {
    const auto& edge = this->Complex.Edges[k];
    const double* a = this->Complex.Point(edge[0]);
    const double* b = this->Complex.Point(edge[1]);
    const double d[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double(*rule)[2] = GaussLegendre[this->Points - 1];
    for (int q = 0; q < this->Points; ++q)
    {
      for (int i = 0; i < 3; ++i)
      {
        where[i] = a[i] + rule[q][0] * d[i];
      }
      if (!evaluator.Evaluate(where, true, result))
      {
        return false;
      }
      value += rule[q][1] * (result[0] * d[0] + result[1] * d[1] + result[2] * d[2]);
    }
    return true;
  }

  bool Triangle(Evaluator& evaluator, vtkIdType k, double& value, double where[3],
    double result[3]) const
  {
    const auto& tri = this->Complex.Triangles[k];
    const double* a = this->Complex.Point(tri[0]);
    const double* b = this->Complex.Point(tri[1]);
    const double* c = this->Complex.Point(tri[2]);
    const double ab[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double ac[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    // Area-weighted normal of i -> j -> k: F . n dA = F . (ab x ac) ds dt on the unit triangle.
    const double n[3] = { ab[1] * ac[2] - ab[2] * ac[1], ab[2] * ac[0] - ab[0] * ac[2],
      ab[0] * ac[1] - ab[1] * ac[0] };
    const double(*outer)[2] = GaussJacobi10[this->Points - 1];
    const double(*inner)[2] = GaussLegendre[this->Points - 1];
    for (int i = 0; i < this->Points; ++i)
    {
      // (s, t) = (u, (1 - u) v): the unit square collapsed onto the triangle at corner b.
      const double s = outer[i][0];
      double sum = 0.0;
      for (int j = 0; j < this->Points; ++j)
      {
        const double t = (1.0 - s) * inner[j][0];
        for (int m = 0; m < 3; ++m)
        {
          where[m] = a[m] + s * ab[m] + t * ac[m];
        }
        if (!evaluator.Evaluate(where, true, result))
        {
          return false;
        }
        sum += inner[j][1] * (result[0] * n[0] + result[1] * n[1] + result[2] * n[2]);
      }
      value += outer[i][1] * sum;
    }
    return true;
  }

  bool Tetrahedron(Evaluator& evaluator, vtkIdType k, double& value, double where[3],
    double result[3]) const
  {
    const auto& tet = this->Complex.Tetrahedra[k];
    const double* a = this->Complex.Point(tet[0]);
    double edge[3][3]; // ab, ac, ad
    for (int e = 0; e < 3; ++e)
    {
      const double* p = this->Complex.Point(tet[e + 1]);
      for (int m = 0; m < 3; ++m)
      {
        edge[e][m] = p[m] - a[m];
      }
    }
    // Signed: dx dy dz = det[ab, ac, ad] ds dt dr, so an inverted cell integrates to -f.
    const double det = edge[0][0] * (edge[1][1] * edge[2][2] - edge[1][2] * edge[2][1]) -
      edge[0][1] * (edge[1][0] * edge[2][2] - edge[1][2] * edge[2][0]) +
      edge[0][2] * (edge[1][0] * edge[2][1] - edge[1][1] * edge[2][0]);
    const double(*first)[2] = GaussJacobi20[this->Points - 1];
    const double(*second)[2] = GaussJacobi10[this->Points - 1];
    const double(*third)[2] = GaussLegendre[this->Points - 1];
    double sum = 0.0;
    for (int i = 0; i < this->Points; ++i)
    {
      // (s, t, r) = (u, (1 - u) v, (1 - u)(1 - v) w), Jacobian (1 - u)^2 (1 - v): the unit
      // cube collapsed onto the unit tetrahedron.
      const double s = first[i][0];
      for (int j = 0; j < this->Points; ++j)
      {
        const double t = (1.0 - s) * second[j][0];
        for (int q = 0; q < this->Points; ++q)
        {
          const double r = (1.0 - s) * (1.0 - second[j][0]) * third[q][0];
          for (int m = 0; m < 3; ++m)
          {
            where[m] = a[m] + s * edge[0][m] + t * edge[1][m] + r * edge[2][m];
          }
          if (!evaluator.Evaluate(where, false, result))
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
};

/// vtkSMPTools functor: one Evaluator per thread, records the first failing element.
struct DeRhamWorker
{
  const Integrator& Integrate;
  const std::string& Expression;
  double* Values;
  std::atomic<vtkIdType> FirstFailure;
  vtkSMPThreadLocal<Evaluator*> Evaluators; // owned; vtkSMPThreadLocal copies its exemplar

  DeRhamWorker(const Integrator& integrate, const std::string& expression, double* values)
    : Integrate(integrate)
    , Expression(expression)
    , Values(values)
    , FirstFailure(-1)
    , Evaluators(nullptr)
  {
  }

  ~DeRhamWorker()
  {
    for (Evaluator* evaluator : this->Evaluators)
    {
      delete evaluator;
    }
  }

  DeRhamWorker(const DeRhamWorker&) = delete;
  void operator=(const DeRhamWorker&) = delete;

  void Initialize()
  {
    Evaluator*& evaluator = this->Evaluators.Local();
    if (!evaluator)
    {
      evaluator = new Evaluator;
      std::string ignored; // parsed successfully on the main thread already
      evaluator->Initialize(this->Expression, ignored);
    }
  }

  void operator()(vtkIdType begin, vtkIdType end)
  {
    Evaluator& evaluator = *this->Evaluators.Local();
    double where[3], result[3];
    for (vtkIdType k = begin; k < end; ++k)
    {
      if (!this->Integrate.Integrate(evaluator, k, this->Values[k], where, result))
      {
        vtkIdType current = this->FirstFailure.load();
        while ((current < 0 || k < current) &&
          !this->FirstFailure.compare_exchange_weak(current, k))
        {
        }
        return;
      }
    }
  }

  void Reduce() {}
};

/// "vertex 9", "edge 12 = (3, 7)", "triangle 5 = (1, 2, 4)", "tetrahedron 8 (cell 8) = (...)".
std::string DescribeElement(const Core& core, int degree, vtkIdType k)
{
  std::ostringstream msg;
  if (degree == 0)
  {
    msg << "vertex " << k;
  }
  else if (degree == 1)
  {
    msg << "edge " << k << " = (" << core.Edges[k][0] << ", " << core.Edges[k][1] << ")";
  }
  else if (degree == 2)
  {
    const auto& t = core.Triangles[k];
    msg << "triangle " << k << " = (" << t[0] << ", " << t[1] << ", " << t[2] << ")";
  }
  else
  {
    const auto& t = core.Tetrahedra[k];
    msg << "tetrahedron " << k << " (cell " << k << ") = (" << t[0] << ", " << t[1] << ", "
        << t[2] << ", " << t[3] << ")";
  }
  return msg.str();
}

/// The closed-form integrals of the linear interpolant of the point values F.
bool IntegrateInterpolant(const Core& core, int degree, const Eigen::MatrixXd& F,
  Eigen::VectorXd& values, vtkIdType& firstBad)
{
  firstBad = -1;
  if (degree == 0)
  {
    values = F.col(0);
    for (vtkIdType v = 0; v < core.NumberOfVertices; ++v)
    {
      if (!core.VertexIsReferenced[v])
      {
        values[v] = 0.0;
      }
    }
  }
  else if (degree == 1)
  {
    const vtkIdType ne = core.NumberOfEdges();
    values.resize(ne);
    vtkSMPTools::For(0, ne, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType e = begin; e < end; ++e)
      {
        const vtkIdType i = core.Edges[e][0], j = core.Edges[e][1];
        const double* a = core.Point(i);
        const double* b = core.Point(j);
        double sum = 0.0;
        for (int m = 0; m < 3; ++m)
        {
          sum += 0.5 * (F(i, m) + F(j, m)) * (b[m] - a[m]);
        }
        values[e] = sum;
      }
    });
  }
  else if (degree == 2)
  {
    const vtkIdType nf = core.NumberOfTriangles();
    values.resize(nf);
    vtkSMPTools::For(0, nf, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType t = begin; t < end; ++t)
      {
        const auto& tri = core.Triangles[t];
        const double* a = core.Point(tri[0]);
        const double* b = core.Point(tri[1]);
        const double* c = core.Point(tri[2]);
        const double ab[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
        const double ac[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
        const double n[3] = { ab[1] * ac[2] - ab[2] * ac[1], ab[2] * ac[0] - ab[0] * ac[2],
          ab[0] * ac[1] - ab[1] * ac[0] };
        double sum = 0.0;
        for (int m = 0; m < 3; ++m)
        {
          // Mean of the linear field (its centroid value) times the area vector n / 2.
          sum += (F(tri[0], m) + F(tri[1], m) + F(tri[2], m)) / 3.0 * 0.5 * n[m];
        }
        values[t] = sum;
      }
    });
  }
  else
  {
    const vtkIdType nt = core.NumberOfTetrahedra();
    values.resize(nt);
    vtkSMPTools::For(0, nt, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType t = begin; t < end; ++t)
      {
        const auto& tet = core.Tetrahedra[t];
        const double* a = core.Point(tet[0]);
        double e[3][3];
        for (int k = 0; k < 3; ++k)
        {
          for (int m = 0; m < 3; ++m)
          {
            e[k][m] = core.Point(tet[k + 1])[m] - a[m];
          }
        }
        const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
          e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
          e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
        // Mean of the linear field (its centroid value) times the signed volume det / 6.
        values[t] = (F(tet[0], 0) + F(tet[1], 0) + F(tet[2], 0) + F(tet[3], 0)) / 4.0 * det / 6.0;
      }
    });
  }
  for (vtkIdType k = 0; k < values.size(); ++k)
  {
    if (!std::isfinite(values[k]))
    {
      firstBad = k;
      return false;
    }
  }
  return true;
}

/// The point array the map integrates with UseInputArray; false with `error`.
bool ReadPointArray(vtkInformation* arrayInfo, vtkUnstructuredGrid* input, vtkDECComplex* complex,
  int degree, volume::Form& form, std::string& error)
{
  const bool named = arrayInfo && arrayInfo->Has(vtkDataObject::FIELD_NAME()) &&
    arrayInfo->Get(vtkDataObject::FIELD_NAME()) && *arrayInfo->Get(vtkDataObject::FIELD_NAME());
  if (named)
  {
    return volume::ReadSelectedForm(arrayInfo, input, complex, form, error);
  }
  // The default: the active point vectors (Degrees 1, 2) or scalars (0, 3).
  vtkDataArray* active = IsVectorDegree(degree) ? input->GetPointData()->GetVectors()
                                                : input->GetPointData()->GetScalars();
  if (!active)
  {
    error = std::string("UseInputArray is on, no input array is selected and the grid has no "
                        "active point ") +
      (IsVectorDegree(degree) ? "vectors" : "scalars") +
      ": pick the point array as the filter's Input Array (in Python: "
      "SetInputArrayToProcess(0, 0, 0, 0, name))";
    return false;
  }
  return volume::ReadForm(active, vtkDataObject::FIELD_ASSOCIATION_POINTS, complex, form, error);
}

/// The de Rham map of the point array (its linear interpolant); false on an error, reported.
bool IntegrateInputArray(vtkDECVolumeDeRham* self, vtkDECVolumeExecution& execution,
  Eigen::VectorXd& values)
{
  const int degree = self->GetDegree();
  vtkDECComplex* complex = execution.Complex;
  const Core& core = complex->GetPrivate();
  volume::Form form;
  std::string error;
  if (!ReadPointArray(self->GetInputArrayInformation(0), execution.Input, complex, degree, form,
        error))
  {
    vtkErrorWithObjectMacro(self, << error);
    return false;
  }
  const std::string name = form.Array->GetName() ? form.Array->GetName() : "(unnamed)";
  if (form.Where != volume::Element::Vertex)
  {
    vtkErrorWithObjectMacro(self, << "the de Rham map interpolates a point array; '" << name
                                  << "' is on " << volume::ElementName(form.Where));
    return false;
  }
  const int needed = IsVectorDegree(degree) ? 3 : 1;
  if (form.Values.cols() != needed)
  {
    vtkErrorWithObjectMacro(self, << "the de Rham map of degree " << degree << " needs a "
                                  << needed << "-component point array; '" << name << "' has "
                                  << form.Values.cols());
    return false;
  }
  vtkIdType bad = -1;
  if (!IntegrateInterpolant(core, degree, form.Values, values, bad))
  {
    vtkErrorWithObjectMacro(self, << "the de Rham map of '" << name << "' is not finite on "
                                  << DescribeElement(core, degree, bad));
    return false;
  }
  return true;
}

enum class Outcome
{
  Failed,
  Done,
  Aborted
};

/// The de Rham map of the Expression by quadrature, in parallel blocks between abort checks.
Outcome IntegrateExpression(
  vtkDECVolumeDeRham* self, const Core& core, Evaluator& mainEvaluator, Eigen::VectorXd& values)
{
  const int degree = self->GetDegree();
  const bool vector = IsVectorDegree(degree);
  const std::string expression = self->GetExpression();
  Integrator integrator{ core, degree, self->GetQuadraturePoints() };
  const vtkIdType count = integrator.Count();
  values.setZero(count);

  // Type check once, at the first point of the grid, so that a scalar/vector mismatch is
  // reported as such rather than on some element.
  vtkIdType first = 0;
  while (first < core.NumberOfVertices && !core.VertexIsReferenced[first])
  {
    ++first;
  }
  const int type = first < core.NumberOfVertices ? mainEvaluator.ResultType(core.Point(first)) : 0;
  if (type == (vector ? 1 : 3))
  {
    vtkErrorWithObjectMacro(self, << "the Expression \"" << expression << "\" gives a "
                                  << (vector ? "scalar" : "vector") << ", but Degree " << degree
                                  << " needs a "
                                  << (vector ? "vector field, e.g. \"-y*iHat + x*jHat\""
                                             : "scalar field, e.g. \"x*y\""));
    return Outcome::Failed;
  }

  // Inside a block, the elements are shared between threads.
  DeRhamWorker worker(integrator, expression, values.data());
  const vtkIdType block = degree == 3 ? 8192 : 65536;
  for (vtkIdType begin = 0; begin < count; begin += block)
  {
    const vtkIdType end = std::min(count, begin + block);
    vtkSMPTools::For(begin, end, worker);
    if (worker.FirstFailure.load() >= 0)
    {
      break;
    }
    if (self->CheckAbort())
    {
      return Outcome::Aborted;
    }
    self->UpdateProgress(0.05 + 0.9 * static_cast<double>(end) / static_cast<double>(count));
  }
  const vtkIdType bad = worker.FirstFailure.load();
  if (bad >= 0)
  {
    // Evaluate the failing element again on this thread to tell why.
    double value, where[3] = { 0, 0, 0 }, result[3] = { 0, 0, 0 };
    std::string reason = "evaluation failed";
    if (!integrator.Integrate(mainEvaluator, bad, value, where, result))
    {
      reason = mainEvaluator.Reason(vector, result);
    }
    vtkErrorWithObjectMacro(self, << "the Expression \"" << expression
                                  << "\" cannot be evaluated on "
                                  << DescribeElement(core, degree, bad) << " at (" << where[0]
                                  << ", " << where[1] << ", " << where[2] << "): " << reason);
    return Outcome::Failed;
  }
  return Outcome::Done;
}
}

vtkDECVolumeDeRham::vtkDECVolumeDeRham()
{
  this->SetNumberOfOutputPorts(3); // ports 1, 2: the 1- and 2-forms on the edges, triangles
}

int vtkDECVolumeDeRham::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  std::string error;
  // Parse before touching the grid: a bad expression is reported as such.
  Evaluator evaluator;
  if (!this->UseInputArray && !evaluator.Initialize(this->Expression, error))
  {
    vtkErrorMacro(<< "cannot parse the Expression \"" << this->Expression << "\": " << error);
    for (int port = 0; port < this->GetNumberOfOutputPorts(); ++port)
    {
      if (vtkDataObject* output = vtkDataObject::GetData(outputVector, port))
      {
        output->Initialize();
      }
    }
    return 0;
  }
  return this->Superclass::RequestData(request, inputVector, outputVector);
}

int vtkDECVolumeDeRham::Execute(vtkDECVolumeExecution& execution)
{
  const int degree = this->Degree;
  std::string error;
  Evaluator mainEvaluator;
  if (!this->UseInputArray && !mainEvaluator.Initialize(this->Expression, error))
  {
    vtkErrorMacro(<< "cannot parse the Expression \"" << this->Expression << "\": " << error);
    return 0;
  }
  const Core& core = execution.Complex->GetPrivate();
  Eigen::VectorXd values;
  const Outcome outcome = this->UseInputArray
    ? (IntegrateInputArray(this, execution, values) ? Outcome::Done : Outcome::Failed)
    : IntegrateExpression(this, core, mainEvaluator, values);
  if (outcome == Outcome::Aborted)
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }
  if (outcome == Outcome::Failed)
  {
    return 0;
  }
  const volume::Element where[4] = { volume::Element::Vertex, volume::Element::Edge,
    volume::Element::Triangle, volume::Element::Tetrahedron };
  volume::StoreForm(execution.Output, where[degree], values, this->OutputArrayName, degree, false);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkDECVolumeDeRham::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Degree: " << this->Degree << "\n";
  os << indent << "Expression: " << this->Expression << "\n";
  os << indent << "UseInputArray: " << this->UseInputArray << "\n";
  os << indent << "QuadraturePoints: " << this->QuadraturePoints << "\n";
  os << indent << "OutputArrayName: " << this->OutputArrayName << "\n";
}
