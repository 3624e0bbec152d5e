// SPDX-License-Identifier: BSD-3-Clause
// The PETSc backend of vtkDECDistributedSolver: the library DECFiltersPETSc, opened by
// DECFilters at the first distributed solve (vtkDECDistributedSolver::Create), so that a
// process that never solves on pieces never loads PETSc.
#include "vtkDECDistributedSolver.h"

#include "vtkDECPartition.h"
#include "vtkMPI.h"
#include "vtkMPICommunicator.h"
#include "vtkMultiProcessController.h"

#include <petscao.h>
#include <petscksp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <unordered_map>

using SparseMatrix = vtkDECDistributedSolver::SparseMatrix;
using Element = vtkDECDistributedSolver::Element;
using Preconditioner = vtkDECDistributedSolver::Preconditioner;

/// vtkDECDistributedSolver on PETSc (its header says what each method does).
class vtkDECPetscSolver : public vtkDECDistributedSolver
{
public:
  vtkDECPetscSolver();
  ~vtkDECPetscSolver() override;
  bool Begin(vtkDECPartition& partition, vtkDECComplexPrivate* core, std::string& error) override;
  long long GlobalCount(Element element) const override;
  long long GlobalRow(Element element, vtkIdType i) const override;
  int NumberOfRanks() const override;
  bool IsFirstRank() const override;
  double Sum(double value) const override;
  double Max(double value) const override;
  long long Sum(long long value) const override;
  bool AllAgree(bool ok) const override;
  void SumInPlace(std::vector<double>& values) const override;
  void MaxInPlace(std::vector<double>& values) const override;
  void MinInPlace(std::vector<long long>& values) const override;
  Eigen::MatrixXd ComponentSums(
    const Eigen::MatrixXd& x, const Eigen::VectorXd& weight) const override;
  bool NumberTriangles(
    const vtkDECPartition& partition, vtkDECComplexPrivate& core, std::string& error) override;
  bool SetOperator(Element element, const SparseMatrix& k, double shift,
    const Eigen::VectorXd& mass, const std::vector<unsigned char>& held,
    Preconditioner preconditioner, std::string& error) override;
  using vtkDECDistributedSolver::SetOperator;
  bool Solve(const Eigen::MatrixXd& rhs, const Eigen::MatrixXd& heldValues, Eigen::MatrixXd& x,
    std::string& error) override;
  void UpdateGhosts(Eigen::MatrixXd& x, Element element) const override;

private:
  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};


namespace
{
/// PETSc's own message for an error code.
std::string PetscText(PetscErrorCode code)
{
  const char* text = nullptr;
  PetscErrorMessage(static_cast<int>(code), &text, nullptr);
  return text ? text : "unknown PETSc error";
}

/**
 * PETSc once per process, on the MPI ParaView started: errors come back as codes
 * (no traceback printed, no abort) and PETSc installs no signal handlers of its own.
 */
bool InitializePetsc(std::string& error)
{
  PetscBool initialized = PETSC_FALSE;
  PetscInitialized(&initialized);
  if (!initialized)
  {
    PetscOptionsSetValue(nullptr, "-no_signal_handler", nullptr);
    const PetscErrorCode code = PetscInitializeNoArguments();
    if (code)
    {
      error = "PETSc could not be initialised: " + PetscText(code);
      return false;
    }
    PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);
  }
  return true;
}
}

#define vtkDECPetscCheck(call, what)                                                              \
  do                                                                                              \
  {                                                                                               \
    const PetscErrorCode petscCode = (call);                                                      \
    if (petscCode)                                                                                \
    {                                                                                             \
      error = std::string(what) + ": " + PetscText(petscCode);                                    \
      return false;                                                                               \
    }                                                                                             \
  } while (false)

/// The rows of one kind of element (vertices or triangles): owned ones numbered rank after
/// rank, then the ghost copies, with a ghosted PETSc vector in that layout.
struct vtkDECSolverSpace
{
  vtkIdType Count = 0;                 // piece elements
  std::vector<unsigned char> Owned;    // per piece element
  std::vector<vtkIdType> SlotElement;  // per slot: owned 0..n-1, then ghosts
  std::vector<PetscInt> Global;        // per piece element: its PETSc row
  PetscInt OwnedCount = 0;
  long long Total = 0; // over the ranks
  Vec X = nullptr; // ghosted: owned rows, then the ghost rows
  Vec B = nullptr;

  void Destroy()
  {
    if (this->X)
    {
      VecDestroy(&this->X);
    }
    if (this->B)
    {
      VecDestroy(&this->B);
    }
  }
  /// Copy column `c` of x's owned rows into v (owned part only).
  void Load(Vec v, const Eigen::MatrixXd& x, Eigen::Index c) const
  {
    PetscScalar* values = nullptr;
    VecGetArray(v, &values);
    for (PetscInt s = 0; s < this->OwnedCount; ++s)
    {
      values[s] = x(this->SlotElement[s], c);
    }
    VecRestoreArray(v, &values);
  }
  /// Ghost update of v, then column `c` of x on every piece element.
  void Store(Vec v, Eigen::MatrixXd& x, Eigen::Index c) const
  {
    VecGhostUpdateBegin(v, INSERT_VALUES, SCATTER_FORWARD);
    VecGhostUpdateEnd(v, INSERT_VALUES, SCATTER_FORWARD);
    Vec local = nullptr;
    VecGhostGetLocalForm(v, &local);
    const PetscScalar* values = nullptr;
    VecGetArrayRead(local, &values);
    for (std::size_t s = 0; s < this->SlotElement.size(); ++s)
    {
      x(this->SlotElement[s], c) = values[s];
    }
    VecRestoreArrayRead(local, &values);
    VecGhostRestoreLocalForm(v, &local);
  }
};

struct vtkDECPetscSolver::vtkInternals
{
  MPI_Comm Comm = MPI_COMM_NULL; // the ranks with triangles
  int Size = 0;
  vtkDECSolverSpace Spaces[2]; // vertices, triangles
  vtkDECSolverSpace* Current = nullptr; // the space of the operator
  Mat A = nullptr;
  KSP Solver = nullptr;
  // Per owned free row: the held columns moved to the right-hand side.
  std::vector<vtkIdType> EliminatedStart;
  std::vector<vtkIdType> EliminatedElement;
  std::vector<double> EliminatedValue;
  std::vector<unsigned char> Held;

  void DestroyOperator()
  {
    if (this->Solver)
    {
      KSPDestroy(&this->Solver);
    }
    if (this->A)
    {
      MatDestroy(&this->A);
    }
  }
  ~vtkInternals()
  {
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (finalized)
    {
      return; // too late to free anything; the process is ending
    }
    this->DestroyOperator();
    this->Spaces[0].Destroy();
    this->Spaces[1].Destroy();
    if (this->Comm != MPI_COMM_NULL)
    {
      MPI_Comm_free(&this->Comm);
    }
  }
};

vtkDECPetscSolver::vtkDECPetscSolver()
  : Internals(new vtkInternals)
{
}

vtkDECPetscSolver::~vtkDECPetscSolver() = default;

int vtkDECPetscSolver::NumberOfRanks() const
{
  return this->Internals->Size;
}

long long vtkDECPetscSolver::GlobalCount(Element element) const
{
  return this->Internals->Spaces[element == Element::Vertex ? 0 : 1].Total;
}

long long vtkDECPetscSolver::GlobalRow(Element element, vtkIdType i) const
{
  return this->Internals->Spaces[element == Element::Vertex ? 0 : 1].Global[i];
}

bool vtkDECPetscSolver::IsFirstRank() const
{
  int rank = -1;
  if (this->Internals->Comm != MPI_COMM_NULL)
  {
    MPI_Comm_rank(this->Internals->Comm, &rank);
  }
  return rank == 0;
}

namespace
{
bool AllAgreeOn(MPI_Comm comm, bool ok)
{
  int mine = ok ? 1 : 0, all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, comm);
  return all == 1;
}

/// Number the owned elements of `space` (its Owned set) after the lower ranks'; `ghosts`
/// gets one slot per ghost, for the caller to fill with the owners' numbers.
bool NumberOwned(MPI_Comm comm, vtkDECSolverSpace& space, const char* what,
  std::vector<PetscInt>& ghosts, std::string& error)
{
  space.Count = static_cast<vtkIdType>(space.Owned.size());
  long long owned = 0;
  for (unsigned char o : space.Owned)
  {
    owned += o;
  }
  long long total = 0;
  MPI_Allreduce(&owned, &total, 1, MPI_LONG_LONG, MPI_SUM, comm);
  if (!AllAgreeOn(comm, total < static_cast<long long>(std::numeric_limits<PetscInt>::max())))
  {
    error = "the mesh has " + std::to_string(total) + " " + what +
      ", more than this PETSc build's 32-bit indices hold";
    return false;
  }
  long long first = 0;
  MPI_Exscan(&owned, &first, 1, MPI_LONG_LONG, MPI_SUM, comm);
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  first = rank == 0 ? 0 : first; // MPI_Exscan leaves rank 0's result undefined
  space.OwnedCount = static_cast<PetscInt>(owned);
  space.Total = total;
  space.SlotElement.clear();
  space.Global.assign(space.Count, -1);
  for (vtkIdType i = 0; i < space.Count; ++i)
  {
    if (space.Owned[i])
    {
      space.Global[i] = static_cast<PetscInt>(first + space.SlotElement.size());
      space.SlotElement.push_back(i);
    }
  }
  for (vtkIdType i = 0; i < space.Count; ++i)
  {
    if (!space.Owned[i])
    {
      space.SlotElement.push_back(i);
    }
  }
  ghosts.assign(space.SlotElement.size() - space.OwnedCount, -1);
  return true;
}

/// The ghosts' numbers in place (-1: no owner, an error), then the vectors.
bool FinishSpace(MPI_Comm comm, vtkDECSolverSpace& space, const char* what,
  const std::vector<PetscInt>& ghosts, std::string& error)
{
  bool numbered = true;
  for (std::size_t g = 0; g < ghosts.size(); ++g)
  {
    numbered = numbered && ghosts[g] >= 0; // no rank owns it
    space.Global[space.SlotElement[space.OwnedCount + g]] = ghosts[g];
  }
  if (!AllAgreeOn(comm, numbered))
  {
    error = std::string("a ghost ") + what +
      " has no owner on any rank (inconsistent ghost layers)";
    return false;
  }
  vtkDECPetscCheck(VecCreateGhost(comm, space.OwnedCount, PETSC_DETERMINE,
                     static_cast<PetscInt>(ghosts.size()), ghosts.data(), &space.X),
    "creating the distributed vectors");
  vtkDECPetscCheck(VecDuplicate(space.X, &space.B), "creating the distributed vectors");
  return true;
}
}

bool vtkDECPetscSolver::Begin(
  vtkDECPartition& partition, vtkDECComplexPrivate* core, std::string& error)
{
  vtkInternals& in = *this->Internals;
  vtkMultiProcessController* controller = partition.GetController();
  auto* communicator =
    controller ? vtkMPICommunicator::SafeDownCast(controller->GetCommunicator()) : nullptr;
  bool ok = communicator != nullptr;
  if (!ok)
  {
    error = "the distributed solve needs an MPI controller";
  }
  ok = ok && InitializePetsc(error);
  if (!partition.AllAgree(ok))
  {
    if (ok)
    {
      error = "another rank could not start PETSc (see its error)";
    }
    return false;
  }
  MPI_Comm world = *communicator->GetMPIComm()->GetHandle();
  MPI_Comm_split(world, core ? 0 : MPI_UNDEFINED, partition.Rank(), &in.Comm);

  // Components across ranks, every rank taking part.
  std::vector<vtkIdType> label;
  vtkIdType localCount = 0;
  if (core)
  {
    const std::vector<vtkIdType>& components = core->VertexComponents();
    label.assign(components.begin(), components.end());
    localCount = core->NumberOfComponents();
  }
  std::vector<vtkIdType> globalLabel;
  this->ComponentCount = partition.MergeClasses(label, localCount, &globalLabel);
  this->Component.assign(label.size(), -1);
  for (std::size_t v = 0; v < label.size(); ++v)
  {
    this->Component[v] = label[v] >= 0 ? globalLabel[label[v]] : -1;
  }
  if (!core)
  {
    return true;
  }
  MPI_Comm_size(in.Comm, &in.Size);

  // Rows: the owned vertices, numbered after those of the lower ranks; the ghosts' numbers
  // are their owners', found by global point id.
  vtkDECSolverSpace& space = in.Spaces[0];
  const vtkIdType nv = core->NumberOfVertices;
  space.Owned.assign(nv, 0);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    space.Owned[v] = partition.OwnsVertex(v) ? 1 : 0;
  }
  std::vector<PetscInt> ghosts;
  if (!NumberOwned(in.Comm, space, "vertices", ghosts, error))
  {
    return false;
  }
  std::vector<PetscInt> application, petsc;
  for (PetscInt s = 0; s < space.OwnedCount; ++s)
  {
    application.push_back(static_cast<PetscInt>(partition.GlobalId(space.SlotElement[s])));
    petsc.push_back(space.Global[space.SlotElement[s]]);
  }
  for (std::size_t g = 0; g < ghosts.size(); ++g)
  {
    ghosts[g] = static_cast<PetscInt>(partition.GlobalId(space.SlotElement[space.OwnedCount + g]));
  }
  AO ordering = nullptr;
  PetscErrorCode code = AOCreateMemoryScalable(
    in.Comm, space.OwnedCount, application.data(), petsc.data(), &ordering);
  if (!code)
  {
    code = AOApplicationToPetsc(ordering, static_cast<PetscInt>(ghosts.size()), ghosts.data());
  }
  if (ordering)
  {
    AODestroy(&ordering);
  }
  if (code)
  {
    error = "numbering the vertices across ranks: " + PetscText(code);
  }
  return this->AllAgree(code == 0) && FinishSpace(in.Comm, space, "vertex", ghosts, error);
}

bool vtkDECPetscSolver::NumberTriangles(
  const vtkDECPartition& partition, vtkDECComplexPrivate& core, std::string& error)
{
  vtkInternals& in = *this->Internals;
  vtkDECSolverSpace& space = in.Spaces[1];
  if (space.X)
  {
    return true;
  }
  const vtkIdType nf = core.NumberOfTriangles();
  space.Owned.assign(nf, 0);
  for (vtkIdType t = 0; t < nf; ++t)
  {
    space.Owned[t] = partition.OwnsTriangle(t) ? 1 : 0;
  }
  std::vector<PetscInt> ghosts;
  if (!NumberOwned(in.Comm, space, "triangles", ghosts, error))
  {
    return false;
  }
  // A triangle is known on every rank by its corners' global ids, sorted. Each rank asks for
  // its ghost triangles (an all-gather of the halo), their owners answer (another).
  auto key = [&](vtkIdType t) {
    std::array<long long, 3> k{ partition.GlobalId(core.Triangles[t][0]),
      partition.GlobalId(core.Triangles[t][1]), partition.GlobalId(core.Triangles[t][2]) };
    std::sort(k.begin(), k.end());
    return k;
  };
  std::vector<long long> asked;
  for (std::size_t g = 0; g < ghosts.size(); ++g)
  {
    const auto k = key(space.SlotElement[space.OwnedCount + g]);
    asked.insert(asked.end(), k.begin(), k.end());
  }
  auto allGather = [&](const std::vector<long long>& mine, std::vector<int>& offsets) {
    int count = static_cast<int>(mine.size());
    std::vector<int> counts(in.Size);
    MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, in.Comm);
    offsets.assign(in.Size + 1, 0);
    for (int r = 0; r < in.Size; ++r)
    {
      offsets[r + 1] = offsets[r] + counts[r];
    }
    std::vector<long long> all(offsets[in.Size]);
    MPI_Allgatherv(mine.data(), count, MPI_LONG_LONG, all.data(), counts.data(), offsets.data(),
      MPI_LONG_LONG, in.Comm);
    return all;
  };
  std::vector<int> askedOffsets, answerOffsets;
  const std::vector<long long> allAsked = allGather(asked, askedOffsets);
  struct KeyHash
  {
    std::size_t operator()(const std::array<long long, 3>& k) const
    {
      return std::hash<long long>()(k[0] * 1000003LL ^ k[1] * 998244353LL ^ k[2]);
    }
  };
  std::unordered_map<std::array<long long, 3>, PetscInt, KeyHash> mine;
  for (PetscInt s = 0; s < space.OwnedCount; ++s)
  {
    mine.emplace(key(space.SlotElement[s]), space.Global[space.SlotElement[s]]);
  }
  std::vector<long long> answers; // (position among all asked, PETSc row)
  for (std::size_t i = 0; 3 * i < allAsked.size(); ++i)
  {
    const auto found =
      mine.find({ allAsked[3 * i], allAsked[3 * i + 1], allAsked[3 * i + 2] });
    if (found != mine.end())
    {
      answers.push_back(static_cast<long long>(i));
      answers.push_back(found->second);
    }
  }
  const std::vector<long long> allAnswers = allGather(answers, answerOffsets);
  int rank = 0;
  MPI_Comm_rank(in.Comm, &rank);
  const long long begin = askedOffsets[rank] / 3, end = askedOffsets[rank + 1] / 3;
  for (std::size_t i = 0; 2 * i < allAnswers.size(); ++i)
  {
    const long long position = allAnswers[2 * i];
    if (position >= begin && position < end)
    {
      ghosts[position - begin] = static_cast<PetscInt>(allAnswers[2 * i + 1]);
    }
  }
  return FinishSpace(in.Comm, space, "triangle", ghosts, error);
}

double vtkDECPetscSolver::Sum(double value) const
{
  double result = 0.0;
  MPI_Allreduce(&value, &result, 1, MPI_DOUBLE, MPI_SUM, this->Internals->Comm);
  return result;
}

long long vtkDECPetscSolver::Sum(long long value) const
{
  long long result = 0;
  MPI_Allreduce(&value, &result, 1, MPI_LONG_LONG, MPI_SUM, this->Internals->Comm);
  return result;
}

double vtkDECPetscSolver::Max(double value) const
{
  double result = 0.0;
  MPI_Allreduce(&value, &result, 1, MPI_DOUBLE, MPI_MAX, this->Internals->Comm);
  return result;
}

bool vtkDECPetscSolver::AllAgree(bool ok) const
{
  int mine = ok ? 1 : 0, all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, this->Internals->Comm);
  return all == 1;
}

void vtkDECPetscSolver::SumInPlace(std::vector<double>& values) const
{
  MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE,
    MPI_SUM, this->Internals->Comm);
}

void vtkDECPetscSolver::MaxInPlace(std::vector<double>& values) const
{
  MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE,
    MPI_MAX, this->Internals->Comm);
}

void vtkDECPetscSolver::MinInPlace(std::vector<long long>& values) const
{
  MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_LONG_LONG,
    MPI_MIN, this->Internals->Comm);
}

Eigen::MatrixXd vtkDECPetscSolver::ComponentSums(
  const Eigen::MatrixXd& x, const Eigen::VectorXd& weight) const
{
  const vtkInternals& in = *this->Internals;
  const vtkDECSolverSpace& space = in.Spaces[0];
  Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(this->ComponentCount, x.cols());
  for (vtkIdType v = 0; v < space.Count; ++v)
  {
    if (space.Owned[v] && this->Component[v] >= 0)
    {
      sums.row(this->Component[v]) += weight[v] * x.row(v);
    }
  }
  MPI_Allreduce(MPI_IN_PLACE, sums.data(), static_cast<int>(sums.size()), MPI_DOUBLE, MPI_SUM,
    in.Comm);
  return sums;
}

bool vtkDECPetscSolver::SetOperator(Element element, const SparseMatrix& k, double shift,
  const Eigen::VectorXd& mass, const std::vector<unsigned char>& held,
  Preconditioner preconditioner, std::string& error)
{
  vtkInternals& in = *this->Internals;
  in.DestroyOperator();
  vtkDECSolverSpace& space = in.Spaces[element == Element::Vertex ? 0 : 1];
  if (!space.X)
  {
    error = "the triangles are not numbered (NumberTriangles)";
    return false;
  }
  in.Current = &space;
  in.Held = held;
  // Preallocation: the columns of each owned row on this rank and on others. K is
  // symmetric, so column v of the column-major K is row v.
  std::vector<PetscInt> diagonal(space.OwnedCount, 1), offDiagonal(space.OwnedCount, 0);
  in.EliminatedStart.assign(space.OwnedCount + 1, 0);
  in.EliminatedElement.clear();
  in.EliminatedValue.clear();
  for (PetscInt s = 0; s < space.OwnedCount; ++s)
  {
    const vtkIdType v = space.SlotElement[s];
    if (!held[v])
    {
      for (SparseMatrix::InnerIterator it(k, static_cast<int>(v)); it; ++it)
      {
        const vtkIdType j = it.row();
        if (j == v)
        {
          continue;
        }
        if (held[j])
        {
          in.EliminatedElement.push_back(j);
          in.EliminatedValue.push_back(shift * it.value());
        }
        else if (space.Owned[j])
        {
          ++diagonal[s];
        }
        else
        {
          ++offDiagonal[s];
        }
      }
    }
    in.EliminatedStart[s + 1] = static_cast<vtkIdType>(in.EliminatedElement.size());
  }
  vtkDECPetscCheck(MatCreateAIJ(in.Comm, space.OwnedCount, space.OwnedCount, PETSC_DETERMINE,
                     PETSC_DETERMINE, 0, diagonal.data(), 0, offDiagonal.data(), &in.A),
    "creating the distributed matrix");
  std::vector<PetscInt> columns;
  std::vector<PetscScalar> values;
  for (PetscInt s = 0; s < space.OwnedCount; ++s)
  {
    const vtkIdType v = space.SlotElement[s];
    const PetscInt row = space.Global[v];
    columns.clear();
    values.clear();
    if (held[v])
    {
      columns.push_back(row);
      values.push_back(1.0);
    }
    else
    {
      double diagonalValue = mass.size() ? mass[v] : 0.0;
      for (SparseMatrix::InnerIterator it(k, static_cast<int>(v)); it; ++it)
      {
        const vtkIdType j = it.row();
        if (j == v)
        {
          diagonalValue += shift * it.value();
        }
        else if (!held[j])
        {
          columns.push_back(space.Global[j]);
          values.push_back(shift * it.value());
        }
      }
      columns.push_back(row);
      values.push_back(diagonalValue);
    }
    vtkDECPetscCheck(MatSetValues(in.A, 1, &row, static_cast<PetscInt>(columns.size()),
                       columns.data(), values.data(), INSERT_VALUES),
      "assembling the distributed matrix");
  }
  vtkDECPetscCheck(MatAssemblyBegin(in.A, MAT_FINAL_ASSEMBLY), "assembling the matrix");
  vtkDECPetscCheck(MatAssemblyEnd(in.A, MAT_FINAL_ASSEMBLY), "assembling the matrix");
  vtkDECPetscCheck(MatSetOption(in.A, MAT_SPD, PETSC_TRUE), "marking the matrix SPD");

  vtkDECPetscCheck(KSPCreate(in.Comm, &in.Solver), "creating the Krylov solver");
  vtkDECPetscCheck(KSPSetOperators(in.Solver, in.A, in.A), "setting the operator");
  vtkDECPetscCheck(KSPSetType(in.Solver, KSPCG), "choosing conjugate gradients");
  PC pc = nullptr;
  vtkDECPetscCheck(KSPGetPC(in.Solver, &pc), "getting the preconditioner");
  vtkDECPetscCheck(PCSetType(pc, preconditioner == Preconditioner::AMG ? PCHYPRE : PCJACOBI),
    "choosing the preconditioner");
  if (preconditioner == Preconditioner::AMG)
  {
    // BoomerAMG: at 327k triangles on 2 ranks a Poisson solve takes 12 iterations against
    // GAMG's 226 with its defaults (bench/README.md).
    vtkDECPetscCheck(PCHYPRESetType(pc, "boomeramg"), "choosing BoomerAMG");
  }
  vtkDECPetscCheck(KSPSetNormType(in.Solver, KSP_NORM_UNPRECONDITIONED), "setting the norm");
  vtkDECPetscCheck(
    // No divergence test: a heat step's initial guess (the last state) can be far from a
    // right-hand side that is small beside alpha dt K u.
    KSPSetTolerances(in.Solver, this->Last.Tolerance, 0.0, 1e300, 10000),
    "setting the tolerance");
  vtkDECPetscCheck(KSPSetInitialGuessNonzero(in.Solver, PETSC_TRUE), "setting the guess");
  vtkDECPetscCheck(KSPSetOptionsPrefix(in.Solver, "dec_"), "setting the options prefix");
  vtkDECPetscCheck(KSPSetFromOptions(in.Solver), "reading the PETSc options");
  vtkDECPetscCheck(KSPSetUp(in.Solver), "setting up the preconditioner");
  KSPType kspType = nullptr;
  PCType pcType = nullptr;
  KSPGetType(in.Solver, &kspType);
  PCGetType(pc, &pcType);
  std::ostringstream method;
  std::string ksp = kspType ? kspType : "?", pcName = pcType ? pcType : "?";
  std::transform(ksp.begin(), ksp.end(), ksp.begin(), ::toupper);
  std::transform(pcName.begin(), pcName.end(), pcName.begin(), ::toupper);
  if (pcName == "HYPRE")
  {
    const char* hypreType = nullptr;
    PCHYPREGetType(pc, &hypreType);
    pcName = hypreType && std::string(hypreType) == "boomeramg" ? "BoomerAMG" : "hypre";
  }
  method << "PETSc " << ksp << " + " << pcName << " (" << in.Size << " ranks)";
  this->Last.Method = method.str();
  return true;
}

bool vtkDECPetscSolver::Solve(const Eigen::MatrixXd& rhs,
  const Eigen::MatrixXd& heldValues, Eigen::MatrixXd& x, std::string& error)
{
  vtkInternals& in = *this->Internals;
  if (!in.Solver)
  {
    error = "no operator was set";
    return false;
  }
  const vtkDECSolverSpace& space = *in.Current;
  const bool hasHeld = heldValues.size() > 0;
  for (Eigen::Index c = 0; c < rhs.cols(); ++c)
  {
    PetscScalar* b = nullptr;
    vtkDECPetscCheck(VecGetArray(space.B, &b), "writing the right-hand side");
    for (PetscInt s = 0; s < space.OwnedCount; ++s)
    {
      const vtkIdType v = space.SlotElement[s];
      if (in.Held[v])
      {
        b[s] = hasHeld ? heldValues(v, c) : 0.0;
        continue;
      }
      double value = rhs(v, c);
      for (vtkIdType e = in.EliminatedStart[s]; hasHeld && e < in.EliminatedStart[s + 1]; ++e)
      {
        value -= in.EliminatedValue[e] * heldValues(in.EliminatedElement[e], c);
      }
      b[s] = value;
    }
    vtkDECPetscCheck(VecRestoreArray(space.B, &b), "writing the right-hand side");
    space.Load(space.X, x, c);
    PetscReal bNorm = 0.0;
    vtkDECPetscCheck(VecNorm(space.B, NORM_2, &bNorm), "the norm of the right-hand side");
    if (bNorm == 0.0)
    {
      vtkDECPetscCheck(VecSet(space.X, 0.0), "zero solution");
    }
    else
    {
      vtkDECPetscCheck(KSPSolve(in.Solver, space.B, space.X), "the Krylov solve");
      KSPConvergedReason reason;
      PetscInt iterations = 0;
      PetscReal residual = 0.0;
      KSPGetConvergedReason(in.Solver, &reason);
      KSPGetIterationNumber(in.Solver, &iterations);
      KSPGetResidualNorm(in.Solver, &residual);
      this->Last.Iterations += iterations;
      this->Last.Residual = std::max(this->Last.Residual, static_cast<double>(residual / bNorm));
      if (reason < 0)
      {
        std::ostringstream text;
        text << this->Last.Method << " did not converge (" << KSPConvergedReasons[reason]
             << " after " << iterations << " iterations, relative residual "
             << residual / bNorm << ")";
        error = text.str();
        return false;
      }
    }
    space.Store(space.X, x, c);
  }
  return true;
}

void vtkDECPetscSolver::UpdateGhosts(Eigen::MatrixXd& x, Element element) const
{
  const vtkDECSolverSpace& space = this->Internals->Spaces[element == Element::Vertex ? 0 : 1];
  for (Eigen::Index c = 0; c < x.cols(); ++c)
  {
    space.Load(space.X, x, c);
    space.Store(space.X, x, c);
  }
}


/// The factory DECFilters looks up (vtkDECDistributedSolver::Create).
extern "C" __attribute__((visibility("default"))) vtkDECDistributedSolver* vtkDECCreatePetscSolver()
{
  return new vtkDECPetscSolver;
}
