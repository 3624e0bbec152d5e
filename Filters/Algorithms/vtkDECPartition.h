// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECPartition
 * @brief   one rank's piece of a mesh partitioned over ParaView's MPI engine
 *
 * Under pvbatch or pvserver with N > 1 processes every rank holds a piece of
 * the surface. vtkDECPartition makes that piece something the local DEC
 * operators can trust, and reduces what is global (docs/parallel.md):
 *
 * - PreparePiece (collective) gives the piece global point ids (`vtkGlobalIds`,
 *   made with vtkGenerateGlobalIds when no rank has them) and the ghost layers
 *   a filter needs (vtkGhostCellsGenerator: ghost cells flagged DUPLICATECELL,
 *   ghost points DUPLICATEPOINT in `vtkGhostType`). A piece a DEC filter already
 *   prepared (field data `DECGhostLevels`) is used as it is, so that 1-forms
 *   (field data in the piece's own edge order) stay valid along a chain.
 * - Ownership, the rule every rank applies on its own: a vertex is owned where
 *   its point is not a ghost; a triangle where its cell is not a ghost; an edge
 *   where its endpoint of the smaller global id is owned. Each element has
 *   exactly one owner, and with one ghost layer every owned vertex and edge
 *   sees all its triangles, so local operators on owned elements equal serial.
 * - Reductions (vtkDECGlobalValues) and SynchronizeGhosts (each ghost copy of a
 *   vertex, edge or triangle gets its owner's values) are collective: every
 *   rank calls them, empty ranks included, in the same order.
 *
 * In a serial run (no controller, or one process) everything is owned and the
 * reductions return their arguments. Private to DEC::Filters.
 */

#ifndef vtkDECPartition_h
#define vtkDECPartition_h

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <functional>
#include <string>
#include <vector>

class vtkDataObject;
class vtkInformation;
class vtkMultiProcessController;
class vtkPolyData;
struct vtkDECComplexPrivate;

class vtkDECGlobalValues;

class vtkDECPartition
{
public:
  /// The global controller when it has more than one process, else null.
  static vtkMultiProcessController* DistributedController();

  /**
   * The controller a filter's execution is distributed over, or null for a
   * serial run: distributed when `controller` has more than one process and the
   * request (`outInfo`) asks for one piece of several. Then (collective)
   * `ranksWithData` says how many ranks hold cells of `input`: 1 after
   * Aggregate Dataset, when that rank holds the whole mesh (serial: 1).
   */
  static vtkMultiProcessController* ForRequest(vtkMultiProcessController* controller,
    vtkInformation* outInfo, vtkDataObject* input, int& ranksWithData);

  /// Name of the field data array that says a DEC filter prepared the piece: its ghost levels,
  /// points and cells (a piece whose counts changed since is prepared again).
  static const char* GhostLevelsArrayName() { return "DECGhostLevels"; }

  explicit vtkDECPartition(vtkMultiProcessController* controller = nullptr);

  bool IsDistributed() const { return this->Controller != nullptr; }
  int Rank() const;
  int NumberOfRanks() const;
  vtkMultiProcessController* GetController() const { return this->Controller; }

  /**
   * Collective. `surface` is this rank's triangles (may be null or empty);
   * `piece` becomes it with global point ids and `ghostLevels` ghost layers.
   * Every rank returns the same answer; on false, `error` says why.
   */
  bool PreparePiece(
    vtkPolyData* surface, int ghostLevels, vtkSmartPointer<vtkPolyData>& piece, std::string& error);

  /// Ownership of the complex built on the prepared piece (serial: all owned).
  void Attach(vtkPolyData* piece, vtkDECComplexPrivate* core);
  bool OwnsVertex(vtkIdType v) const { return this->VertexOwned.empty() || this->VertexOwned[v]; }
  bool OwnsEdge(vtkIdType e) const { return this->EdgeOwned.empty() || this->EdgeOwned[e]; }
  bool OwnsTriangle(vtkIdType t) const
  {
    return this->TriangleOwned.empty() || this->TriangleOwned[t];
  }
  /// The vertex's global id (serial: its index).
  vtkIdType GlobalId(vtkIdType v) const
  {
    return this->GlobalIds.empty() ? v : this->GlobalIds[v];
  }
  /// True for a vertex of a ghost triangle: its values travel between ranks.
  bool IsShared(vtkIdType v) const { return !this->Shared.empty() && this->Shared[v]; }

  /**
   * Collective, once per execution (vtkDECAlgorithm calls it on every rank):
   * the mesh's mean edge length and total area over the owned elements, so that
   * a filter's scale-dependent thresholds are the serial ones on every piece.
   */
  void ReduceMeshStatistics();
  /// The whole mesh's mean edge length (serial: over the complex's edges, computed when asked).
  double MeanEdgeLength();
  /// The whole mesh's area (serial: the sum of the triangle areas, computed when asked).
  double SurfaceArea();

  /// Collective: true on every rank when `ok` is true on every rank.
  bool AllAgree(bool ok) const;
  /// Collective reductions (serial: the argument).
  double Sum(double value) const;
  long long Sum(long long value) const;
  double Max(double value) const;
  double Min(double value) const;
  /// Collective: the lowest rank whose `has` is true, or -1.
  int FirstRankWith(bool has) const;

  /**
   * Collective: classes of vertices merged across ranks. `label[v]` is the
   * local class of vertex v in [0, localCount) or -1; classes that share a
   * global vertex are one. Returns the number of global classes; when
   * `globalLabel` is given it maps each local class to its global number,
   * global classes numbered in the order of their smallest global vertex id
   * (serial: of their smallest vertex).
   */
  long long MergeClasses(const std::vector<vtkIdType>& label, vtkIdType localCount,
    std::vector<vtkIdType>* globalLabel) const;

  /**
   * Collective: the one-value field arrays of the first rank that computed go
   * to the outputs of the ranks that did not (empty pieces), so that every
   * rank's output carries the global values.
   */
  void ShareFieldValues(vtkPolyData* output, bool computed) const;

  /**
   * Collective: every array of `output` that is not `input`'s own (point data,
   * the triangles' cell data, field data with one tuple per edge) gets on each
   * ghost vertex, triangle and edge the value its owner computed.
   */
  void SynchronizeGhosts(vtkPolyData* output, vtkPolyData* input) const;

  /**
   * Distributed runs only: the ghost array (vtkGhostType, DUPLICATECELL) of an
   * output whose cells stand for edges, cell c for edge `edgeOfCell(c)`, and
   * of its points: the piece's V points keep their flags, a point V + t (a
   * triangle's dual vertex) or V + F + e (an edge's midpoint) is a ghost where
   * its element is not owned.
   */
  void MarkEdgeCells(vtkPolyData* output, const std::function<vtkIdType(vtkIdType)>& edgeOfCell,
    vtkPolyData* piece) const;

  /**
   * Collective: the whole mesh on rank `leader` (the first rank with triangles):
   * the owned points of every rank in the order of their global ids, with their
   * numeric point arrays (as doubles) and global ids; the owned triangles, rank
   * by rank, with the triangles' numeric cell arrays; the 1-forms (field arrays
   * of one value per edge) in the merged mesh's edge order. Null on the other
   * ranks. For a global solve without a distributed solver (docs/parallel.md).
   */
  vtkSmartPointer<vtkPolyData> GatherMesh(vtkPolyData* piece, int& leader) const;

  /**
   * Collective, after GatherMesh: every array `result` (the leader's output on
   * the gathered mesh `gathered`) has that `gathered` has not, point data, the
   * triangles' cell data and 1-forms, onto each rank's `output` (its piece,
   * ghosts included) by global ids; its one-value field arrays too.
   */
  void ScatterResults(
    vtkPolyData* result, vtkPolyData* gathered, int leader, vtkPolyData* output) const;

  /// V - E + F over the owned elements (referenced vertices only), as a global value.
  void AddEulerCharacteristic(vtkDECGlobalValues& globals, const std::string& name) const;
  /// Components of the graph of boundary edges (a loop through a bow-tie counts once).
  void AddBoundaryLoops(vtkDECGlobalValues& globals, const std::string& name) const;
  /// Connected components; `apply` receives the global number of each vertex (-1: isolated).
  void AddComponents(vtkDECGlobalValues& globals, const std::string& name,
    std::function<void(const std::vector<vtkIdType>&)> apply = {}) const;

private:
  /// Collective: the piece with global point ids and the ghost flags of its shared points.
  vtkSmartPointer<vtkPolyData> GenerateGlobalIds(vtkPolyData* piece) const;
  /// Collective: the first rank whose non-empty piece equals another's (a replicated mesh), or -1.
  int FirstCopy(vtkPolyData* piece) const;

  vtkMultiProcessController* Controller = nullptr;
  vtkDECComplexPrivate* Core = nullptr;
  std::vector<unsigned char> VertexOwned, EdgeOwned, TriangleOwned, Shared;
  /// Owned elements other ranks hold as ghosts: within the ghost layers of the cut.
  std::vector<unsigned char> HaloVertex, HaloTriangle;
  int GhostLevels = 1;
  double MeanLength = 0.0, Area = 0.0;
  bool HasStatistics = false;
  std::vector<vtkIdType> GlobalIds;
};

/**
 * The global values of one execution (EulerCharacteristic, TotalAngleDefect,
 * BoundaryLoops...): a filter adds each with its value over the elements this
 * rank owns; vtkDECAlgorithm resolves them after Execute, collectively (ranks
 * with nothing to compute take part with no values), and writes each as a
 * one-tuple field data array on every rank's output. Serial: the values as given.
 */
class vtkDECGlobalValues
{
public:
  enum class Reduction
  {
    Sum,
    Max,
    Min
  };
  /// A number reduced over the ranks; `integer` writes a vtkIdTypeArray, else a vtkDoubleArray.
  void Add(const std::string& name, double local, Reduction reduction, bool integer);
  /**
   * The number of classes of vertices merged across ranks (vtkDECPartition::MergeClasses);
   * `apply`, when given, receives each local class's global number.
   */
  void AddClasses(const std::string& name, std::vector<vtkIdType> label, vtkIdType count,
    std::function<void(const std::vector<vtkIdType>&)> apply = {});
  /// Called after the reductions, with them (on the ranks that registered it).
  void Then(std::function<void(vtkDECGlobalValues&)> next) { this->Next.push_back(next); }
  /// A resolved value (NaN when unknown).
  double Get(const std::string& name) const;
  /// Replace or add a resolved value (for Then).
  void Set(const std::string& name, double value, bool integer);

  /// Collective: reduce, write to `output`'s field data, run the Then functions.
  void Resolve(const vtkDECPartition& partition, vtkPolyData* output);

private:
  struct Scalar
  {
    std::string Name;
    double Value;
    Reduction Op;
    bool Integer;
  };
  struct Classes
  {
    std::string Name;
    std::vector<vtkIdType> Label;
    vtkIdType Count;
    std::function<void(const std::vector<vtkIdType>&)> Apply;
  };
  std::vector<Scalar> Scalars;
  std::vector<Classes> ClassSets;
  std::vector<std::function<void(vtkDECGlobalValues&)>> Next;
  std::vector<Scalar> Resolved;
};

#endif
// VTK-HeaderTest-Exclude: vtkDECPartition.h
