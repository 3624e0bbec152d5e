// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkDECSelectedPoints.h
 * @brief  private: the points of a filter's surface that a vtkSelection, or a
 *         list of point ids, designates on the filter's input
 *
 * Not wrapped. Used by the filters that take points from the user
 * (vtkDECGeodesicDistance: the sources; vtkDECPoissonSolve: the Dirichlet set).
 * Ids and selections refer to the filter's input data set, as ParaView shows it
 * (Hover Points On, the spreadsheet view, the render view's selection tools).
 * When the input is a vtkPolyData the surface is the input itself; any other
 * data set gets its outer surface extracted (vtkDECAlgorithm), whose point data
 * "vtkOriginalPointIds" maps each surface point back to its input point. The volume
 * filters pass their grid as both (the complex's vertices are the grid's points).
 */

#ifndef vtkDECSelectedPoints_h
#define vtkDECSelectedPoints_h

#include "vtkType.h"

#include <string>
#include <vector>

class vtkDataObject;
class vtkDataSet;
class vtkSelection;

namespace vtkDECSelectedPoints
{
/**
 * The input point of every point of `surface` (one entry per surface point):
 * the point's own id when `surface` is `input`, its vtkOriginalPointIds value
 * otherwise. False with `error` when an extracted surface has no such array.
 */
bool InputPointIds(
  vtkDataObject* input, vtkDataSet* surface, std::vector<vtkIdType>& ids, std::string& error);

/**
 * Set marked[v] = 1 (marked has one entry per point of `surface`) for every
 * surface point whose input point `selection` selects; other entries are left
 * as they are. The selection is evaluated on `input` by vtkExtractSelection
 * (Preserve Topology), so every kind ParaView makes is understood: the id
 * selections of Select Points On / Select Cells On (content INDICES), the
 * frustum of Select Points Through, values, thresholds, locations and global
 * ids; the expression that combines several nodes (the selection modifiers
 * add, subtract and toggle) and the inverse flag are honoured, and ids beyond
 * the input select nothing. A selection of points marks those points, one of
 * cells the points of those cells (also a point selection with "containing
 * cells"). No selection, or one without nodes, marks nothing. False with
 * `error` when the nodes select elements other than points and cells, or mix
 * points and cells.
 */
bool Mark(vtkSelection* selection, vtkDataObject* input, vtkDataSet* surface,
  std::vector<unsigned char>& marked, std::string& error);
}

#endif
