// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECDeRhamMapPrivate.h"
#include "vtkDECExpressionPrivate.h"
#include "vtkDECQuadraturePrivate.h"

#include "vtkAlgorithm.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSetGet.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <sstream>

namespace vtkDECDeRhamMap
{
namespace
{
using Core = vtkDECComplexPrivate;
using Evaluator = vtkDECExpressionEvaluator;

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
    const bool vector = IsVectorDegree(this->Degree);
    auto field = [&evaluator, vector](const double* p, double* out) {
      return evaluator.Evaluate(p, vector, out);
    };
    switch (this->Degree)
    {
      case 0:
        return this->Sample(evaluator, k, value, where, result);
      case 1:
      {
        const auto& edge = this->Complex.Edges[k];
        return vtkDECQuadrature::IntegrateAlongSegment(this->Complex.Point(edge[0]),
          this->Complex.Point(edge[1]), this->Points, field, value, where, result);
      }
      case 2:
      {
        const auto& tri = this->Complex.Triangles[k];
        return vtkDECQuadrature::IntegrateThroughTriangle(this->Complex.Point(tri[0]),
          this->Complex.Point(tri[1]), this->Complex.Point(tri[2]), this->Points, field, value,
          where, result);
      }
      default:
      {
        const auto& tet = this->Complex.Tetrahedra[k];
        const double* corners[4] = { this->Complex.Point(tet[0]), this->Complex.Point(tet[1]),
          this->Complex.Point(tet[2]), this->Complex.Point(tet[3]) };
        return vtkDECQuadrature::IntegrateOverTetrahedron(
          corners, this->Points, field, value, where, result);
      }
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
}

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

bool ParseExpression(vtkAlgorithm* self, const std::string& expression, Evaluator& evaluator)
{
  std::string error;
  if (!evaluator.Initialize(expression, error))
  {
    vtkErrorWithObjectMacro(
      self, << "cannot parse the Expression \"" << expression << "\": " << error);
    return false;
  }
  return true;
}

Outcome IntegrateExpression(vtkAlgorithm* self, const Core& core, int degree,
  const std::string& expression, int points, Eigen::VectorXd& values)
{
  // The parser of this thread; each of the others gets its own in DeRhamWorker::Initialize().
  Evaluator mainEvaluator;
  if (!ParseExpression(self, expression, mainEvaluator))
  {
    return Outcome::Failed;
  }
  const bool vector = IsVectorDegree(degree);
  Integrator integrator{ core, degree, points };
  const vtkIdType count = integrator.Count();
  values.setZero(count);

  // Type check once, at the first point of the complex, so that a scalar/vector mismatch is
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

  // Inside a block, the elements are shared between threads (n^3 points per tetrahedron:
  // smaller blocks, so that an abort is seen as soon).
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
