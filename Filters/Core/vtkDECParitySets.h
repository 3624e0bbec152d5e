// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDECParitySets
 * @brief   union-find with a parity bit per element (private to DEC::Filters)
 *
 * Used for connected components (parity unused) and orientability (parity =
 * "flipped relative to the root").
 */

#ifndef vtkDECParitySets_h
#define vtkDECParitySets_h

#include "vtkDECParallel.h" // For LargeVector
#include "vtkType.h"

#include <algorithm>
#include <numeric>
#include <utility>
#include <vector>

/**
 * Union-find whose elements carry a parity bit relative to their root.
 * Union(a, b, p) records parity(a) xor parity(b) = p; a set that receives a
 * contradicting relation is marked odd. Union by size with path compression:
 * near-linear.
 */
class vtkDECParitySets
{
public:
  explicit vtkDECParitySets(vtkIdType n)
    : Parent(n)
    , Size(n, 1)
    , Parity(n, 0)
    , Odd(n, 0)
  {
    std::iota(this->Parent.begin(), this->Parent.end(), 0);
  }

  /// Root of x; `parity` is x's parity relative to it.
  vtkIdType Find(vtkIdType x, int& parity)
  {
    vtkIdType root = x;
    int p = 0;
    while (this->Parent[root] != root)
    {
      p ^= this->Parity[root];
      root = this->Parent[root];
    }
    // Point the whole path at the root, each node with its parity to it.
    vtkIdType y = x;
    int py = p;
    while (y != root)
    {
      const vtkIdType next = this->Parent[y];
      const int pnext = py ^ this->Parity[y];
      this->Parent[y] = root;
      this->Parity[y] = static_cast<unsigned char>(py);
      y = next;
      py = pnext;
    }
    parity = p;
    return root;
  }

  vtkIdType Find(vtkIdType x)
  {
    int parity;
    return this->Find(x, parity);
  }

  /// 1: two sets were merged; 0: already together, consistent; -1: contradiction.
  int Union(vtkIdType a, vtkIdType b, int p)
  {
    int pa, pb;
    vtkIdType ra = this->Find(a, pa);
    vtkIdType rb = this->Find(b, pb);
    if (ra == rb)
    {
      if ((pa ^ pb) == p)
      {
        return 0;
      }
      this->Odd[ra] = 1;
      return -1;
    }
    if (this->Size[ra] < this->Size[rb])
    {
      std::swap(ra, rb);
    }
    this->Parent[rb] = ra;
    this->Parity[rb] = static_cast<unsigned char>(pa ^ pb ^ p);
    this->Size[ra] += this->Size[rb];
    this->Odd[ra] = static_cast<unsigned char>(this->Odd[ra] | this->Odd[rb]);
    return 1;
  }

  bool IsOdd(vtkIdType x) { return this->Odd[this->Find(x)] != 0; }

private:
  vtkDECParallel::LargeVector<vtkIdType> Parent, Size;
  vtkDECParallel::LargeVector<unsigned char> Parity, Odd;
};

#endif
// VTK-HeaderTest-Exclude: vtkDECParitySets.h
