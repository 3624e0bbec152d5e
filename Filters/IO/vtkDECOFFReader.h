// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECOFFReader
 * @brief   read Geomview OFF polygon meshes (.off) into vtkPolyData
 *
 * Reads the ASCII Object File Format of Geomview, the format of many mesh
 * collections (CGAL, Princeton shape benchmark, libigl data). VTK itself has no
 * OFF reader.
 *
 * Supported subset:
 *
 * - Header keyword `[ST][C][N][4][n]OFF` (the prefixes in any order, each at
 *   most once): `ST` texture coordinates, `C` vertex colours, `N` vertex
 *   normals, `n` an explicit dimension, which must be 3. `4` (homogeneous
 *   coordinates), a dimension other than 3 and `OFF BINARY` are refused with an
 *   error. The keyword is optional, as in Geomview: a file whose first token is
 *   an integer is read as plain OFF.
 * - The counts `NVertices NFaces [NEdges]` may follow the keyword on the same
 *   line or on later lines; NEdges is optional and ignored.
 * - One vertex per line: `x y z [nx ny nz] [r g b [a]] [s t]` in that order
 *   (normals with N, colour with C, texture coordinates with ST). Without C,
 *   values after those the header announces are ignored (with one warning
 *   that counts the lines); with C the number of colour values decides, so
 *   the line must hold exactly 3 or 4 of them.
 * - One face per line: `k i1 ... ik [colour]`, vertex ids counted from 0. The
 *   optional colour runs to the end of the line: 1 integer (a colormap index),
 *   or 3 or 4 numbers, read as 0..255 when all are integers and as 0..1 when
 *   any is not (Geomview's rule; "1 0 0" is therefore near-black).
 * - `#` starts a comment anywhere (also at the end of face lines); blank lines,
 *   CR-LF line ends and a UTF-8 byte order mark are accepted. Data after the
 *   last face is ignored.
 *
 * Output: points in double precision, in file order; every face with 3 or more
 * vertices becomes one polygon with its vertex ids exactly as in the file (no
 * triangulation: vtkDECPrepareMesh does that). Faces with fewer than 3 vertices
 * are skipped with one warning that counts them, so cell ids then differ from
 * face numbers. Arrays, each only when the file has that data:
 *
 * - point data "Normals" (double, 3 components; the active normals),
 * - point data "Colors" (unsigned char RGB, or RGBA when any vertex has an
 *   alpha; the active scalars; floats 0..1 are scaled by 255 and rounded,
 *   all values clamped to 0..255),
 * - point data "TextureCoordinates" (double, 2 components; the active TCoords),
 * - cell data "Colors" (unsigned char RGB or RGBA as for points; faces without
 *   a colour get Geomview's default grey 170, alpha 170),
 * - cell data "ColorMapIndex" (int; -1 on faces without an index),
 * - field data "OFFHeader" (string): the header keyword as written ("" when
 *   the file has none).
 *
 * Errors: any malformed input (missing or unknown header, counts that are not
 * non-negative integers or that the file is too short to hold, a token that is
 * not a number, a vertex or face line with too few values, a vertex index
 * outside [0, NVertices), a colour of 2 or more than 4 values, a file that ends
 * early) gives one vtkErrorMacro that names the line and what was expected,
 * an empty output, and RequestData returns 0. The reader never allocates more
 * than a small multiple of the input size, so absurd counts fail fast.
 * Non-finite coordinates (nan, inf) are read as they are; the DEC filters
 * refuse them later.
 *
 * Instead of a file, the reader can parse a string held in memory
 * (ReadFromInputString with InputString), as vtkPLYReader does.
 *
 * @sa vtkDECPrepareMesh vtkDECComplex
 */

#ifndef vtkDECOFFReader_h
#define vtkDECOFFReader_h

#include "DECIOModule.h" // For export macro
#include "vtkDECMeshReader.h"

class DECIO_EXPORT vtkDECOFFReader : public vtkDECMeshReader
{
public:
  static vtkDECOFFReader* New();
  vtkTypeMacro(vtkDECOFFReader, vtkDECMeshReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // FileName, ReadFromInputString and InputString: see vtkDECMeshReader.

  /**
   * Return 1 when the file starts (after blank lines and comments) with an
   * OFF-family header keyword, 0 otherwise. Files without the optional
   * keyword give 0 here even though RequestData reads them.
   */
  static int CanReadFile(VTK_FILEPATH const char* filename);

protected:
  vtkDECOFFReader();
  ~vtkDECOFFReader() override;

  ReadStatus ReadMesh(
    const std::string& bytes, const std::string& source, vtkPolyData* output) override;
  const char* GetFormatName() const override { return "OFF"; }


private:
  vtkDECOFFReader(const vtkDECOFFReader&) = delete;
  void operator=(const vtkDECOFFReader&) = delete;
};

#endif
