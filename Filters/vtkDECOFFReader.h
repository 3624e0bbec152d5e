// SPDX-License-Identifier: BSD-3-Clause
// Placeholder: being implemented (issue 3).
#ifndef vtkDECOFFReader_h
#define vtkDECOFFReader_h
#include "DECFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"
class DECFILTERS_EXPORT vtkDECOFFReader : public vtkPolyDataAlgorithm
{
public:
  static vtkDECOFFReader* New();
  vtkTypeMacro(vtkDECOFFReader, vtkPolyDataAlgorithm);

protected:
  vtkDECOFFReader() = default;
  ~vtkDECOFFReader() override = default;
};
#endif
