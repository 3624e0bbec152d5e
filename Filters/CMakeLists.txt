# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkDECComplex
  vtkDECDualMesh
  vtkDECExteriorDerivative
  vtkDECHodgeStar
  vtkDECLaplacian
  vtkDECHeatSolve
  vtkDECAngleDefect
  vtkDECOFFReader
  vtkDECPLYReader
  vtkDECPrepareMesh
  vtkDECTopology
  vtkDECEdgeMesh
  vtkDECDeRham
  vtkDECSharp
  vtkDECFlat
  vtkDECGradient
  vtkDECDivergence
  vtkDECCurl
  vtkDECPoissonSolve
  vtkDECHodgeDecomposition
  vtkDECCurvature
  vtkDECGeodesicDistance)

# Eigen stays in these private headers: wrapped headers never see templates.
set(private_headers
  vtkDECComplexPrivate.h
  vtkDECFilterUtilities.h
  vtkDECIntrinsicDelaunay.h
  vtkDECLinearSolver.h
  vtkDECParitySets.h
  vtkDECPropertyRange.h
  vtkDECVectorFieldsPrivate.h)
set(private_sources
  vtkDECFilterUtilities.cxx
  vtkDECIntrinsicDelaunay.cxx
  vtkDECLinearSolver.cxx
  vtkDECVectorFieldsPrivate.cxx)

vtk_module_add_module(DEC::Filters
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(DEC::Filters PRIVATE Eigen3::Eigen)

if (VTKDEC_USE_CHOLMOD)
  find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
  find_library(CHOLMOD_LIBRARY cholmod)
  if (CHOLMOD_INCLUDE_DIR AND CHOLMOD_LIBRARY)
    message(STATUS "vtkDEC: using CHOLMOD from ${CHOLMOD_LIBRARY}")
    vtk_module_include(DEC::Filters PRIVATE "${CHOLMOD_INCLUDE_DIR}")
    vtk_module_link(DEC::Filters PRIVATE "${CHOLMOD_LIBRARY}")
    vtk_module_definitions(DEC::Filters PRIVATE VTKDEC_HAS_CHOLMOD=1)
  else ()
    message(STATUS "vtkDEC: CHOLMOD not found, using Eigen's SimplicialLDLT")
  endif ()
endif ()
