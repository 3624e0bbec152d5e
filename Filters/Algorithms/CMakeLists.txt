# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkDECAlgorithm
  vtkDECLaplaceAlgorithm
  vtkDECDualAlgorithm
  vtkDECDualMesh
  vtkDECExteriorDerivative
  vtkDECHodgeStar
  vtkDECLaplacian
  vtkDECHeatSolve
  vtkDECAngleDefect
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

# DEC::Filters: the VTK pipeline algorithms over DEC::Core.
# Eigen stays in these private headers: wrapped headers never see templates.
set(private_headers
  vtkDECDistributedGeodesic.h
  vtkDECDistributedHodge.h
  vtkDECDistributedSolver.h
  vtkDECFilterUtilities.h
  vtkDECPartition.h
  vtkDECPropertyRange.h
  vtkDECSelectedPoints.h
  vtkDECVectorFieldsPrivate.h)
set(private_sources
  vtkDECDistributedGeodesic.cxx
  vtkDECDistributedHodge.cxx
  vtkDECDistributedSolver.cxx
  vtkDECFilterUtilities.cxx
  vtkDECPartition.cxx
  vtkDECSelectedPoints.cxx
  vtkDECVectorFieldsPrivate.cxx)

vtk_module_add_module(DEC::Filters
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(DEC::Filters PRIVATE Eigen3::Eigen)

# PETSc for the global solves of distributed runs (vtkDECDistributedSolver). Without it
# (or without VTK's MPI module) those solves are gathered to one rank, with a warning.
if (VTKDEC_USE_PETSC)
  find_package(PkgConfig QUIET)
  if (PkgConfig_FOUND)
    pkg_check_modules(VTKDEC_PETSC QUIET IMPORTED_TARGET PETSc)
  endif ()
  if (VTKDEC_PETSC_FOUND AND TARGET VTK::ParallelMPI)
    message(STATUS "vtkDEC: PETSc ${VTKDEC_PETSC_VERSION} for the distributed global solves")
    vtk_module_link(DEC::Filters PRIVATE PkgConfig::VTKDEC_PETSC VTK::ParallelMPI)
    vtk_module_definitions(DEC::Filters PRIVATE VTKDEC_HAS_PETSC=1)
  else ()
    message(STATUS "vtkDEC: PETSc (pkg-config PETSc) or VTK::ParallelMPI not found: "
      "distributed runs gather their global solves to one rank")
  endif ()
endif ()
