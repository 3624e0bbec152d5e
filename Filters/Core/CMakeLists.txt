# SPDX-License-Identifier: BSD-3-Clause
# DEC::Core: the complex and the solvers. No pipeline code (no vtkAlgorithm).
set(classes
  vtkDECComplex
  vtkDECOptions)

# Eigen stays in these private headers: wrapped headers never see templates.
# They are used by DEC::Filters in the build tree (they are not installed).
set(private_headers
  vtkDECBettiNumbers.h
  vtkDECComplexPrivate.h
  vtkDECFactorizationCache.h
  vtkDECGeodesicSolver.h
  vtkDECHeatSolver.h
  vtkDECHodgeSolver.h
  vtkDECIntrinsicTriangulation.h
  vtkDECLaplaceSystem.h
  vtkDECLinearSolver.h
  vtkDECParallel.h
  vtkDECParitySets.h
  vtkDECPoissonSolver.h)
set(private_sources
  vtkDECBettiNumbers.cxx
  vtkDECComplexVolume.cxx
  vtkDECFactorizationCache.cxx
  vtkDECGeodesicSolver.cxx
  vtkDECHeatSolver.cxx
  vtkDECHodgeSolver.cxx
  vtkDECIntrinsicTriangulation.cxx
  vtkDECLaplaceSystem.cxx
  vtkDECLinearSolver.cxx
  vtkDECParallel.cxx
  vtkDECPoissonSolver.cxx)

vtk_module_add_module(DEC::Core
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(DEC::Core PRIVATE Eigen3::Eigen ${CMAKE_DL_LIBS})

# Threads for the hot loops (vtkDECParallel.h): Debian's VTK has only the Sequential SMP backend.
if (VTKDEC_USE_OPENMP)
  find_package(OpenMP COMPONENTS CXX)
  if (OpenMP_CXX_FOUND)
    message(STATUS "vtkDEC: OpenMP ${OpenMP_CXX_VERSION} for the parallel loops")
    vtk_module_link(DEC::Core PUBLIC OpenMP::OpenMP_CXX)
    vtk_module_definitions(DEC::Core PUBLIC VTKDEC_HAS_OPENMP=1)
  else ()
    message(STATUS "vtkDEC: OpenMP not found, the loops run on one thread")
  endif ()
endif ()

if (VTKDEC_USE_CHOLMOD)
  find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
  find_library(CHOLMOD_LIBRARY cholmod)
  if (CHOLMOD_INCLUDE_DIR AND CHOLMOD_LIBRARY)
    message(STATUS "vtkDEC: using CHOLMOD from ${CHOLMOD_LIBRARY}")
    vtk_module_include(DEC::Core PRIVATE "${CHOLMOD_INCLUDE_DIR}")
    vtk_module_link(DEC::Core PRIVATE "${CHOLMOD_LIBRARY}")
    vtk_module_definitions(DEC::Core PRIVATE VTKDEC_HAS_CHOLMOD=1)
  else ()
    message(STATUS "vtkDEC: CHOLMOD not found, using Eigen's SimplicialLDLT")
  endif ()
endif ()
