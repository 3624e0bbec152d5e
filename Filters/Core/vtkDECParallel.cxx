// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECParallel.h"

#ifdef VTKDEC_HAS_OPENMP
#include <omp.h>
#endif

int vtkDECParallel::NumberOfThreads()
{
#ifdef VTKDEC_HAS_OPENMP
  return std::max(1, omp_get_max_threads());
#else
  return 1;
#endif
}
