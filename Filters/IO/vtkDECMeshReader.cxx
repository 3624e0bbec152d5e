// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECMeshReader.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkPolyData.h"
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
int vtkDECMeshReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!output)
  {
    vtkErrorMacro("the output must be vtkPolyData");
    return 0;
  }
  output->Initialize();
  if (outInfo && outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) &&
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) > 0)
  {
    return 1; // the whole mesh goes to piece 0
  }
  const std::string source = std::string(this->GetFormatName()) +
    (this->ReadFromInputString ? std::string(" input string")
                               : std::string(" file '") + (this->FileName ? this->FileName : "") + "'");
  ReadStatus status = ReadStatus::Failed;
  try
  {
    std::string error;
    const std::string* bytes = nullptr;
    if (!this->LoadBytes(bytes, error))
    {
      vtkErrorMacro(<< source << ": " << error);
    }
    else
    {
      status = this->ReadMesh(*bytes, source, output);
    }
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro(<< source << ": out of memory");
    status = ReadStatus::Failed;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< source << ": " << e.what());
    status = ReadStatus::Failed;
  }
  this->ReleaseBytes();
  if (status == ReadStatus::Failed)
  {
    output->Initialize();
    return 0;
  }
  if (status == ReadStatus::Aborted)
  {
    output->Initialize();
    vtkWarningMacro("reading aborted: the output is empty");
    return 1;
  }
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
bool vtkDECMeshReader::ParseProgress(double fraction)
{
  this->UpdateProgress(0.9 * fraction);
  return !this->CheckAbort();
}

//------------------------------------------------------------------------------
void vtkDECMeshReader::ReleaseBytes()
{
  this->FileBytes = std::string();
}

//------------------------------------------------------------------------------
bool vtkDECMeshReader::LoadBytes(const std::string*& bytes, std::string& error)
{
  std::string& storage = this->FileBytes;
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
