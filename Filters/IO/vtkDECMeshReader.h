// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECMeshReader
 * @brief   abstract base of the DEC readers: a file or an in-memory string, read whole
 *
 * What vtkDECOFFReader and vtkDECPLYReader share: the FileName, or with
 * ReadFromInputString the bytes in InputString (as vtkPLYReader offers); the
 * whole source is loaded into memory once (its size checked first), so a
 * parser can check every count against the bytes that are left before it
 * allocates anything. The whole mesh goes to piece 0 of a partitioned request;
 * other pieces are empty. RequestData does that, and turns a failed load or
 * an exception (out of memory included) into an error and an empty output;
 * subclasses parse the bytes in ReadMesh().
 *
 * @sa vtkDECOFFReader vtkDECPLYReader
 */

#ifndef vtkDECMeshReader_h
#define vtkDECMeshReader_h

#include "DECIOModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class vtkPolyData;

#include <string> // For InputString

class DECIO_EXPORT vtkDECMeshReader : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkDECMeshReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Name of the file to read. Default nullptr.
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

  ///@{
  /// Parse InputString instead of the file. Default off.
  vtkSetMacro(ReadFromInputString, bool);
  vtkGetMacro(ReadFromInputString, bool);
  vtkBooleanMacro(ReadFromInputString, bool);
  ///@}

  ///@{
  /// The bytes parsed when ReadFromInputString is on (binary data included). Default "".
  void SetInputString(const std::string& input);
  std::string GetInputString() const { return this->InputString; }
  ///@}

protected:
  vtkDECMeshReader();
  ~vtkDECMeshReader() override;

  /// The common start (output, piece, bytes), ReadMesh(), and errors for whatever it throws.
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /**
   * Parse `bytes` into the (initialized) `output`. Messages start with
   * `source` ("OFF file 'x.off'" or "OFF input string"). The output is
   * emptied after a Failed or Aborted read (the error already reported).
   */
  enum class ReadStatus
  {
    Failed,
    Done,
    Aborted
  };
  virtual ReadStatus ReadMesh(
    const std::string& bytes, const std::string& source, vtkPolyData* output) = 0;

  /// The format's name in messages ("OFF", "PLY").
  virtual const char* GetFormatName() const = 0;

  /// Frees the loaded file (the `bytes` of ReadMesh) once parsed, before the output is built.
  void ReleaseBytes();

  /// Progress of the parse (fraction in [0, 1] of 90 %); false when the user aborted.
  bool ParseProgress(double fraction);

  /// Up to `count` first bytes of a regular file ("" when it cannot be read); for CanReadFile.
  static std::string ReadFileHead(const char* fileName, std::size_t count);

  char* FileName = nullptr;
  bool ReadFromInputString = false;
  std::string InputString;

private:
  /**
   * The bytes to parse: InputString, or the file read whole into FileBytes.
   * False with `error` (no FileName, not a regular file, unreadable).
   */
  bool LoadBytes(const std::string*& bytes, std::string& error);

  std::string FileBytes; // the file while it is parsed

  vtkDECMeshReader(const vtkDECMeshReader&) = delete;
  void operator=(const vtkDECMeshReader&) = delete;
};

#endif
