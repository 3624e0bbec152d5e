// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECAlgorithm
 * @brief   abstract base of the DEC filters: the common start of every execution
 *
 * Every DEC filter starts the same way: the input's triangle surface (a
 * vtkPolyData as it is; any other vtkDataSet, e.g. the output of Clip or
 * Threshold, gets its outer surface extracted and triangulated, said in the
 * output's field data string "DECExtractedSurface"), the output a
 * shallow copy of it unless the filter builds new geometry, empty
 * input passed through with a warning, strips and other impossible input
 * refused, the shared vtkDECComplex acquired (refusing zero-area triangles
 * when the filter needs a metric), and the array selected with
 * SetInputArrayToProcess(0, ...) read as a form when the filter takes one.
 * vtkDECAlgorithm::RequestData does that once and hands the result to the
 * subclass's Execute(); subclasses say what they need by overriding
 * NeedsMetric(), ReadsInputForm() and CopiesInput(). A filter whose result
 * is a 1-form (field data, E tuples) gives itself a second output port
 * (SetNumberOfOutputPorts(2) in its constructor): port 1, "Edges", is the mesh
 * as its primal edges with every 1-form as cell data, so that it can be
 * coloured (vtkDECFilterUtilities::OneFormsOnEdges).
 *
 * @sa vtkDECComplex
 */

#ifndef vtkDECAlgorithm_h
#define vtkDECAlgorithm_h

#include "DECFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // For std::unique_ptr

struct vtkDECExecution;
struct vtkDECSurfaceCache;

class DECFILTERS_EXPORT vtkDECAlgorithm : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkDECAlgorithm, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkDECAlgorithm();
  ~vtkDECAlgorithm() override;

  /// The common start, then Execute(); returns 1 for empty input (warned), 0 on error.
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// Port 0 takes any vtkDataSet: a vtkPolyData as it is, any other its surface.
  int FillInputPortInformation(int port, vtkInformation* info) override;

  /// The filter's own work on what the common start found.
  virtual int Execute(vtkDECExecution& execution) = 0;

  /// True (default) when the filter refuses meshes without a metric (zero-area triangles).
  virtual bool NeedsMetric() { return true; }
  /// True (default) when the filter reads the array selected with SetInputArrayToProcess(0, ...).
  virtual bool ReadsInputForm() { return true; }
  /// True (default) when the output starts as a shallow copy of the input.
  virtual bool CopiesInput() { return true; }

  /// Called after every Execute(), done or not: where a solver filter drops what it keeps.
  virtual void ExecutionFinished() {}

private:
  std::unique_ptr<vtkDECSurfaceCache> SurfaceCache; // the surface of a non-polydata input

  vtkDECAlgorithm(const vtkDECAlgorithm&) = delete;
  void operator=(const vtkDECAlgorithm&) = delete;
};

#endif
