// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECCurvature.h"
#include "vtkDECPropertyRange.h"

#include "vtkDECComplex.h"
#include "vtkDECFilterUtilities.h"
#include "vtkDECPartition.h"
#include "vtkDECVectorFieldsPrivate.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkDECCurvature);

vtkDECSetEnumPropertyMacro(vtkDECCurvature, Mass, MASS_BARYCENTRIC, MASS_CIRCUMCENTRIC, MASS_MIXED);
vtkDECSetClampedPropertyMacro(vtkDECCurvature, BoundaryHandling, int, BOUNDARY_INTERIOR_AVERAGE, BOUNDARY_NAN);
vtkDECSetClampedPropertyMacro(vtkDECCurvature, ClampWarningTolerance, double, 0.0, VTK_DOUBLE_MAX);

namespace utils = vtkDECFilterUtilities;

namespace
{
/// H, K, the principal curvatures and what was clamped, per vertex (see the class documentation).
struct VertexCurvatures
{
  Eigen::VectorXd H, K, K1, K2;
  Eigen::MatrixXd MeanNormal; // Hn, divided by the mass here
  vtkIdType NonPositive = 0, FirstNonPositive = -1, Clamped = 0, WorstClamped = -1;
  double MaxClamp = 0.0, MaxInteriorClamp = 0.0;
};

/// From the mean curvature normal K x / 2 (not yet divided by the mass), the
/// unit vertex normals and the angle defects; `computeBoundary` counts clamps
/// on the boundary too.
VertexCurvatures ComputeCurvatures(vtkDECComplexPrivate& core, const Eigen::VectorXd& mass,
  Eigen::MatrixXd meanNormal, const vtkDECVectorFields::Field& normals,
  const std::vector<double>& defect, bool computeBoundary, vtkDECPartition& partition)
{
  const vtkIdType nv = core.NumberOfVertices;
  VertexCurvatures c;
  c.H = c.K = c.K1 = c.K2 = Eigen::VectorXd::Zero(nv);
  Eigen::VectorXd &H = c.H, &K = c.K, &k1 = c.K1, &k2 = c.K2;
  vtkIdType &nonPositive = c.NonPositive, &firstNonPositive = c.FirstNonPositive;
  vtkIdType &clamped = c.Clamped, &worstClamped = c.WorstClamped;
  // Where H^2 and |K| are both below flat = 1e-10 / (mean edge length)^2 the
  // vertex is flat up to rounding: H^2 - K is taken as 0 (its square root would
  // magnify rounding noise to ~1e-8 / length) and no clamp is counted.
  // The mean over the whole mesh (every piece of a distributed run uses the same).
  const double mean = partition.MeanEdgeLength();
  const double flat = mean > 0.0 ? 1e-10 / (mean * mean) : 0.0;
  double &maxClamp = c.MaxClamp, &maxInteriorClamp = c.MaxInteriorClamp;
  for (vtkIdType v = 0; v < nv; ++v)
  {
    if (!core.VertexIsReferenced[v])
    {
      meanNormal.row(v).setZero();
      continue;
    }
    if (!(mass[v] > 0.0))
    {
      if (nonPositive++ == 0)
      {
        firstNonPositive = v;
      }
      meanNormal.row(v).setZero();
      continue;
    }
    meanNormal.row(v) /= mass[v];
    const double nn = normals.row(v).norm();
    H[v] = nn > 0.0 ? meanNormal.row(v).dot(normals.row(v)) / nn : 0.0;
    K[v] = defect[v] / mass[v];
    const double discriminant = H[v] * H[v] - K[v];
    const double scale = std::max(H[v] * H[v], std::abs(K[v]));
    // Counted where owned (a distributed run sums the counts over the ranks).
    if (discriminant < 0.0 && scale > flat && (computeBoundary || !core.VertexIsBoundary[v]) &&
      partition.OwnsVertex(v))
    {
      ++clamped;
      const double relative = -discriminant / scale;
      maxClamp = std::max(maxClamp, relative);
      if (!core.VertexIsBoundary[v] && relative > maxInteriorClamp)
      {
        maxInteriorClamp = relative;
        worstClamped = v;
      }
    }
    const double root = scale > flat ? std::sqrt(std::max(discriminant, 0.0)) : 0.0;
    k1[v] = H[v] + root;
    k2[v] = H[v] - root;
  }
  c.MeanNormal = std::move(meanNormal);
  return c;
}

/// Replace the values at boundary vertices by the average over their interior
/// neighbours (BOUNDARY_INTERIOR_AVERAGE), 0 (BOUNDARY_ZERO) or NaN
/// (BOUNDARY_NAN). Returns the number of boundary vertices.
vtkIdType ReplaceBoundaryValues(vtkDECComplexPrivate& core, int handling, VertexCurvatures& c)
{
  const vtkIdType nv = core.NumberOfVertices;
  Eigen::VectorXd &H = c.H, &K = c.K, &k1 = c.K1, &k2 = c.K2;
  Eigen::MatrixXd& meanNormal = c.MeanNormal;
  const bool computeBoundary = handling == vtkDECCurvature::BOUNDARY_COMPUTE;
  vtkIdType nBoundary = 0;
  for (vtkIdType v = 0; v < nv; ++v)
  {
    nBoundary += core.VertexIsBoundary[v] ? 1 : 0;
  }
  if (nBoundary > 0 && !computeBoundary)
  {
    Eigen::MatrixXd scalars(nv, 4);
    scalars << H, K, k1, k2;
    Eigen::MatrixXd replaced = Eigen::MatrixXd::Zero(nv, 7);
    if (handling == vtkDECCurvature::BOUNDARY_INTERIOR_AVERAGE)
    {
      Eigen::VectorXd count = Eigen::VectorXd::Zero(nv);
      for (vtkIdType e = 0; e < core.NumberOfEdges(); ++e)
      {
        for (int s = 0; s < 2; ++s)
        {
          const vtkIdType v = core.Edges[e][s], w = core.Edges[e][1 - s];
          if (core.VertexIsBoundary[v] && !core.VertexIsBoundary[w])
          {
            replaced.row(v).head<4>() += scalars.row(w);
            replaced.row(v).tail<3>() += meanNormal.row(w);
            count[v] += 1.0;
          }
        }
      }
      for (vtkIdType v = 0; v < nv; ++v)
      {
        if (count[v] > 0.0)
        {
          replaced.row(v) /= count[v];
        }
      }
    }
    else if (handling == vtkDECCurvature::BOUNDARY_NAN)
    {
      replaced.setConstant(std::numeric_limits<double>::quiet_NaN());
    }
    for (vtkIdType v = 0; v < nv; ++v)
    {
      if (core.VertexIsBoundary[v])
      {
        H[v] = replaced(v, 0);
        K[v] = replaced(v, 1);
        k1[v] = replaced(v, 2);
        k2[v] = replaced(v, 3);
        meanNormal.row(v) = replaced.row(v).tail<3>();
      }
    }
  }
  return nBoundary;
}
}

int vtkDECCurvature::Execute(vtkDECExecution& execution)
{
  vtkPolyData* output = execution.Output;
  vtkDECComplex* complex = execution.Complex;
  auto& core = complex->GetPrivate();
  const vtkIdType nv = core.NumberOfVertices;

  utils::LaplaceOptions options;
  options.Formulation = vtkDECOptions::Circumcentric; // cotan
  options.Mass = this->Mass;
  // The mean curvature normal is defined by the plain cotan Laplacian of the coordinates (the
  // intrinsic Delaunay triangulation does not carry the embedding); only new triangles help.
  options.NegativeWeightsRemedy = "the mean curvature normal is the standard cotan one all the "
                                  "same; only remeshing the input removes them (DEC Prepare Mesh "
                                  "keeps the triangles' shapes)";
  utils::LaplaceSystem system;
  std::string error;
  if (!utils::BuildLaplaceSystem(this, core, options, system, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  this->UpdateProgress(0.2);
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }

  // Hn = -(1/2) Delta x = (1/2) M^-1 K x.
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>> x(
    core.Points.data(), nv, 3);
  Eigen::MatrixXd meanNormalSum = 0.5 * (system.Stiffness * x);

  // Unit area-weighted vertex normals from the triangles' vertex order (0 where they cancel).
  const vtkDECVectorFields::Field normals = vtkDECVectorFields::VertexNormals(core);
  const std::vector<double>& defect = core.VertexAngleDefects(); // as vtkDECAngleDefect
  this->UpdateProgress(0.5);
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }

  VertexCurvatures curvatures = ComputeCurvatures(core, system.Mass, std::move(meanNormalSum),
    normals, defect, this->BoundaryHandling == BOUNDARY_COMPUTE, *execution.Partition);
  const vtkIdType nonPositive = curvatures.NonPositive, firstNonPositive = curvatures.FirstNonPositive;
  const vtkIdType clamped = curvatures.Clamped, worstClamped = curvatures.WorstClamped;
  const double maxClamp = curvatures.MaxClamp, maxInteriorClamp = curvatures.MaxInteriorClamp;
  if (nonPositive > 0)
  {
    vtkWarningMacro(<< nonPositive << " vertices (first: " << firstNonPositive
                    << ") " << utils::NonPositiveMassAdvice(this->Mass)
                    << "; their curvatures are set to 0");
  }
  if (clamped > 0 && maxInteriorClamp > this->ClampWarningTolerance)
  {
    vtkWarningMacro(<< clamped << " vertices have H^2 < K; the largest relative difference (K - "
                       "H^2) / max(H^2, |K|) at an interior vertex = "
                    << maxInteriorClamp << " (vertex " << worstClamped
                    << ") exceeds ClampWarningTolerance; principal curvatures there are set to H");
  }
  this->UpdateProgress(0.7);

  const vtkIdType nBoundary = ReplaceBoundaryValues(core, this->BoundaryHandling, curvatures);
  if (nBoundary > 0 && this->BoundaryHandling == BOUNDARY_NAN)
  {
    vtkWarningMacro(<< nBoundary << " boundary vertices get NaN curvatures (BoundaryHandling NaN)");
  }
  const Eigen::VectorXd &H = curvatures.H, &K = curvatures.K, &k1 = curvatures.K1,
                        &k2 = curvatures.K2;
  const Eigen::MatrixXd& meanNormal = curvatures.MeanNormal;
  if (this->CheckAbort())
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }
  this->UpdateProgress(0.9);

  auto store = [&](const Eigen::VectorXd& values, const char* name) {
    Eigen::Map<const Eigen::MatrixXd> column(values.data(), nv, 1);
    utils::StoreForm(output, complex, utils::Element::Vertex, column, name, 0, false);
  };
  store(K, "GaussianCurvature");
  store(k1, "PrincipalCurvature1");
  store(k2, "PrincipalCurvature2");
  utils::StoreForm(
    output, complex, utils::Element::Vertex, meanNormal, "MeanCurvatureNormal", 0, false);
  store(H, "MeanCurvature"); // last: the active scalars

  auto boundary = vtkSmartPointer<vtkUnsignedCharArray>::New();
  boundary->SetName("IsBoundary");
  boundary->SetNumberOfValues(nv);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    boundary->SetValue(v, core.VertexIsBoundary[v]);
  }
  output->GetPointData()->RemoveArray("IsBoundary");
  output->GetPointData()->AddArray(boundary);

  execution.Globals->Add("NumberOfClampedVertices", static_cast<double>(clamped),
    vtkDECGlobalValues::Reduction::Sum, true);
  execution.Globals->Add("MaximumClampedAmount", maxClamp, vtkDECGlobalValues::Reduction::Max, false);
  utils::AddEdgesArray(output, complex);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkDECCurvature::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mass: " << this->Mass << "\n";
  os << indent << "BoundaryHandling: " << this->BoundaryHandling << "\n";
  os << indent << "ClampWarningTolerance: " << this->ClampWarningTolerance << "\n";
}
