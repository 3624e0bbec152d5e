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
  vtkDECGeodesicDistance
  vtkDECVolumeAlgorithm
  vtkDECVolumeDualAlgorithm
  vtkDECVolumeLaplaceAlgorithm)

# The volume filters (grids of tetrahedra); while they are being written, a class is built
# once its source exists.
set(volume_classes
  vtkDECVolumeDualMesh
  vtkDECVolumeExteriorDerivative
  vtkDECVolumeHodgeStar
  vtkDECVolumeLaplacian
  vtkDECVolumeHeatSolve
  vtkDECVolumePoissonSolve
  vtkDECVolumeDeRham
  vtkDECVolumeSharp
  vtkDECVolumeFlat
  vtkDECVolumeHodgeDecomposition
  vtkDECVolumeTopology)
foreach (volume_class IN LISTS volume_classes)
  if (EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${volume_class}.cxx")
    list(APPEND classes ${volume_class})
  endif ()
endforeach ()

# DEC::Filters: the VTK pipeline algorithms over DEC::Core.
# Eigen stays in these private headers: wrapped headers never see templates.
set(private_headers
  vtkDECDeRhamMapPrivate.h
  vtkDECDistributedGeodesic.h
  vtkDECDistributedHodge.h
  vtkDECDistributedSolver.h
  vtkDECExpressionPrivate.h
  vtkDECFilterUtilities.h
  vtkDECPartition.h
  vtkDECPropertyRange.h
  vtkDECQuadraturePrivate.h
  vtkDECSelectedPoints.h
  vtkDECVectorFieldsPrivate.h
  vtkDECVolumeUtilities.h)
set(private_sources
  vtkDECDeRhamMapPrivate.cxx
  vtkDECDistributedGeodesic.cxx
  vtkDECDistributedHodge.cxx
  vtkDECDistributedSolver.cxx
  vtkDECExpressionPrivate.cxx
  vtkDECFilterUtilities.cxx
  vtkDECPartition.cxx
  vtkDECSelectedPoints.cxx
  vtkDECVectorFieldsPrivate.cxx
  vtkDECVolumeUtilities.cxx)

vtk_module_add_module(DEC::Filters
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(DEC::Filters PRIVATE Eigen3::Eigen)

# PETSc for the global solves of distributed runs: vtkDECDistributedSolver's backend, the
# library DECFiltersPETSc beside DECFilters, which DECFilters opens at the first distributed
# solve (so that a process that never solves on pieces never loads PETSc). Without it (or
# without VTK's MPI module) those solves are gathered to one rank, with a warning.
vtk_module_link(DEC::Filters PRIVATE ${CMAKE_DL_LIBS})
if (VTKDEC_USE_PETSC)
  find_package(PkgConfig QUIET)
  if (PkgConfig_FOUND)
    pkg_check_modules(VTKDEC_PETSC QUIET IMPORTED_TARGET PETSc)
  endif ()
  if (VTKDEC_PETSC_FOUND AND TARGET VTK::ParallelMPI)
    message(STATUS "vtkDEC: PETSc ${VTKDEC_PETSC_VERSION} for the distributed global solves")
    add_library(DECFiltersPETSc MODULE vtkDECDistributedSolverPETSc.cxx)
    target_link_libraries(DECFiltersPETSc PRIVATE
      DEC::Filters DEC::Core Eigen3::Eigen VTK::ParallelMPI VTK::ParallelCore
      PkgConfig::VTKDEC_PETSC)
    target_include_directories(DECFiltersPETSc PRIVATE
      "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_SOURCE_DIR}/Filters/Core")
    # A plain module: no "lib" prefix games, found by name beside libDECFilters.so.
    set_target_properties(DECFiltersPETSc PROPERTIES
      PREFIX "lib"
      LIBRARY_OUTPUT_DIRECTORY "${CMAKE_LIBRARY_OUTPUT_DIRECTORY}"
      INSTALL_RPATH "$ORIGIN")
    install(TARGETS DECFiltersPETSc LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")
  else ()
    message(STATUS "vtkDEC: PETSc (pkg-config PETSc) or VTK::ParallelMPI not found: "
      "distributed runs gather their global solves to one rank")
  endif ()
endif ()
