// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECParallel.h"

#ifdef VTKDEC_HAS_OPENMP
#include <omp.h>
#endif

#include <dlfcn.h>
#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>

#include <mutex>
#include <new>

namespace
{
// OpenBLAS's thread count, found at run time: the module links the generic libblas.so.3,
// which may be OpenBLAS, the reference BLAS or another alternative.
using GetThreads = int (*)();
using SetThreads = void (*)(int);
std::mutex BlasMutex;
int BlasUsers = 0;
int BlasThreadsBefore = 0;

GetThreads FindGet()
{
  return reinterpret_cast<GetThreads>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
}
SetThreads FindSet()
{
  return reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
}
}

vtkDECParallel::SingleThreadedBlas::SingleThreadedBlas()
{
  std::lock_guard<std::mutex> lock(BlasMutex);
  if (BlasUsers++ == 0)
  {
    const GetThreads get = FindGet();
    const SetThreads set = FindSet();
    BlasThreadsBefore = get && set ? get() : 0;
    if (BlasThreadsBefore > 1)
    {
      set(1);
    }
  }
}

vtkDECParallel::SingleThreadedBlas::~SingleThreadedBlas()
{
  std::lock_guard<std::mutex> lock(BlasMutex);
  if (--BlasUsers == 0 && BlasThreadsBefore > 1)
  {
    if (const SetThreads set = FindSet())
    {
      set(BlasThreadsBefore);
    }
  }
}

void* vtkDECParallel::AllocateLarge(std::size_t bytes)
{
  constexpr std::size_t huge = std::size_t(2) << 20;
  void* data = nullptr;
  if (bytes >= huge)
  {
    // Only the whole huge pages the block covers are advised: its last partial one stays in
    // 4 KiB pages, so no block takes more memory than it asked for.
    const std::size_t rounded = (bytes + huge - 1) & ~(huge - 1);
    data = std::aligned_alloc(huge, rounded);
    vtkDECParallel::AdviseHugePages(data, bytes);
  }
  else
  {
    data = std::malloc(bytes > 0 ? bytes : 1);
  }
  if (!data)
  {
    throw std::bad_alloc();
  }
  return data;
}

void vtkDECParallel::FreeLarge(void* data) noexcept
{
  std::free(data);
}

int vtkDECParallel::NumberOfThreads()
{
#ifdef VTKDEC_HAS_OPENMP
  return std::max(1, omp_get_max_threads());
#else
  return 1;
#endif
}

void vtkDECParallel::AdviseHugePages(void* data, std::size_t bytes)
{
#ifdef MADV_HUGEPAGE
  constexpr std::uintptr_t huge = std::uintptr_t(2) << 20;
  if (!data || bytes < huge)
  {
    return;
  }
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(data) + huge - 1) & ~(huge - 1);
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(huge - 1);
  if (end > begin)
  {
    // Advice only: a kernel without THP (or with it off) refuses it and the memory stays as it is.
    madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  }
#else
  (void)data;
  (void)bytes;
#endif
}
