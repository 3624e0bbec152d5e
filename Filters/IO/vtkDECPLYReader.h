// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECPLYReader
 * @brief   read Stanford PLY meshes (.ply), triangle strips included, into vtkPolyData
 *
 * A PLY reader of its own (it does not use VTK's vtkPLY library, which crashes
 * or aborts on range maps, wrong list counts and truncated files). The reader
 * follows the header: it reads the elements in the order the header declares
 * them, and skips every element and property it does not use by its declared
 * type, so any element may come first (a MeshLab range map's `camera`, for
 * instance).
 *
 * Header: `ply`, `format ascii|binary_little_endian|binary_big_endian 1.0`,
 * `comment`, `obj_info`, `element NAME COUNT`, `property TYPE NAME` and
 * `property list COUNTTYPE ITEMTYPE NAME`, then `end_header`. Types are
 * char/int8, uchar/uint8, short/int16, ushort/uint16, int/int32, uint/uint32,
 * float/float32, double/float64. Lines may end with CR LF. The comments (and
 * obj_info lines, prefixed "obj_info ") are kept in GetComments(). An ASCII
 * body is read as a sequence of blank-separated values (one record per line
 * is usual but not required); integer properties take integers ("3" or
 * "3.0"), float properties decimal numbers, nan and inf included.
 *
 * Element `vertex` (required; properties x, y, z required, any numeric type):
 *
 * - points: float when x, y and z are all float, double otherwise;
 * - nx ny nz: point array "Normals" (float when all three are float, else
 *   double), the active normals;
 * - red green blue [alpha]: unsigned char point array "RGB" (or "RGBA" with
 *   alpha), the active scalars, as vtkPLYReader names them. Integer values
 *   are clamped to 0..255; float and double values are read as 0..1, scaled
 *   by 255, rounded and clamped (NaN gives 0; vtkPLYReader truncates them
 *   instead);
 * - the first pair of u v, s t, texture_u texture_v, texture_s texture_t:
 *   2-component point array "TCoords" (float when both are float, else
 *   double), the active texture coordinates;
 * - every other scalar property: a point array named after it, of its type.
 * - list properties of vertices are skipped.
 *
 * Element `face` (optional): its list `vertex_indices` (or `vertex_index`)
 * gives one polygon per face with the ids in file order, not triangulated.
 * The count may have any integer type, the indices any integer type, signed or
 * unsigned. Faces with fewer than 3 indices are dropped with one warning that
 * counts them (cell ids then differ from face numbers after the first one).
 * Face colours red green blue [alpha] become the cell array "RGB" or "RGBA"
 * (the active cell scalars, converted as for points); every other scalar
 * property becomes a cell array named after it, of its type (for example
 * "intensity", or MeshLab's "flags" and "quality"); other list properties
 * (such as "texcoord") are skipped.
 *
 * Element `tristrips` (optional): its list `vertex_indices` holds strips
 * separated by -1. Triangle k of a strip is (v_k, v_k+1, v_k+2) for even k and
 * (v_k+1, v_k, v_k+2) for odd k, so the triangles keep the strip's
 * orientation; triangles that repeat a vertex (the ones strips use to turn)
 * are dropped. With an unsigned item type there is no restart value. Strip
 * triangles follow the faces' polygons; they get 0 in every cell array. The
 * field array "DECNumberOfStripTriangles" (one vtkIdType) counts them; it is
 * present whenever the file has a tristrips element.
 *
 * Other elements are skipped. Data after the last element is ignored.
 *
 * Errors: a file that does not start with `ply`, an unknown format or a
 * version other than 1.0, a malformed header line, a list whose count type is
 * not an integer type, index lists of float items, no vertex element or no
 * x/y/z, a face or tristrips element without its index list, element counts
 * the rest of the file is too short to hold, negative list counts, lists
 * longer than the remaining data, a file that ends inside the data (binary or
 * ASCII), an ASCII token that is not a number of its property's type (or out
 * of its range), and vertex indices outside [0, number of vertices) in faces
 * and strips. Each gives one vtkErrorMacro that names the element, the record
 * index and the byte offset (binary) or line number (ASCII); the output is
 * then empty and RequestData returns 0. Counts are checked against the size
 * of the data before anything is allocated, so the reader never allocates
 * more than a small multiple of the input's size. Non-finite coordinates (nan,
 * inf) are read as they are; the DEC filters refuse them later.
 *
 * Instead of a file, the reader can parse bytes held in memory
 * (ReadFromInputString with InputString), as vtkPLYReader does.
 *
 * @sa vtkPLYReader vtkDECOFFReader vtkDECPrepareMesh
 */

#ifndef vtkDECPLYReader_h
#define vtkDECPLYReader_h

#include "DECIOModule.h" // For export macro
#include "vtkDECMeshReader.h"

class vtkStringArray;

class DECIO_EXPORT vtkDECPLYReader : public vtkDECMeshReader
{
public:
  static vtkDECPLYReader* New();
  vtkTypeMacro(vtkDECPLYReader, vtkDECMeshReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // FileName, ReadFromInputString and InputString: see vtkDECMeshReader.

  /// The header's comment lines (and obj_info lines, prefixed "obj_info ")
  /// of the last read, without the keyword.
  vtkGetObjectMacro(Comments, vtkStringArray);

  /**
   * Return 1 when the file starts with the line `ply`, 0 otherwise.
   */
  static int CanReadFile(VTK_FILEPATH const char* filename);

protected:
  vtkDECPLYReader();
  ~vtkDECPLYReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  ReadStatus ReadMesh(
    const std::string& bytes, const std::string& source, vtkPolyData* output) override;
  const char* GetFormatName() const override { return "PLY"; }

  vtkStringArray* Comments = nullptr;

private:
  vtkDECPLYReader(const vtkDECPLYReader&) = delete;
  void operator=(const vtkDECPLYReader&) = delete;
};

#endif
