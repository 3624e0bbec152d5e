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
 * Under ParaView's MPI engine (pvbatch, pvserver) each rank's input is a piece
 * of the mesh: the common start gives it global point ids and GhostLevels()
 * layers of ghost cells (vtkDECPartition), the filter computes on it, ghost
 * copies get their owners' values and global values are reduced over the
 * ranks, so that owned elements carry the serial result (docs/parallel.md). A
 * filter that cannot run on pieces says why in DistributedRefusal() and errors
 * on every rank.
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
class vtkMultiProcessController;

class DECFILTERS_EXPORT vtkDECAlgorithm : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkDECAlgorithm, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The processes a partitioned mesh is spread over (default: the global
   * controller, ParaView's MPI engine under pvbatch or pvserver). A filter runs
   * distributed when this controller has more than one process and the
   * pipeline asks for one piece of several; every rank must then execute it.
   * Set to null to run serially on whatever this rank holds.
   */
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

protected:
  vtkDECAlgorithm();
  ~vtkDECAlgorithm() override;

  /// The common start, then Execute(); returns 1 for empty input (warned), 0 on error.
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// Asks for the ghost layers GhostLevels() says when the input comes in pieces.
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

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

  /**
   * Layers of ghost cells the filter needs on a piece of a partitioned mesh so
   * that its result on owned elements is the serial one (default 1: every owned
   * vertex and edge sees all its triangles).
   */
  virtual int GhostLevels() { return 1; }

  /**
   * True for a filter whose result is a global solve (heat, Poisson, geodesic
   * distance, Hodge decomposition). On a mesh split over several ranks, unless
   * the filter SolvesDistributed() in this build, ExecuteGathered runs it on the
   * whole mesh on one rank, with a warning that says so, and sends the result
   * back.
   */
  virtual bool SolvesGlobally() { return false; }
  /**
   * True for a global-solve filter that solves on the pieces itself when this
   * build has PETSc (vtkDECDistributedSolver, handed to Execute() in
   * vtkDECExecution::Solver); default false: the solve is gathered.
   */
  virtual bool SolvesDistributed() { return false; }
  /// Why such a filter gathers, for its warning.
  virtual const char* GatherReason();

  /**
   * Collective: gather the pieces to one rank (vtkDECPartition::GatherMesh),
   * Execute() there on the whole mesh, and scatter the arrays it wrote back
   * onto every rank's piece. Returns the same on every rank.
   */
  int ExecuteGathered(vtkDECExecution& execution, bool hasPiece);
  /// Collective: false (with an error) when a split run has a Selection input, not supported.
  bool AcceptsSplitSelection(vtkDECExecution& execution);

  /**
   * Why the filter cannot run on the pieces of a distributed run (and what to do
   * instead), or null (default) when it can: such a filter then errors on every
   * rank rather than answer per piece.
   */
  virtual const char* DistributedRefusal() { return nullptr; }

  /// Called after every Execute(), done or not: where a solver filter drops what it keeps.
  virtual void ExecutionFinished() {}

  vtkMultiProcessController* Controller = nullptr;

private:
  std::unique_ptr<vtkDECSurfaceCache> SurfaceCache; // the surface of a non-polydata input

  vtkDECAlgorithm(const vtkDECAlgorithm&) = delete;
  void operator=(const vtkDECAlgorithm&) = delete;
};

#endif
