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
  vtkDECFilterUtilities.h
  vtkDECPartition.h
  vtkDECPropertyRange.h
  vtkDECSelectedPoints.h
  vtkDECVectorFieldsPrivate.h)
set(private_sources
  vtkDECFilterUtilities.cxx
  vtkDECPartition.cxx
  vtkDECSelectedPoints.cxx
  vtkDECVectorFieldsPrivate.cxx)

vtk_module_add_module(DEC::Filters
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(DEC::Filters PRIVATE Eigen3::Eigen)
