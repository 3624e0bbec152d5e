// SPDX-License-Identifier: BSD-3-Clause
// vtkDECParallel: For and ForParts cover their range exactly once; CountingSort is the stable
// sort by key (checked against std::stable_sort) below and above the serial threshold;
// ReserveLarge keeps what the vector held; AdviseHugePages takes any pointer and size.
#include "vtkDECParallel.h"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <vector>

namespace
{
int failures = 0;
void Check(bool ok, const char* what)
{
  if (!ok)
  {
    std::printf("FAILED: %s\n", what);
    ++failures;
  }
}

void CheckCountingSort(vtkIdType n, vtkIdType buckets)
{
  std::vector<vtkIdType> key(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    key[i] = (i * 7919 + i / 3) % buckets; // many items per bucket, in scattered order
  }
  std::vector<vtkIdType> order(n), start;
  vtkDECParallel::CountingSort(
    n, buckets, [&key](vtkIdType i) { return key[i]; }, start,
    [&order](vtkIdType i, vtkIdType slot) { order[slot] = i; });
  std::vector<vtkIdType> expected(n);
  std::iota(expected.begin(), expected.end(), 0);
  std::stable_sort(expected.begin(), expected.end(),
    [&key](vtkIdType a, vtkIdType b) { return key[a] < key[b]; });
  Check(order == expected, "CountingSort is the stable sort by key");
  bool bounds = start.size() == static_cast<std::size_t>(buckets + 1) && start[0] == 0 &&
    start[buckets] == n;
  for (vtkIdType b = 0; bounds && b < buckets; ++b)
  {
    for (vtkIdType s = start[b]; s < start[b + 1]; ++s)
    {
      bounds = bounds && key[order[s]] == b;
    }
  }
  Check(bounds, "CountingSort's start brackets each bucket");
}
}

int main()
{
  for (const vtkIdType n : { vtkIdType(0), vtkIdType(5), vtkDECParallel::SerialBelow + 17,
         4 * vtkDECParallel::SerialBelow })
  {
    std::vector<int> seen(static_cast<std::size_t>(n), 0);
    vtkDECParallel::For(0, n, [&seen](vtkIdType b, vtkIdType e) {
      for (vtkIdType i = b; i < e; ++i)
      {
        ++seen[i];
      }
    });
    Check(std::all_of(seen.begin(), seen.end(), [](int c) { return c == 1; }),
      "For visits every index once");
    const int parts = 3;
    std::vector<vtkIdType> first(parts, -1), last(parts, -1);
    std::fill(seen.begin(), seen.end(), 0);
    vtkDECParallel::ForParts(n, parts, [&](int part, vtkIdType b, vtkIdType e) {
      first[part] = b;
      last[part] = e;
      for (vtkIdType i = b; i < e; ++i)
      {
        ++seen[i];
      }
    });
    Check(std::all_of(seen.begin(), seen.end(), [](int c) { return c == 1; }),
      "ForParts visits every index once");
    Check(first[0] == 0 && last[parts - 1] == n && last[0] == first[1] && last[1] == first[2],
      "ForParts gives contiguous parts in order");
    CheckCountingSort(n, 1 + n / 7);
  }
  std::vector<double> values = { 1.0, 2.0, 3.0 };
  vtkDECParallel::ReserveLarge(values, std::size_t(1) << 20); // 8 MiB: advised
  Check(values.size() == 3 && values[0] == 1.0 && values[2] == 3.0 &&
      values.capacity() >= (std::size_t(1) << 20),
    "ReserveLarge keeps the contents and reserves");
  values.resize(std::size_t(1) << 20, 4.0);
  Check(values.back() == 4.0 && values[1] == 2.0, "advised storage is ordinary memory");
  vtkDECParallel::AdviseHugePages(nullptr, 0);
  vtkDECParallel::AdviseHugePages(values.data(), 16); // too small: nothing to do
  std::printf("%d failed\n", failures);
  return failures == 0 ? 0 : 1;
}
