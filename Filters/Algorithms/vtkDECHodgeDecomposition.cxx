// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECHodgeDecomposition.h"
#include "vtkDECPropertyRange.h"

#include "vtkDECComplex.h"
#include "vtkDECDistributedHodge.h"
#include "vtkDECDistributedSolver.h"
#include "vtkDECPartition.h"
#include "vtkDECFilterUtilities.h"
#include "vtkDECHodgeSolver.h"
#include "vtkDECLinearSolver.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkDECHodgeDecomposition);


namespace utils = vtkDECFilterUtilities;
using SparseMatrix = vtkDECComplexPrivate::SparseMatrix;
using Triplet = vtkDECComplexPrivate::Triplet;

/// The solver; it holds its two factors between executions.
struct vtkDECHodgeDecomposition::vtkInternals
{
  vtkDECHodgeSolver Solver;
};

vtkDECHodgeDecomposition::vtkDECHodgeDecomposition()
  : vtkDECDualAlgorithm(BARYCENTRIC)
  , Internals(new vtkInternals)
{
  this->SetNumberOfOutputPorts(2); // port 1: the 1-forms on the edges
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_NONE, "");
}

vtkDECHodgeDecomposition::~vtkDECHodgeDecomposition() = default;

namespace
{
/// The *1-norm of each component of a 1-form; on a piece, over the owned edges, summed.
void AddNorms(vtkFieldData* fd, const char* name, const Eigen::MatrixXd& form,
  const Eigen::VectorXd& star, const vtkDECPartition& partition,
  const vtkDECDistributedSolver* solver)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(static_cast<int>(form.cols()));
  array->SetNumberOfTuples(1);
  for (Eigen::Index c = 0; c < form.cols(); ++c)
  {
    double squared = 0.0;
    for (Eigen::Index e = 0; e < form.rows(); ++e)
    {
      squared += partition.OwnsEdge(e) ? form(e, c) * star[e] * form(e, c) : 0.0;
    }
    squared = solver ? solver->Sum(squared) : squared;
    array->SetTypedComponent(0, static_cast<int>(c), std::sqrt(std::max(0.0, squared)));
  }
  fd->RemoveArray(name);
  fd->AddArray(array);
}
}

int vtkDECHodgeDecomposition::Execute(vtkDECExecution& execution)
{
  vtkPolyData* output = execution.Output;
  vtkDECComplex* complex = execution.Complex;
  const utils::InputForm& form = execution.Form;
  if (!utils::RequireElement(this, form, utils::Element::Edge,
        "the Hodge decomposition acts on primal 1-forms (field data with E tuples)"))
  {
    return 0;
  }
  vtkInformation* formInfo = form.Array->HasInformation() ? form.Array->GetInformation() : nullptr;
  if (formInfo && formInfo->Has(vtkDECComplex::FORM_IS_DUAL()) &&
    formInfo->Get(vtkDECComplex::FORM_IS_DUAL()) != 0)
  {
    vtkErrorMacro("input array '" << form.Array->GetName()
                                  << "' is a dual 1-form; the Hodge decomposition needs a primal "
                                     "1-form (apply DEC Hodge Star with Inverse first)");
    return 0;
  }
  auto& core = complex->GetPrivate();
  const auto& defects = core.MeshDefects();
  vtkDECDistributedSolver* solver = execution.Solver;
  const bool defective = defects.OrientationConflicts > 0 ||
    defects.NonOrientableComponents > 0 || core.NumberOfNonManifoldEdges > 0;
  if (solver && !solver->AllAgree(!defective) && !defective)
  {
    vtkErrorMacro("another rank's piece is not a consistently oriented manifold (see its error)");
    return 0;
  }
  if (defective)
  {
    vtkErrorMacro("the Hodge decomposition needs a consistently oriented manifold mesh ("
      << defects.OrientationConflicts << " orientation conflicts, "
      << defects.NonOrientableComponents << " non-orientable components, "
      << core.NumberOfNonManifoldEdges << " non-manifold edges); "
      << (defects.NonOrientableComponents > 0
             ? "a non-orientable surface (a Moebius strip) cannot be oriented, not even by DEC "
               "Prepare Mesh"
             : "DEC Prepare Mesh cuts non-manifold edges open (SplitNonManifold) and orients the "
               "mesh (OrientConsistently), both on by default"));
    return 0;
  }
  vtkDECHodgeSolver::Result result;
  std::string error;
  const bool ok = solver
    ? vtkDECDistributedHodge::Decompose(
        *solver, *execution.Partition, core, this->DualType, form.Values, result, error)
    : this->Internals->Solver.Decompose(complex, this->DualType, this->ComputeHarmonicBasis != 0,
        form.Values,
        [this](double fraction) {
          this->UpdateProgress(fraction);
          return !this->CheckAbort();
        },
        result, error);
  this->NumberOfFactorizations += result.Factorizations;
  if (result.NonPositiveStarEdges > 0 && solver && solver->IsFirstRank())
  {
    vtkWarningMacro(<< result.NonPositiveStarEdges << " edges have a non-positive "
                    << vtkDECComplex::GetDualTypeName(this->DualType)
                    << " Hodge star *1 (non-Delaunay edges); the decomposition uses the "
                       "Barycentric *1, which is always positive");
  }
  else if (result.NonPositiveStarEdges > 0 && !solver)
  {
    vtkWarningMacro(<< result.NonPositiveStarEdges << " edges (first: "
                    << result.FirstNonPositiveStarEdge << ") have a non-positive "
                    << vtkDECComplex::GetDualTypeName(this->DualType)
                    << " Hodge star *1 (non-Delaunay edges); the decomposition uses the "
                       "Barycentric *1, which is always positive");
  }
  if (!ok)
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  if (result.Aborted)
  {
    vtkDECFilterUtilities::ReportAbort(this);
    return 1;
  }
  const Eigen::MatrixXd& exact = result.Exact;
  const Eigen::MatrixXd& coexact = result.Coexact;
  const Eigen::MatrixXd& harmonic = result.Harmonic;
  const Eigen::MatrixXd& alpha = result.ExactPotential;
  const Eigen::MatrixXd& beta = result.CoexactPotential;
  const std::vector<Eigen::VectorXd>& basis = result.Basis;
  const Eigen::VectorXd& star1 = result.Star1;
  const vtkIdType harmonicSize = result.HarmonicSize;
  const int dualType = result.DualType;

  // ---- output ---------------------------------------------------------------
  utils::StoreForm(output, complex, utils::Element::Edge, exact, "Exact", 1, false);
  utils::StoreForm(output, complex, utils::Element::Edge, coexact, "Coexact", 1, false);
  utils::StoreForm(output, complex, utils::Element::Edge, harmonic, "Harmonic", 1, false);
  utils::StoreForm(output, complex, utils::Element::Vertex, alpha, "ExactPotential", 0, false);
  utils::StoreForm(output, complex, utils::Element::Triangle, beta, "CoexactPotential", 2, false);
  vtkFieldData* fd = output->GetFieldData();
  for (int g = 0;; ++g)
  {
    // Basis arrays of an earlier execution passed through with the input.
    const std::string name = "HarmonicBasis" + std::to_string(g);
    if (!fd->GetAbstractArray(name.c_str()))
    {
      break;
    }
    fd->RemoveArray(name.c_str());
  }
  for (std::size_t g = 0; g < basis.size(); ++g)
  {
    utils::StoreForm(
      output, complex, utils::Element::Edge, basis[g], "HarmonicBasis" + std::to_string(g), 1, false);
  }
  AddNorms(fd, "ExactNorm", exact, star1, *execution.Partition, solver);
  AddNorms(fd, "CoexactNorm", coexact, star1, *execution.Partition, solver);
  AddNorms(fd, "HarmonicNorm", harmonic, star1, *execution.Partition, solver);
  utils::SetFieldValue<vtkIntArray>(output, "HarmonicBasisSize", static_cast<int>(harmonicSize));
  utils::SetFieldValue<vtkStringArray>(
    output, "HodgeStarDualType", vtkDECComplex::GetDualTypeName(dualType));
  if (solver)
  {
    solver->WriteReport(output); // the method, iterations, residual and tolerance
  }
  else
  {
    utils::SetFieldValue<vtkStringArray>(output, "DECSolver", vtkDECLinearSolver::BackendName());
  }
  utils::AddEdgesArray(output, complex);
  this->UpdateProgress(1.0);
  return 1;
}

const char* vtkDECHodgeDecomposition::GatherReason()
{
  return this->ComputeHarmonicBasis && vtkDECDistributedSolver::Available()
    ? "the harmonic basis (a spanning tree and cotree of the whole mesh) is not distributed"
    : this->Superclass::GatherReason();
}

void vtkDECHodgeDecomposition::ExecutionFinished()
{
  if (!this->KeepFactorizations)
  {
    this->Internals.reset(new vtkInternals); // factors and caches go back now
  }
}

void vtkDECHodgeDecomposition::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ComputeHarmonicBasis: " << this->ComputeHarmonicBasis << "\n";
  os << indent << "NumberOfFactorizations: " << this->NumberOfFactorizations << "\n";
  os << indent << "KeepFactorizations: " << this->KeepFactorizations << "\n";
  os << indent << "Solver: " << vtkDECLinearSolver::BackendName() << "\n";
}
