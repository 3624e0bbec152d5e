// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkDECFilterUtilities.h
 * @brief  private helpers shared by the DEC filters: the selected form, its
 *         storage location, and output arrays that follow the storage contract
 *
 * Not wrapped. See vtkDECComplex.h for the form-storage contract.
 */

#ifndef vtkDECFilterUtilities_h
#define vtkDECFilterUtilities_h

#include "vtkDECComplexPrivate.h"
#include "vtkSmartPointer.h"

#include <string>

class vtkAlgorithm;
class vtkDataArray;
class vtkDoubleArray;
class vtkInformation;
class vtkPolyData;
class vtkDECComplex;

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
InputStatus CheckInput(vtkAlgorithm* self, vtkPolyData* input);

/**
 * Acquire the shared complex for `input`; check that a DECEdges array in the
 * input's field data, if any, is the complex's edge table. When `needMetric`,
 * refuse meshes with a zero-area triangle. Returns nullptr with `error`.
 * Mesh warnings (isolated points, non-manifold edges) go out through `self`.
 */
vtkSmartPointer<vtkDECComplex> AcquireComplex(
  vtkAlgorithm* self, vtkPolyData* input, bool needMetric, std::string& error);

/// Warnings worth telling a user about this mesh ("" when clean).
std::string DescribeMeshWarnings(vtkDECComplex* complex);

/**
 * Store `values` (rows: elements of `where`, cols: components) as a new double
 * array named `name` on `output` following the storage contract, marked with
 * the form keys. Cell arrays get 0 on verts and lines. Makes it the active
 * scalars (or vectors for 3 components) of point or cell data.
 */
vtkDoubleArray* StoreForm(vtkPolyData* output, vtkDECComplex* complex, Element where,
  const Eigen::MatrixXd& values, const std::string& name, int degree, bool dual);

/// Add the DECEdges table to the output's field data unless it is there already.
void AddEdgesArray(vtkPolyData* output, vtkDECComplex* complex);

/**
 * The lumped mass (dual cell areas) of a Mass option shared by the Laplacian and
 * heat filters: 0 barycentric, 1 circumcentric (signed Voronoi), 2 mixed (Meyer).
 */
const std::vector<double>& LumpedMass(vtkDECComplexPrivate& core, int massType);
}

#endif
// VTK-HeaderTest-Exclude: vtkDECFilterUtilities.h
