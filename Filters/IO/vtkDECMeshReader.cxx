// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECMeshReader.h"

#include "vtkInformation.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <system_error>

//------------------------------------------------------------------------------
vtkDECMeshReader::vtkDECMeshReader()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkDECMeshReader::~vtkDECMeshReader()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
void vtkDECMeshReader::SetInputString(const std::string& input)
{
  if (this->InputString != input)
  {
    this->InputString = input;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
bool vtkDECMeshReader::IsOtherPiece(vtkInformation* outInfo)
{
  return outInfo && outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) &&
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) > 0;
}

//------------------------------------------------------------------------------
bool vtkDECMeshReader::LoadBytes(std::string& storage, const std::string*& bytes, std::string& error)
{
  if (this->ReadFromInputString)
  {
    bytes = &this->InputString;
    return true;
  }
  if (!this->FileName || !*this->FileName)
  {
    error = "no FileName is set";
    return false;
  }
  const char* fileName = this->FileName;
  std::error_code status;
  if (!std::filesystem::is_regular_file(fileName, status))
  {
    error = std::filesystem::exists(fileName, status) ? "not a regular file"
                                                       : "cannot open the file (it does not exist)";
    return false;
  }
  const std::uintmax_t size = std::filesystem::file_size(fileName, status);
  if (status || size > storage.max_size())
  {
    error = "cannot determine the size of the file, or it is too large";
    return false;
  }
  std::ifstream file(fileName, std::ios::in | std::ios::binary);
  if (!file)
  {
    error = "cannot open the file";
    return false;
  }
  storage.resize(static_cast<std::size_t>(size));
  if (size > 0 && !file.read(&storage[0], static_cast<std::streamsize>(size)))
  {
    error = "cannot read the file";
    return false;
  }
  bytes = &storage;
  return true;
}

//------------------------------------------------------------------------------
std::string vtkDECMeshReader::ReadFileHead(const char* fileName, std::size_t count)
{
  std::error_code status;
  if (!fileName || !*fileName || !std::filesystem::is_regular_file(fileName, status))
  {
    return std::string();
  }
  std::ifstream file(fileName, std::ios::in | std::ios::binary);
  if (!file)
  {
    return std::string();
  }
  std::string head(count, '\0');
  file.read(&head[0], static_cast<std::streamsize>(count));
  head.resize(static_cast<std::size_t>(std::max<std::streamsize>(file.gcount(), 0)));
  return head;
}

//------------------------------------------------------------------------------
void vtkDECMeshReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "ReadFromInputString: " << this->ReadFromInputString << "\n";
  os << indent << "InputString: " << this->InputString.size() << " bytes\n";
}
