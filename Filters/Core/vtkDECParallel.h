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
 * AdviseHugePages / ReserveLarge: the complex, its operators and the filters' outputs are tens
 * of megabytes written once, and a 4 KiB page fault costs more than the work on that page (at
 * 327k triangles, 22k faults took 40-75 ms of the angle defect's 230 ms). Buffers of 4 MiB
 * or more are marked for transparent huge pages before their first write, as numpy does for
 * its arrays: where the kernel offers them (Debian's default THP mode is "madvise"), one
 * fault maps 2 MiB. Where it does not, nothing changes.
 *
 * HugePageAllocator / LargeVector / NewLargeBuffer: scratch tables (a counting sort's
 * histograms, a union-find's parents) allocated 2 MiB-aligned and advised as a whole.
 *
 * Prefetch: the loops over triangles and edges read points, lengths and cotangents in an
 * order that is random in memory; asking for them a few iterations ahead hides the misses.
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
#include <cstddef>
#include <memory>
#include <type_traits>
#include <vector>

namespace vtkDECParallel
{
/// Ranges smaller than this run on the calling thread (a thread team costs a few microseconds).
constexpr vtkIdType SerialBelow = 16384;

/**
 * Ask for the cache line holding `address` ahead of its use, in loops whose reads jump around
 * memory (a triangle's points, an edge's triangles): the misses then overlap instead of
 * queueing behind the arithmetic. Changes no result; nothing where the compiler has no such
 * hint. PrefetchDistance is how many iterations ahead the loops ask (measured on the corner
 * angles at 1.31M triangles: 4 to 48 iterations ahead all within 10 % of each other, and
 * about twice as fast as no prefetch).
 */
constexpr vtkIdType PrefetchDistance = 12;
inline void Prefetch(const void* address)
{
#if defined(__GNUC__) || defined(__clang__)
  __builtin_prefetch(address);
#else
  (void)address;
#endif
}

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

/**
 * Mark the 2 MiB-aligned part of [data, data + bytes) for transparent huge pages; meant for
 * memory not yet written (a fresh allocation). Does nothing below 2 MiB or where the kernel
 * has no such advice.
 */
DECCORE_EXPORT void AdviseHugePages(void* data, std::size_t bytes);

/// vector.reserve(n), with the new storage advised for huge pages before anything writes it.
template <typename T, typename Allocator>
void ReserveLarge(std::vector<T, Allocator>& vector, std::size_t n)
{
  if (n > vector.capacity())
  {
    std::vector<T, Allocator> fresh;
    fresh.reserve(n);
    AdviseHugePages(fresh.data(), n * sizeof(T));
    fresh.insert(fresh.end(), vector.begin(), vector.end());
    vector.swap(fresh);
  }
}

/**
 * A std::allocator for large tables: a block of 2 MiB or more is 2 MiB-aligned and the whole
 * huge pages it covers are advised (ReserveLarge can only advise the aligned middle of what
 * malloc returns); smaller blocks come from malloc. Fresh pages on this path cost a tenth of
 * 4 KiB faults (64 MiB first touched: 7 ms against 55 ms, measured on the bench machine).
 */
DECCORE_EXPORT void* AllocateLarge(std::size_t bytes);
DECCORE_EXPORT void FreeLarge(void* data) noexcept;
template <typename T>
struct HugePageAllocator
{
  using value_type = T;
  HugePageAllocator() = default;
  template <typename U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept
  {
  }
  T* allocate(std::size_t n) { return static_cast<T*>(AllocateLarge(n * sizeof(T))); }
  void deallocate(T* data, std::size_t) noexcept { FreeLarge(data); }
  template <typename U>
  bool operator==(const HugePageAllocator<U>&) const noexcept
  {
    return true;
  }
  template <typename U>
  bool operator!=(const HugePageAllocator<U>&) const noexcept
  {
    return false;
  }
};
/// A vector of scratch values whose large storage goes on huge pages (HugePageAllocator).
template <typename T>
using LargeVector = std::vector<T, HugePageAllocator<T>>;

/// A LargeVector's allocator already advises its storage: reserving is all that is left.
template <typename T>
void ReserveLarge(LargeVector<T>& vector, std::size_t n)
{
  vector.reserve(n);
}

/// Uninitialised storage for n trivial values (every slot written before it is read), from
/// AllocateLarge.
struct FreeLargeDeleter
{
  void operator()(void* data) const noexcept { FreeLarge(data); }
};
template <typename T>
using LargeBuffer = std::unique_ptr<T[], FreeLargeDeleter>;
template <typename T>
LargeBuffer<T> NewLargeBuffer(std::size_t n)
{
  static_assert(std::is_trivial<T>::value, "a LargeBuffer holds trivial values");
  return LargeBuffer<T>(static_cast<T*>(AllocateLarge(n * sizeof(T))));
}

/**
 * functor(part, begin, end) for `parts` contiguous ranges of [0, n) in order (part 0 first),
 * one per thread when n is large; for work whose parts must be known by number (per-part
 * histograms of a counting sort). Serial, in part order, without OpenMP or for small n.
 */
template <typename Functor>
void ForParts(vtkIdType n, int parts, Functor&& functor)
{
  const vtkIdType step = (n + parts - 1) / std::max(parts, 1);
  auto run = [&](int part) {
    const vtkIdType b = std::min(n, part * step);
    functor(part, b, std::min(n, b + step));
  };
#ifdef VTKDEC_HAS_OPENMP
  if (n >= SerialBelow && parts > 1)
  {
#pragma omp parallel for schedule(static, 1) num_threads(parts)
    for (int part = 0; part < parts; ++part)
    {
      run(part);
    }
    return;
  }
#endif
  for (int part = 0; part < parts; ++part)
  {
    run(part);
  }
}

/**
 * A stable counting sort of items 0..n-1 by key(i) in [0, buckets): fills `start` (size
 * buckets + 1, bucket b is [start[b], start[b + 1])) and calls place(i, slot) once per item,
 * items of one bucket in ascending i. Per-thread histograms keep it stable and parallel.
 */
template <typename Key, typename Start, typename Place>
void CountingSort(vtkIdType n, vtkIdType buckets, Key&& key, Start& start, Place&& place)
{
  const int parts = n >= SerialBelow ? NumberOfThreads() : 1;
  std::vector<LargeVector<vtkIdType>> count(parts);
  ForParts(n, parts, [&](int part, vtkIdType begin, vtkIdType end) {
    LargeVector<vtkIdType>& mine = count[part];
    mine.assign(buckets, 0);
    for (vtkIdType i = begin; i < end; ++i)
    {
      ++mine[key(i)];
    }
  });
  // Part p's items of bucket b follow parts 0..p-1's: count[p][b] becomes p's first slot.
  start.assign(buckets + 1, 0);
  vtkIdType total = 0;
  for (vtkIdType b = 0; b < buckets; ++b)
  {
    start[b] = total;
    for (int part = 0; part < parts; ++part)
    {
      const vtkIdType c = count[part][b];
      count[part][b] = total;
      total += c;
    }
  }
  start[buckets] = total;
  ForParts(n, parts, [&](int part, vtkIdType begin, vtkIdType end) {
    LargeVector<vtkIdType>& cursor = count[part];
    for (vtkIdType i = begin; i < end; ++i)
    {
      place(i, cursor[key(i)]++);
    }
  });
}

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
