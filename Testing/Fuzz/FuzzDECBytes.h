// SPDX-License-Identifier: BSD-3-Clause
/*
 * What the filter fuzz targets (FuzzDECFilters, FuzzDECVolumeFilters) share: the fuzz input
 * read byte by byte, and a coordinate made of one byte, with NaN, Inf, huge and tiny values
 * among the ordinary ones.
 */
#ifndef FuzzDECBytes_h
#define FuzzDECBytes_h

#include <cstddef>
#include <cstdint>
#include <limits>

/// Reads bytes from the fuzz input, 0 once it is exhausted.
struct FuzzDECBytes
{
  const std::uint8_t* Data;
  std::size_t Size;
  std::size_t Position = 0;
  std::uint8_t Next() { return this->Position < this->Size ? this->Data[this->Position++] : 0; }
};

/// A coordinate from one byte: NaN, Inf, 1e300, 1e-300, or (b - 126) * scale.
inline double FuzzDECCoordinate(FuzzDECBytes& bytes, double scale)
{
  const std::uint8_t b = bytes.Next();
  switch (b)
  {
    case 255:
      return std::numeric_limits<double>::quiet_NaN();
    case 254:
      return std::numeric_limits<double>::infinity();
    case 253:
      return 1e300;
    case 252:
      return 1e-300;
    default:
      return (static_cast<int>(b) - 126) * scale;
  }
}

#endif
