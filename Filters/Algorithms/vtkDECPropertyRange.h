// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkDECPropertyRange.h
 * @brief  private: setters that clamp a property to its range and say so
 *
 * vtkSetClampMacro clamps without a word, so Time -1 silently became 0 and
 * QuadraturePoints 100 became 6. The DEC filters declare such setters as plain
 * `virtual void SetX(type)` in their public headers (the wrappers see an
 * ordinary setter) and define them in the .cxx with this macro: a value outside
 * [lo, hi] is clamped with a warning that names the property, the value and
 * the range; NaN is refused with a warning and the property keeps its value.
 *
 * Option codes (vtkDECOptions.h) are not contiguous (Mass accepts
 * Barycentric 0, Circumcentric 1 and Mixed 3, not Incentric 2), so clamping
 * would turn a code into another meaning. vtkDECSetEnumPropertyMacro accepts
 * exactly the listed codes; any other value is refused with a warning that
 * names the property, the value and the accepted codes, and the property
 * keeps its value. vtkDECSetEnumPropertyFromListMacro takes the accepted codes as an
 * expression evaluated at each call, for a base class whose subclasses accept different
 * codes (the volume filters' DualType and Mass).
 */

#ifndef vtkDECPropertyRange_h
#define vtkDECPropertyRange_h

#include "vtkDECOptions.h" // For GetGeometryName
#include "vtkSetGet.h"

#include <string>           // For the warning text

#include <vector>           // For the accepted codes

#define vtkDECSetClampedPropertyMacro(cls, name, type, lo, hi)                                    \
  void cls::Set##name(type value)                                                                  \
  {                                                                                                \
    if (!(value == value))                                                                         \
    {                                                                                              \
      vtkWarningMacro(<< #name " cannot be NaN; it stays " << this->name);                         \
      return;                                                                                      \
    }                                                                                              \
    type clamped = value;                                                                          \
    if (value < static_cast<type>(lo) || value > static_cast<type>(hi))                            \
    {                                                                                              \
      clamped = value < static_cast<type>(lo) ? static_cast<type>(lo) : static_cast<type>(hi);     \
      vtkWarningMacro(<< #name " " << value << " is outside its range [" << static_cast<type>(lo)  \
                      << ", " << static_cast<type>(hi) << "]; using " << clamped);                 \
    }                                                                                              \
    if (this->name != clamped)                                                                     \
    {                                                                                              \
      this->name = clamped;                                                                        \
      this->Modified();                                                                            \
    }                                                                                              \
  }

// Set##name accepts exactly the vtkDECOptions::Geometries codes listed after `name`.
#define vtkDECSetEnumPropertyMacro(cls, name, ...)                                                 \
  vtkDECSetEnumPropertyFromListMacro(cls, name, (std::vector<int>{ __VA_ARGS__ }))

// The same, with the accepted codes an expression (a std::vector<int>) evaluated at each call:
// for a base class whose subclasses accept different codes.
#define vtkDECSetEnumPropertyFromListMacro(cls, name, acceptedCodes)                               \
  void cls::Set##name(int value)                                                                   \
  {                                                                                                \
    const std::vector<int> accepted = acceptedCodes;                                               \
    bool known = false;                                                                            \
    for (const int code : accepted)                                                                \
    {                                                                                              \
      known = known || code == value;                                                              \
    }                                                                                              \
    if (!known)                                                                                    \
    {                                                                                              \
      std::string codes;                                                                           \
      for (const int code : accepted)                                                              \
      {                                                                                            \
        codes += (codes.empty() ? "" : ", ") + std::to_string(code) + " (" +                       \
          vtkDECOptions::GetGeometryName(code) + ")";                                              \
      }                                                                                            \
      vtkWarningMacro(<< #name " " << value << " is not one of its codes " << codes                 \
                      << "; it stays " << this->name);                                             \
      return;                                                                                      \
    }                                                                                              \
    if (this->name != value)                                                                       \
    {                                                                                              \
      this->name = value;                                                                          \
      this->Modified();                                                                            \
    }                                                                                              \
  }

#endif
// VTK-HeaderTest-Exclude: vtkDECPropertyRange.h
