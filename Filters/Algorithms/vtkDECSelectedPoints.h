// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkDECSelectedPoints.h
 * @brief  private: the points of a mesh that a vtkSelection selects, as
 *         ParaView's Extract Selection reads it
 *
 * Not wrapped. Used by the filters that take a selection on an input port
 * (vtkDECGeodesicDistance: the sources; vtkDECPoissonSolve: the Dirichlet set).
 */

#ifndef vtkDECSelectedPoints_h
#define vtkDECSelectedPoints_h

#include <string>
#include <vector>

class vtkPolyData;
class vtkSelection;

namespace vtkDECSelectedPoints
{
/**
 * Set marked[v] = 1 (marked has one entry per point of `mesh`) for every point
 * that `selection` selects; other entries are left as they are. The selection is
 * evaluated by vtkExtractSelection (Preserve Topology) on `mesh`, so every kind
 * ParaView makes is understood: the id selections of Select Points On / Select
 * Cells On (content INDICES), the frustum of Select Points Through, values,
 * thresholds, locations and global ids; the expression that combines several
 * nodes (the selection modifiers add, subtract and toggle) and the inverse flag
 * are honoured, and ids beyond the mesh select nothing. A selection of points
 * marks those points, one of cells the points of those cells (also a point
 * selection with "containing cells"). No selection, or one without nodes,
 * marks nothing. False with `error` when the nodes select elements other than
 * points and cells, or mix points and cells.
 */
bool Mark(vtkSelection* selection, vtkPolyData* mesh, std::vector<unsigned char>& marked,
  std::string& error);
}

#endif
