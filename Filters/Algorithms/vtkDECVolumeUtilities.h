// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkDECVolumeUtilities.h
 * @brief  private helpers of the DEC volume filters: forms on a grid of tetrahedra
 *
 * Not wrapped. The storage contract (docs/conventions.md, "Volumes"): 0-forms point data,
 * 1-forms field data of E tuples (DECEdges order), 2-forms field data of F tuples
 * (DECTriangles order), 3-forms cell data; a dual form on the primal element it is dual to.
 */

#ifndef vtkDECVolumeUtilities_h
#define vtkDECVolumeUtilities_h

#include "vtkDECComplex.h"
#include "vtkDECComplexPrivate.h"
#include "vtkSmartPointer.h"

#include <string>

class vtkAlgorithm;
class vtkDataArray;
class vtkDoubleArray;
class vtkInformation;
class vtkInformationVector;
class vtkUnstructuredGrid;

namespace vtkDECVolumeUtilities
{
/// The primal element a stored volume form lives on.
enum class Element
{
  Vertex,      // point data
  Edge,        // field data, E tuples
  Triangle,    // field data, F tuples
  Tetrahedron, // cell data
};

/// The degree of a form on `where` (0 to 3).
int Degree(Element where);
/// Readable name: "vertices (point data)", "edges (field data, E tuples)", ...
const char* ElementName(Element where);
/// Number of elements of `where` in `complex`.
vtkIdType Count(vtkDECComplex* complex, Element where);

/// A form read from the input, one Eigen column per component.
struct Form
{
  vtkDataArray* Array = nullptr;
  Element Where = Element::Vertex;
  Eigen::MatrixXd Values; // rows: elements, cols: components
};

/**
 * The array selected by SetInputArrayToProcess(0, ...) (arrayInfo: GetInputArrayInformation(0))
 * in point, cell or field data, read as a form. A field array with E tuples is a 1-form, with
 * F tuples a 2-form (when E = F, its FORM_DEGREE key decides). False with `error`.
 */
bool ReadSelectedForm(vtkInformation* arrayInfo, vtkUnstructuredGrid* input,
  vtkDECComplex* complex, Form& form, std::string& error);

/// Read the named array (any association) as a form; false with `error`.
bool ReadForm(vtkDataArray* array, int association, vtkDECComplex* complex, Form& form,
  std::string& error);

/**
 * Store `values` (rows: elements of `where`, cols: components) as a new double array `name`
 * following the storage contract, marked with the form keys; point and cell arrays become
 * the active scalars (vectors for 3 components).
 */
vtkDoubleArray* StoreForm(vtkUnstructuredGrid* output, Element where, const Eigen::MatrixXd& values,
  const std::string& name, int degree, bool dual);

/// Add (replace) the DECEdges and DECTriangles field arrays of `complex` on `output`.
void AddTables(vtkUnstructuredGrid* output, vtkDECComplex* complex);

/// Store a point vector field (V x 3) or a cell one (T x 3) as the active vectors.
vtkDoubleArray* StoreVectors(vtkUnstructuredGrid* output, bool onCells, const Eigen::MatrixXd& vectors,
  const std::string& name);

/**
 * The edges (`degree` 1) or triangles (2) of the complex as a grid of VTK_LINE or
 * VTK_TRIANGLE cells on the input's points, with every field array of `source` that has E
 * (F) tuples as cell data.
 */
void FormsOnElements(vtkUnstructuredGrid* source, vtkDECComplex* complex, int degree,
  vtkUnstructuredGrid* out);

/// Whitney interpolation of a 1-form at the centroid of every tetrahedron (T x 3 vectors).
Eigen::MatrixXd WhitneySharpOnTetrahedra(vtkDECComplexPrivate& core, const Eigen::VectorXd& oneForm);
/// The same vectors averaged at the vertices, weighted by tetrahedron volume (V x 3).
Eigen::MatrixXd AverageOnVertices(vtkDECComplexPrivate& core, const Eigen::MatrixXd& cellVectors);
/// The 1-form of a point vector field: the trapezoid rule on every edge (exact for linear fields).
Eigen::VectorXd FlatOfPointVectors(vtkDECComplexPrivate& core, const Eigen::MatrixXd& pointVectors);
} // namespace vtkDECVolumeUtilities

/// What the common start of a DEC volume filter found (see vtkDECVolumeAlgorithm).
struct vtkDECVolumeExecution
{
  vtkUnstructuredGrid* Input = nullptr;
  vtkUnstructuredGrid* Output = nullptr;
  vtkSmartPointer<vtkDECComplex> Complex;
  vtkDECVolumeUtilities::Form Form; // the selected input array, when one was read
  vtkInformationVector** InputVector = nullptr;
  vtkInformationVector* OutputVector = nullptr;
};

#endif
// VTK-HeaderTest-Exclude: vtkDECVolumeUtilities.h
