// SPDX-License-Identifier: BSD-3-Clause
/*
 * libFuzzer target for vtkDECOFFReader (and vtkDECComplex::Build on what it
 * reads): the contract checks of FuzzDECReaderChecks.h.
 *
 * Build: see Testing/Fuzz/CMakeLists.txt (VTKDEC_BUILD_FUZZERS=ON, clang).
 * Run:   FuzzDECOFFReader -max_total_time=60 corpus-work Testing/Fuzz/corpus/off
 */
#include "FuzzDECReaderChecks.h"
#include "vtkDECOFFReader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  vtkNew<vtkDECOFFReader> reader;
  return FuzzDECReader(reader, data, size);
}
