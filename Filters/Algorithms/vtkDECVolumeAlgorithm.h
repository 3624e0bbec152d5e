// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECVolumeAlgorithm
 * @brief   abstract base of the DEC volume filters: the common start on a grid of tetrahedra
 *
 * The volume filters (vtkDECVolume...) take a vtkUnstructuredGrid whose cells are all
 * tetrahedra (VTK_TETRA) and work on its volume complex (vtkDECComplex built from the grid,
 * GetDimension() 3): vertices, edges (DECEdges), triangles (DECTriangles) and tetrahedra.
 * RequestData does what every one of them needs once, then calls the subclass's Execute():
 *
 * - the output a shallow copy of the input (unless the filter builds new geometry), the
 *   field arrays "DECEdges" and "DECTriangles" added so that 1- and 2-forms can be read back;
 * - an input without cells passed through with a warning;
 * - the shared complex acquired; a cell that is not a tetrahedron, an out-of-range or
 *   repeated point id, or a NaN/Inf point refused with an error naming the first one; when the
 *   filter needs a metric (NeedsMetric()), a zero-volume tetrahedron refused, naming it;
 * - documented warnings, naming the first element: inverted tetrahedra (negative signed
 *   volume; the metric uses their unsigned volume, d their vertex order), interior triangles
 *   that their two tetrahedra orient the same way, non-manifold triangles (more than two
 *   tetrahedra; every local operator sums over them), points no tetrahedron uses;
 * - the array selected with SetInputArrayToProcess(0, ...) read as a form when
 *   ReadsInputForm(): point data a 0-form, field data of E tuples a 1-form, of F tuples a
 *   2-form, cell data a 3-form (docs/conventions.md, "Volumes").
 *
 * A filter that writes 1- or 2-forms has output ports 1 ("Edges": the edges as VTK_LINE
 * cells, every E-tuple field array as cell data) and 2 ("Triangles": the triangles as
 * VTK_TRIANGLE cells, every F-tuple field array as cell data), so that they can be coloured.
 *
 * Under ParaView's MPI engine a grid split over several ranks is refused on every rank with
 * an error (the volume filters run on one piece: apply Merge Blocks / Aggregate Dataset
 * first); a split run never answers per piece.
 *
 * @sa vtkDECComplex vtkDECAlgorithm
 */

#ifndef vtkDECVolumeAlgorithm_h
#define vtkDECVolumeAlgorithm_h

#include "DECFiltersModule.h" // For export macro
#include "vtkUnstructuredGridAlgorithm.h"

struct vtkDECVolumeExecution;
class vtkMultiProcessController;

class DECFILTERS_EXPORT vtkDECVolumeAlgorithm : public vtkUnstructuredGridAlgorithm
{
public:
  vtkTypeMacro(vtkDECVolumeAlgorithm, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The processes a partitioned grid is spread over (default: the global controller).
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

protected:
  vtkDECVolumeAlgorithm();
  ~vtkDECVolumeAlgorithm() override;

  /// The common start, then Execute(); returns 1 for empty input (warned), 0 on error.
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// Port 0 takes a vtkUnstructuredGrid.
  int FillInputPortInformation(int port, vtkInformation* info) override;
  /// Ports 1 and 2 (when the filter has them) are the Edges and Triangles grids.
  int FillOutputPortInformation(int port, vtkInformation* info) override;

  /// The filter's own work on what the common start found.
  virtual int Execute(vtkDECVolumeExecution& execution) = 0;
  /// True (default) when the filter refuses grids without a metric (zero-volume tetrahedra).
  virtual bool NeedsMetric() { return true; }
  /// True (default) when the filter reads the array selected with SetInputArrayToProcess(0, ...).
  virtual bool ReadsInputForm() { return true; }
  /// True (default) when the output starts as a shallow copy of the input.
  virtual bool CopiesInput() { return true; }

  vtkMultiProcessController* Controller = nullptr;

private:
  vtkDECVolumeAlgorithm(const vtkDECVolumeAlgorithm&) = delete;
  void operator=(const vtkDECVolumeAlgorithm&) = delete;
};

#endif
