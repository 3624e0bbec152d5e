// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkDECParallel.h
 * @brief  the one parallel-for of DEC::Core's hot loops (OpenMP when built with it)
 *
 * Debian's VTK is built with the Sequential vtkSMPTools backend, so vtkSMPTools::For runs on
 * one thread there. The loops over vertices, edges and triangles that fill the complex's tables
 * and geometry go through vtkDECParallel::For instead: OpenMP threads when the module was
 * compiled with OpenMP (VTKDEC_HAS_OPENMP), a plain loop otherwise. OMP_NUM_THREADS sets the
 * number of threads (one per core by default; set it to 1 under MPI with one rank per core).
 *
 * Each call hands disjoint ranges [begin, end) to `functor`, which must only write to slots
 * of its own range (no reductions): results are the same, bit for bit, on any number of threads.
 *
 * SingleThreadedBlas: while one is alive, OpenBLAS (when it is the process's BLAS) runs its
 * calls on the calling thread. Two sparse factorizations on two threads (the geodesic solver's
 * heat and Poisson systems) then really run at once; with OpenBLAS's own thread pool they
 * queue for it (measured on the 327k-triangle sphere, 2 cores: 2.4 s for the pair instead of
 * 0.85 s). CHOLMOD's supernodes on a surface are small, so a lone factorization loses nothing
 * (1.26 s against 1.33 s). The previous thread count is restored when the last one ends.
 */

#ifndef vtkDECParallel_h
#define vtkDECParallel_h

#include "DECCoreModule.h" // For export macro
#include "vtkType.h"

#include <algorithm>

namespace vtkDECParallel
{
/// Ranges smaller than this run on the calling thread (a thread team costs a few microseconds).
constexpr vtkIdType SerialBelow = 16384;

/// Number of threads For() may use (1 without OpenMP).
DECCORE_EXPORT int NumberOfThreads();

class DECCORE_EXPORT SingleThreadedBlas
{
public:
  SingleThreadedBlas();
  ~SingleThreadedBlas();
  SingleThreadedBlas(const SingleThreadedBlas&) = delete;
  SingleThreadedBlas& operator=(const SingleThreadedBlas&) = delete;
};

template <typename Functor>
void For(vtkIdType begin, vtkIdType end, Functor&& functor)
{
  const vtkIdType size = end - begin;
  if (size <= 0)
  {
    return;
  }
#ifdef VTKDEC_HAS_OPENMP
  const int threads = NumberOfThreads();
  if (size >= SerialBelow && threads > 1)
  {
    // A few chunks per thread: static, contiguous, cache friendly.
    const vtkIdType chunks = 4 * static_cast<vtkIdType>(threads);
    const vtkIdType step = (size + chunks - 1) / chunks;
#pragma omp parallel for schedule(static) num_threads(threads)
    for (vtkIdType c = 0; c < chunks; ++c)
    {
      const vtkIdType b = begin + c * step;
      const vtkIdType e = std::min(end, b + step);
      if (b < e)
      {
        functor(b, e);
      }
    }
    return;
  }
#endif
  functor(begin, end);
}
}

#endif
// VTK-HeaderTest-Exclude: vtkDECParallel.h
