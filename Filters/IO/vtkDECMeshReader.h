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
 * other pieces are empty. Subclasses parse in RequestData.
 *
 * @sa vtkDECOFFReader vtkDECPLYReader
 */

#ifndef vtkDECMeshReader_h
#define vtkDECMeshReader_h

#include "DECIOModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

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

  /// True when the request is for a piece other than 0 (which stays empty).
  static bool IsOtherPiece(vtkInformation* outInfo);

  /**
   * The bytes to parse: InputString, or the file read whole into `storage`.
   * False with `error` (no FileName, not a regular file, unreadable).
   */
  bool LoadBytes(std::string& storage, const std::string*& bytes, std::string& error);

  /// Up to `count` first bytes of a regular file ("" when it cannot be read); for CanReadFile.
  static std::string ReadFileHead(const char* fileName, std::size_t count);

  char* FileName = nullptr;
  bool ReadFromInputString = false;
  std::string InputString;

private:
  vtkDECMeshReader(const vtkDECMeshReader&) = delete;
  void operator=(const vtkDECMeshReader&) = delete;
};

#endif
