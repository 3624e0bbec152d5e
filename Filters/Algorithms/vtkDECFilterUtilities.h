// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkDECFilterUtilities.h
 * @brief  private helpers shared by the DEC filters: the selected form, its
 *         storage location, and output arrays that follow the storage contract
 *
 * Not wrapped. See docs/conventions.md for the form-storage contract.
 */

#ifndef vtkDECFilterUtilities_h
#define vtkDECFilterUtilities_h

#include "vtkDECComplexPrivate.h"
#include "vtkDECLaplaceSystem.h"
#include "vtkDECOptions.h"
#include "vtkFieldData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkWeakPointer.h"

#include <string>

class vtkAbstractArray;
class vtkAlgorithm;
class vtkCellArray;
class vtkDataArray;
class vtkDoubleArray;
class vtkInformation;
class vtkInformationVector;
class vtkPolyData;
class vtkDECComplex;
class vtkDECLinearSolver;
class vtkDECPartition;
class vtkDECGlobalValues;
class vtkDECDistributedSolver;

namespace vtkDECFilterUtilities
{
/// The primal element a stored form lives on.
enum class Element
{
  Vertex,   // point data
  Edge,     // field data, E tuples in DECEdges order
  Triangle, // cell data of the triangles
};

/// Readable name: "vertices (point data)", ...
const char* ElementName(Element element);

/// A form read from the input, one Eigen column per component.
struct InputForm
{
  vtkDataArray* Array = nullptr;
  Element Where = Element::Vertex;
  Eigen::MatrixXd Values; // rows: elements, cols: components
};

/**
 * Find the array selected by SetInputArrayToProcess(0, ...) (arrayInfo is the
 * algorithm's GetInputArrayInformation(0)) in point, cell or field data, check
 * it against the complex and copy it into `form`. Field data arrays must have E
 * tuples; cell arrays are read on the triangles. Returns false with `error`.
 */
bool ReadSelectedForm(vtkInformation* arrayInfo, vtkPolyData* input, vtkDECComplex* complex,
  InputForm& form, std::string& error);

/// What a filter should do with its input before building anything.
enum class InputStatus
{
  Proceed,
  Empty,   // no triangles: warned; output the shallow copy, return 1
  Invalid, // triangle strips: error reported; return 0
};

/// Common first check of every DEC filter, reporting through `self`.
InputStatus CheckInput(vtkAlgorithm* self, vtkPolyData* input, bool warnIfEmpty = true);

/**
 * Acquire the shared complex for `input`; check that a DECEdges array in the
 * input's field data, if any, is the complex's edge table. When `needMetric`,
 * refuse meshes with a zero-area triangle. Returns nullptr with `error`.
 * Mesh warnings (isolated points, non-manifold edges) go out through `self`.
 */
vtkSmartPointer<vtkDECComplex> AcquireComplex(
  vtkAlgorithm* self, vtkPolyData* input, bool needMetric, std::string& error);

} // namespace vtkDECFilterUtilities

/// The last surface a filter extracted, reused while its input is unchanged (same object and
/// MTime), so that the complex built on it and the factors keyed by that complex are reused too.
struct vtkDECSurfaceCache
{
  vtkWeakPointer<vtkDataObject> Source;
  vtkMTimeType Time = 0;
  vtkSmartPointer<vtkPolyData> Surface;
  std::string Note;
};

/// What the common start of a DEC filter's RequestData found (see vtkDECAlgorithm).
struct vtkDECExecution
{
  vtkPolyData* Input = nullptr; // the input, or the surface extracted from it
  vtkSmartPointer<vtkPolyData> ExtractedSurface; // holds that surface
  std::string SurfaceNote;                       // what SurfaceOf did ("" for polydata)
  vtkPolyData* Output = nullptr;
  vtkSmartPointer<vtkDECComplex> Complex;
  vtkDECFilterUtilities::InputForm Form; // the selected input array, when one was read
  vtkInformationVector** InputVector = nullptr;
  vtkInformationVector* OutputVector = nullptr;
  /// The filter's input as given, which point ids refer to (a gathered run: the whole mesh).
  vtkDataObject* Original = nullptr;
  /// The Selection port's information vector, when the filter has one (a gathered run: none).
  vtkInformationVector* SelectionVector = nullptr;
  /// This rank's share of the mesh (serial: all of it, everything owned).
  vtkDECPartition* Partition = nullptr;
  vtkSmartPointer<vtkPolyData> Piece; // holds the prepared piece of a distributed run
  /// Global values, reduced over the ranks after Execute and written to field data.
  vtkDECGlobalValues* Globals = nullptr;
  /// The distributed solver of a filter whose global solve runs on the pieces (else null).
  vtkDECDistributedSolver* Solver = nullptr;
};

namespace vtkDECFilterUtilities
{
using Execution = vtkDECExecution;

/// How a filter goes on after BeginExecution.
enum class Start
{
  Proceed,  // compute
  Finished, // nothing to compute (no triangles, warned): return 1
  Failed,   // an error was reported: return 0
};

/**
 * The common start of every DEC filter's RequestData: typed input and output
 * (the output a shallow copy of the input when `copyInput`), CheckInput,
 * AcquireComplex and, when `readForm`, the array selected with
 * SetInputArrayToProcess(0, ...). Errors and warnings go out through `self`.
 */
Start BeginExecution(vtkAlgorithm* self, vtkInformationVector** inputVector,
  vtkInformationVector* outputVector, bool needMetric, bool readForm, Execution& execution,
  bool copyInput = true, vtkDECSurfaceCache* surfaceCache = nullptr, int ghostLevels = 1);

/// Error (through `self`) unless the form lives on `where`; `operation` names the filter's job.
bool RequireElement(vtkAlgorithm* self, const InputForm& form, Element where, const char* operation);

/// Warnings worth telling a user about this mesh ("" when clean).
std::string DescribeMeshWarnings(vtkDECComplex* complex);

/**
 * Store `values` (rows: elements of `where`, cols: components) as a new double
 * array named `name` on `output` following the storage contract, marked with
 * the form keys. Cell arrays get 0 on verts and lines. Makes it the active
 * scalars (or vectors for 3 components) of point or cell data.
 */
vtkDoubleArray* StoreForm(vtkPolyData* output, vtkDECComplex* complex, Element where,
  const Eigen::Ref<const Eigen::MatrixXd>& values, const std::string& name, int degree,
  bool dual);

/// Replace the one-tuple field array `name` of `fieldData` by one holding `value`.
template <typename ArrayT, typename ValueT>
void SetFieldValue(vtkFieldData* fieldData, const char* name, const ValueT& value)
{
  auto array = vtkSmartPointer<ArrayT>::New();
  array->SetName(name);
  array->SetNumberOfValues(1);
  array->SetValue(0, value);
  fieldData->RemoveArray(name);
  fieldData->AddArray(array);
}

/// The same on `output`'s field data.
template <typename ArrayT, typename ValueT>
void SetFieldValue(vtkPolyData* output, const char* name, const ValueT& value)
{
  SetFieldValue<ArrayT>(output->GetFieldData(), name, value);
}

/// Field data "IntrinsicDelaunayFlips" = `flips` when the option was `used`; removed otherwise.
void ReportIntrinsicFlips(vtkPolyData* output, bool used, vtkIdType flips);

/**
 * The end of a warning about vertices with a non-positive lumped mass, for the
 * Mass option `mass` (0 barycentric, 1 circumcentric, 2 mixed): names the mass
 * and the remedy that applies. Only the signed circumcentric (Voronoi) area can
 * be negative on a valid mesh (obtuse triangles), so only it gets "use Mixed";
 * the others are non-positive only next to zero-area triangles.
 */
std::string NonPositiveMassAdvice(int mass);

/**
 * Say that `self` stopped because its execution was aborted (AbortExecute, or
 * ParaView's abort button): the executive then empties the output and marks
 * it ABORTED, so without this nothing tells a user why the DEC arrays are
 * missing. A warning through `self`.
 */
void ReportAbort(vtkAlgorithm* self);

/**
 * True for arrays that hold ids or labels rather than values: those
 * marked vtkDECComplex::BOOKKEEPING(), VTK's and ParaView's id arrays
 * (vtkOriginalPointIds, vtkOriginalCellIds, vtkGhostType...) and the global or
 * pedigree ids attribute of `owner`.
 */
bool IsBookkeeping(vtkAbstractArray* array, vtkDataSetAttributes* owner);

/// Mark the DEC filters' id and label arrays of `output` with vtkDECComplex::BOOKKEEPING().
void MarkBookkeepingArrays(vtkPolyData* output);

/**
 * The triangle surface of any vtkDataSet input: a vtkPolyData is returned as
 * it is; any other data set (the output of Clip, Threshold, a volume reader...)
 * has its outer surface extracted (vtkDataSetSurfaceFilter, with
 * vtkOriginalPointIds / vtkOriginalCellIds back into the input) and
 * triangulated, held by `holder`. Null (with `error`) for data that is not a
 * vtkDataSet. `note` says what was done ("" for polydata); filters store it in
 * the output's field data string "DECExtractedSurface".
 */
vtkPolyData* SurfaceOf(vtkDataObject* input, vtkSmartPointer<vtkPolyData>& holder,
  std::string& note, std::string& error, vtkDECSurfaceCache* cache = nullptr);

/// Field data string "DECExtractedSurface" = `note`, when a surface was extracted.
void NoteExtractedSurface(vtkPolyData* output, const std::string& note);

/// Accept any vtkDataSet on input port 0 (its surface is used; see SurfaceOf).
void AcceptAnyDataSet(vtkInformation* info);

/// Add the DECEdges table to the output's field data unless it is there already.
void AddEdgesArray(vtkPolyData* output, vtkDECComplex* complex);

/// The filters' Formulation, Mass and IntrinsicDelaunay properties (their int codes).
struct LaplaceOptions
{
  int Formulation = vtkDECOptions::Circumcentric; ///< dual of *1: Circumcentric (cotan) or Barycentric (barycentric DEC)
  int Mass = vtkDECOptions::Mixed; ///< Barycentric, Circumcentric (signed Voronoi) or Mixed (Meyer)
  bool IntrinsicDelaunay = false; ///< cotan weights of the intrinsic Delaunay triangulation
  /// What removes negative cotan weights, for the warning of BuildLaplaceSystem: the filters
  /// with an IntrinsicDelaunay option keep the default, the others name their own remedy.
  const char* NegativeWeightsRemedy = "turn on IntrinsicDelaunay (its cotan weights are all "
                                      "non-negative)";
};

/**
 * The one place where the filters' option codes become the core's options; false with
 * `error` for a code out of range.
 */
bool ToCoreOptions(const LaplaceOptions& options, vtkDECLaplaceOptions& core, std::string& error);

/// K and M (vtkDECLaplaceSystem.h, in DEC::Core).
using LaplaceSystem = vtkDECLaplaceSystem;

/**
 * One warning through `self` when `count` > 0: the count of edges with negative cotan weights
 * (of `edges` in all), what they break, and `remedy` (what the user can do about it).
 */
void WarnNegativeWeights(vtkAlgorithm* self, vtkIdType count, vtkIdType edges, const char* remedy);

/**
 * Build K and M for these options; false with `error` when it cannot. When the plain cotan
 * operator is used (Formulation 0 without IntrinsicDelaunay) and has negative weights, their
 * count goes to system.NegativeWeights and one warning (WarnNegativeWeights, with
 * options.NegativeWeightsRemedy) goes out through `self` (none when `self` is nullptr).
 */
bool BuildLaplaceSystem(vtkAlgorithm* self, vtkDECComplexPrivate& core,
  const LaplaceOptions& options, LaplaceSystem& system, std::string& error);

/**
 * The dual edges as polyline cells, the convention of vtkDECDualMesh's
 * OutputDualEdges: line e (e < E, DECEdges order) is center(t1) -> midpoint(e)
 * -> center(t2), from the first triangle of e in which e = (i, j) runs j -> i to
 * the first in which it runs i -> j (the first two when they all agree), and
 * one half at a boundary edge (midpoint -> center where e runs i -> j in its
 * triangle, center -> midpoint otherwise); on a consistently oriented mesh line
 * e is e turned by +90 degrees about the normal. Each further triangle of a
 * non-manifold edge adds, after the E polylines, a 2-point line between the
 * midpoint and that triangle's center (oriented the same way as a boundary
 * half); `extraEdges` receives the edge of each such line. Point ids: the
 * center of triangle t is centerOffset + t, the midpoint of edge e is
 * midpointOffset + e. Linear; checks `self`'s abort flag (nullptr: aborted).
 */
vtkSmartPointer<vtkCellArray> DualEdgeLines(vtkAlgorithm* self, const vtkDECComplexPrivate& core,
  vtkIdType centerOffset, vtkIdType midpointOffset, std::vector<vtkIdType>& extraEdges);

/**
 * A cell-data copy of a field array with E tuples (a 1-form in DECEdges order):
 * `ncells` tuples, cells r E .. (r + 1) E - 1 hold tuples 0 .. E - 1 for each r <
 * repeat, and each later cell x (counted from repeat E) holds tuple
 * (*extraEdges)[x], or 0 when extraEdges is null. Name, component names and
 * information keys (the form marks) are kept.
 */
vtkSmartPointer<vtkAbstractArray> EdgeArrayToCells(vtkAbstractArray* source, vtkIdType ncells,
  int repeat, const std::vector<vtkIdType>* extraEdges);

/// The primal edges as lines, cell e = edge e from Edges[e][0] to Edges[e][1] (DECEdges order).
vtkSmartPointer<vtkCellArray> PrimalEdgeLines(const vtkDECComplexPrivate& core);

/**
 * `edges` = the mesh of `output` as its primal edges (lines, cell e = edge e),
 * with every 1-form of `output`'s field data (E tuples, DECEdges excluded) as
 * cell data and `output`'s point data passed: the filters' second output port
 * ("Edges"), where a 1-form can be coloured with one click.
 */
void OneFormsOnEdges(vtkPolyData* output, vtkDECComplex* complex, vtkPolyData* edges);
}

#endif
// VTK-HeaderTest-Exclude: vtkDECFilterUtilities.h
