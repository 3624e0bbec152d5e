// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECPLYReader
 * @brief   vtkPLYReader that also reads `tristrips` elements, as triangles
 *
 * VTK 9.2's vtkPLYReader reads the `vertex` and `face` elements of a PLY file
 * (ASCII or binary) with their colours, normals and texture coordinates, but
 * it silently ignores a `tristrips` element: a mesh stored as triangle strips
 * comes back as points without cells. This reader does what vtkPLYReader does
 * and then reads every `tristrips` element (property `vertex_indices`, a list
 * in which -1 starts a new strip), appending its triangles to the polygons.
 * The strip order alternates as usual (triangle k of a strip is
 * (v_k, v_k+1, v_k+2) for even k and (v_k+1, v_k, v_k+2) for odd k), so the
 * triangles keep the strip's orientation. Triangles that repeat a vertex (the
 * degenerate ones strips use to turn) are dropped. Strip triangles get no cell
 * data; when the file also has faces with cell data, the strip triangles' values
 * are 0. A strip index out of range is an error naming the strip; the output
 * is then empty.
 *
 * Field data "DECNumberOfStripTriangles" (one tuple) counts the triangles read
 * from strips.
 *
 * @sa vtkPLYReader vtkDECPrepareMesh vtkDECOFFReader
 */

#ifndef vtkDECPLYReader_h
#define vtkDECPLYReader_h

#include "DECFiltersModule.h" // For export macro
#include "vtkPLYReader.h"

class DECFILTERS_EXPORT vtkDECPLYReader : public vtkPLYReader
{
public:
  static vtkDECPLYReader* New();
  vtkTypeMacro(vtkDECPLYReader, vtkPLYReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkDECPLYReader() = default;
  ~vtkDECPLYReader() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkDECPLYReader(const vtkDECPLYReader&) = delete;
  void operator=(const vtkDECPLYReader&) = delete;
};

#endif
