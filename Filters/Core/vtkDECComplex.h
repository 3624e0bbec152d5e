// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECComplex
 * @brief   the simplicial complex of a triangle mesh with its dual geometry and DEC operators
 *
 * vtkDECComplex is the single core object that every DEC filter asks for what it
 * needs. It is not a filter. Build() reads the triangles of a vtkPolyData once;
 * everything else (edge lengths, areas, cotangents, dual vertices, dual edge
 * lengths, dual areas, Hodge stars, exterior derivatives, Laplacians) is
 * computed on first request and cached. Acquire() shares one complex between
 * all filters of a pipeline: outputs are shallow copies of their input, so the
 * vtkPoints and polygon vtkCellArray objects, and hence the complex, are the same
 * all the way down the chain. A cached complex is reused only while those
 * objects, their modification times and a 64-bit fingerprint of their contents
 * (coordinates, offsets and connectivity) are unchanged, so coordinates or
 * cells edited in place (vtkPoints::SetPoint, writes into the arrays through
 * numpy) are seen as soon as the pipeline re-executes (the data set's
 * Modified()); the fingerprint costs one pass over the arrays (8 ms at 327k
 * triangles, 3 % of a build), and only when a data set asks that was not
 * checked at its current modification time.
 *
 * Building is O(V + E + F) in memory and O(F log F) in time (one sort of the
 * 3F half-edges); there is no per-element search.
 *
 * Conventions: docs/conventions.md is the contract (element order, orientation,
 * boundary operators and d, dual complex, Hodge stars, Laplacian sign, masses,
 * form storage on vtkPolyData, option codes). In short: edges are (i, j),
 * i < j, sorted, published as the field array "DECEdges" (EdgesArrayName());
 * d0 = boundary1^T, d1 = boundary2^T; GetOperator(Laplacian) is
 * L = -d0^T *1 d0 (analyst's sign); every array a DEC filter writes carries
 * FORM_DEGREE() and FORM_IS_DUAL(). The DualTypes codes are those of
 * vtkDECOptions.
 *
 * Volumes: Build(vtkUnstructuredGrid*) makes the same complex one dimension up
 * for a grid of tetrahedra (GetDimension() 3): the triangles are then every
 * distinct face (i < j < k, sorted, published as "DECTriangles"), the edges are
 * built from them as on a surface, and D2, Star3 and the volume Hodge stars are
 * added (docs/conventions.md, "Volumes"). Circumcentric stars are signed, so
 * d0^T *1 d0 is the P1 finite-element stiffness matrix of the grid exactly.
 * Zero-volume tetrahedra have no metric (IsMetricValid() false).
 *
 * @warning Non-manifold edges (more than two triangles) are accepted: every
 * local operator is the sum over incident triangles, which is well defined.
 * Degenerate (zero-area) triangles have no metric: IsMetricValid() is false and
 * the metric-dependent filters refuse the mesh, naming the first one.
 *
 * @sa vtkDECOptions vtkDECLaplacian vtkDECHodgeStar vtkDECExteriorDerivative
 */

#ifndef vtkDECComplex_h
#define vtkDECComplex_h

#include "DECCoreModule.h" // For export macro
#include "vtkDECOptions.h" // For the option codes
#include "vtkObject.h"
#include "vtkSmartPointer.h" // For Acquire

#include <memory> // For std::unique_ptr
#include <string> // For error text

class vtkDataArray;
class vtkDoubleArray;
class vtkIdTypeArray;
class vtkTypeInt32Array;
class vtkInformationIntegerKey;
class vtkPolyData;
class vtkUnstructuredGrid;
class vtkDECComplexPrivate;

class DECCORE_EXPORT vtkDECComplex : public vtkObject
{
public:
  static vtkDECComplex* New();
  vtkTypeMacro(vtkDECComplex, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Where dual vertices sit in each triangle: aliases of the vtkDECOptions codes.
  enum DualTypes
  {
    Barycentric = vtkDECOptions::Barycentric,
    Circumcentric = vtkDECOptions::Circumcentric,
    Incentric = vtkDECOptions::Incentric
  };

  /// Operators GetOperator() can return.
  enum Operators
  {
    D0 = 0,        ///< E x V exterior derivative on 0-forms
    D1 = 1,        ///< F x E exterior derivative on 1-forms
    Star0 = 2,     ///< V x V diagonal, dual areas
    Star1 = 3,     ///< E x E diagonal, dual/primal edge length ratio
    Star2 = 4,     ///< F x F diagonal, 1 / triangle area
    Laplacian = 5, ///< V x V, -d0^T *1 d0 (weak, analyst's sign)
    Mass = 6,      ///< V x V diagonal lumped mass (same as Star0 for the dual type)
    MixedMass = 7, ///< V x V diagonal Voronoi area clamped on obtuse triangles (Meyer 2003)
    D2 = 8,        ///< T x F exterior derivative on 2-forms (volumes)
    Star3 = 9      ///< T x T diagonal, 1 / tetrahedron volume (volumes)
  };

  /**
   * Build the complex from the triangles of a mesh. Returns false (and keeps
   * the reason in GetErrorMessage()) when a poly is not a triangle, the mesh has
   * triangle strips, a triangle uses a point id out of range, or a point is NaN/Inf.
   */
  bool Build(vtkPolyData* mesh);

  /**
   * Build the volume complex of a grid of tetrahedra (GetDimension() becomes 3).
   * Returns false (reason in GetErrorMessage()) when a cell is not a tetrahedron
   * (naming the first and its type), a tetrahedron uses a point id out of range
   * or twice, or a point is NaN/Inf. Zero-volume and inverted tetrahedra are
   * accepted here and counted (GetNumberOfDegenerateTetrahedra(),
   * GetNumberOfInvertedTetrahedra()); the volume filters refuse the former.
   */
  bool Build(vtkUnstructuredGrid* grid);

#ifndef __VTK_WRAP__
  /**
   * A complex for this mesh, shared with every other filter that asked for the
   * same points and polys objects, unchanged since (same MTimes, same contents). Builds it if needed. Returns
   * nullptr and fills `error` when Build() fails.
   */
  static vtkSmartPointer<vtkDECComplex> Acquire(vtkPolyData* mesh, std::string& error);
  /// The same for a grid of tetrahedra (its points and cells objects, unchanged since).
  static vtkSmartPointer<vtkDECComplex> Acquire(vtkUnstructuredGrid* grid, std::string& error);
#endif

  /// Shared complex for Python users; nullptr when the mesh is not valid.
  static vtkDECComplex* GetSharedComplex(vtkPolyData* mesh);
  static vtkDECComplex* GetSharedComplex(vtkUnstructuredGrid* grid);

  /// Forget every cached complex (tests and memory-conscious callers).
  static void ClearCache();

  /// The reason the last Build() failed, "" after success.
  const char* GetErrorMessage() { return this->ErrorMessage.c_str(); }

  ///@{
  /// Counts. V is the number of input points (including isolated ones).
  vtkIdType GetNumberOfVertices();
  vtkIdType GetNumberOfEdges();
  vtkIdType GetNumberOfTriangles();
  vtkIdType GetNumberOfReferencedVertices();
  vtkIdType GetNumberOfIsolatedVertices();
  vtkIdType GetNumberOfBoundaryEdges();
  vtkIdType GetNumberOfNonManifoldEdges();
  vtkIdType GetNumberOfDegenerateTriangles();
  ///@}

  /// First triangle with zero area (-1 if none); first non-manifold edge (-1).
  vtkIdType GetFirstDegenerateTriangle();
  vtkIdType GetFirstNonManifoldEdge();

  /// True when every triangle (volumes: tetrahedron) has a positive area (volume): a metric exists.
  bool IsMetricValid();

  ///@{
  /**
   * Volumes. GetDimension() is 2 for a triangle mesh, 3 for a grid of
   * tetrahedra. Boundary triangles belong to one tetrahedron; non-manifold ones
   * to more than two; an orientation conflict is an interior triangle that its
   * two tetrahedra orient the same way; inverted tetrahedra have a negative
   * signed volume (left-handed vertex order). First...() gives -1 when none.
   */
  int GetDimension();
  vtkIdType GetNumberOfTetrahedra();
  vtkIdType GetNumberOfBoundaryTriangles();
  vtkIdType GetNumberOfNonManifoldTriangles();
  vtkIdType GetFirstNonManifoldTriangle();
  vtkIdType GetNumberOfOrientationConflictTriangles();
  vtkIdType GetFirstOrientationConflictTriangle();
  vtkIdType GetNumberOfDegenerateTetrahedra();
  vtkIdType GetFirstDegenerateTetrahedron();
  vtkIdType GetNumberOfInvertedTetrahedra();
  vtkIdType GetFirstInvertedTetrahedron();
  ///@}

  /// The triangle table (F tuples, 3 components, i < j < k, sorted) of a volume complex.
  void GetTriangles(vtkIdTypeArray* triangles);
  /// A new "DECTriangles" array for field data.
  vtkSmartPointer<vtkIdTypeArray> NewTrianglesArray();
  /// The name of the triangle-table field array of volumes: "DECTriangles".
  static const char* TrianglesArrayName() { return "DECTriangles"; }

  /// Cell id of triangle 0 in the polydata (number of verts plus lines).
  vtkIdType GetTriangleCellOffset();

  /// V - E + F over the referenced vertices, the edges and the triangles (volumes: - T).
  vtkIdType GetEulerCharacteristic();

  /// Number of closed loops formed by boundary edges.
  vtkIdType GetNumberOfBoundaryLoops();

  /// The edge table (E tuples, 2 components, i < j, sorted).
  void GetEdges(vtkIdTypeArray* edges);

  /// A new "DECEdges" array for field data.
  vtkSmartPointer<vtkIdTypeArray> NewEdgesArray();

  /// Per vertex: 1 where the vertex lies on a boundary edge.
  bool IsBoundaryVertex(vtkIdType v);

  /**
   * An operator as COO triplets (rows, cols, values; duplicates already summed).
   * dualType selects the dual for stars, Laplacian and Mass. Returns false for an
   * unknown operator or a metric operator on a mesh without metric.
   */
  bool GetOperator(int op, int dualType, vtkIdTypeArray* rows, vtkIdTypeArray* cols,
    vtkDoubleArray* values);

  /**
   * The same operator in compressed sparse row form, the layout of
   * scipy.sparse.csr_matrix((values, columns, rowOffsets)): row r holds the
   * entries rowOffsets[r] to rowOffsets[r + 1] - 1 of columns and values, with
   * ascending columns and no duplicates. Same checks and return as GetOperator;
   * written straight from the stored matrix (no triplets, no sort).
   * The vtkTypeInt32Array form hands over 32-bit indices, the width the
   * operators are stored with and scipy.sparse's own for them: numpy views of
   * its arrays become a csr_matrix with no copy (vtkdec.operators uses it).
   */
  bool GetOperatorCSR(int op, int dualType, vtkIdTypeArray* rowOffsets, vtkIdTypeArray* columns,
    vtkDoubleArray* values);
  bool GetOperatorCSR(int op, int dualType, vtkTypeInt32Array* rowOffsets,
    vtkTypeInt32Array* columns, vtkDoubleArray* values);

  /// Number of rows/columns of an operator.
  vtkIdType GetOperatorRows(int op);
  vtkIdType GetOperatorColumns(int op);

  /// The name of the edge-table field array: "DECEdges".
  static const char* EdgesArrayName() { return "DECEdges"; }

  ///@{
  /// Information keys on every array a DEC filter writes.
  static vtkInformationIntegerKey* FORM_DEGREE();
  static vtkInformationIntegerKey* FORM_IS_DUAL();
  ///@}

  /**
   * Information key (value 1) on the arrays that hold ids or labels rather
   * than values (DECInputPointId, DECInputCellId, DECOutputPointIds, EdgeId,
   * EdgeKind, ComponentId): the plugin's array menus leave them out, so no
   * filter defaults to one, and a filter given one warns. Masks (IsBoundary...)
   * are values: a heat source or a set of fixed points.
   */
  static vtkInformationIntegerKey* BOOKKEEPING();

  /// Mark an array as a k-form (primal or dual).
  static void MarkForm(vtkDataArray* array, int degree, bool dual);

  /// Human-readable name of a dual type ("Barycentric", ...).
  static const char* GetDualTypeName(int dualType);

#ifndef __VTK_WRAP__
  /// The C++ core with Eigen types, for the filters of this module.
  vtkDECComplexPrivate& GetPrivate() { return *this->Private; }
#endif

protected:
  vtkDECComplex();
  ~vtkDECComplex() override;

  std::unique_ptr<vtkDECComplexPrivate> Private;
  std::string ErrorMessage;

private:
  vtkDECComplex(const vtkDECComplex&) = delete;
  void operator=(const vtkDECComplex&) = delete;
};

#endif
