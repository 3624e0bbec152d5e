// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECDistributedSolver.h"

#include "vtkDECFilterUtilities.h"
#include "vtkDECPartition.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>
#include <array>
#include <unordered_map>
#include <limits>
#include <sstream>

#include <dlfcn.h>

void vtkDECDistributedSolver::WriteReport(vtkPolyData* output) const
{
  namespace utils = vtkDECFilterUtilities;
  utils::SetFieldValue<vtkStringArray>(output, "DECSolver", this->Last.Method.c_str());
  utils::SetFieldValue<vtkIdTypeArray>(
    output, "DECSolverIterations", static_cast<vtkIdType>(this->Last.Iterations));
  utils::SetFieldValue<vtkDoubleArray>(output, "DECSolverResidual", this->Last.Residual);
  utils::SetFieldValue<vtkDoubleArray>(output, "DECSolverTolerance", this->Last.Tolerance);
}

long long vtkDECDistributedSolver::CountNegativeWeights(const SparseMatrix& k,
  const vtkDECPartition& partition, const vtkDECComplexPrivate& core, long long& edges) const
{
  long long negative = 0, owned = 0;
  for (vtkIdType e = 0; e < core.NumberOfEdges(); ++e)
  {
    owned += partition.OwnsEdge(e) ? 1 : 0;
  }
  for (int v = 0; v < k.outerSize(); ++v)
  {
    for (SparseMatrix::InnerIterator it(k, v); partition.OwnsVertex(v) && it; ++it)
    {
      const int j = static_cast<int>(it.row());
      if (partition.GlobalId(j) > partition.GlobalId(v) &&
        it.value() > 1e-12 * std::sqrt(k.coeff(v, v) * k.coeff(j, j)))
      {
        ++negative;
      }
    }
  }
  edges = this->Sum(owned);
  return this->Sum(negative);
}

namespace
{
using Factory = vtkDECDistributedSolver* (*)();

/// The backend's factory, from DECFiltersPETSc beside this library; null when it is absent
/// or does not load (looked up once per process).
Factory BackendFactory()
{
  static const Factory factory = []() -> Factory {
    Dl_info self;
    if (!dladdr(reinterpret_cast<void*>(&BackendFactory), &self) || !self.dli_fname)
    {
      return nullptr;
    }
    std::string path = self.dli_fname;
    const std::size_t slash = path.rfind('/');
    path = (slash == std::string::npos ? std::string() : path.substr(0, slash + 1)) +
      "libDECFiltersPETSc.so";
    void* library = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    return library ? reinterpret_cast<Factory>(dlsym(library, "vtkDECCreatePetscSolver"))
                   : nullptr;
  }();
  return factory;
}
}

bool vtkDECDistributedSolver::Available()
{
  return BackendFactory() != nullptr;
}

std::unique_ptr<vtkDECDistributedSolver> vtkDECDistributedSolver::Create()
{
  const Factory factory = BackendFactory();
  return std::unique_ptr<vtkDECDistributedSolver>(factory ? factory() : nullptr);
}
