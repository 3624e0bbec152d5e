# SPDX-License-Identifier: BSD-3-Clause
# One XML file per proxy, named after the proxy (Plugin/README.md lists them by kind).
set(vtkdec_plugin_xmls
  # Readers (sources group)
  DECOFFReader.xml
  DECPLYReader.xml
  # Mesh preparation and analysis
  DECPrepareMesh.xml
  DECTopology.xml
  DECEdgeMesh.xml
  DECDualMesh.xml
  # Forms and operators
  DECDeRham.xml
  DECExteriorDerivative.xml
  DECHodgeStar.xml
  DECLaplacian.xml
  # Vector calculus
  DECSharp.xml
  DECFlat.xml
  DECGradient.xml
  DECDivergence.xml
  DECCurl.xml
  # Solvers
  DECPoissonSolve.xml
  DECHeatSolve.xml
  DECHodgeDecomposition.xml
  DECGeodesicDistance.xml
  # Curvature
  DECAngleDefect.xml
  DECCurvature.xml
  # The order of Filters > DEC in the GUI (a ParaViewFilters menu configuration)
  DECFiltersMenu.xml)

# Volumes (grids of tetrahedra): one XML per vtkDECVolume... filter; while they are being
# written, a proxy is registered once its XML exists.
foreach (volume_xml IN ITEMS
    DECVolumeTopology.xml DECVolumeDualMesh.xml DECVolumeDeRham.xml
    DECVolumeExteriorDerivative.xml DECVolumeHodgeStar.xml DECVolumeLaplacian.xml
    DECVolumeSharp.xml DECVolumeFlat.xml DECVolumePoissonSolve.xml DECVolumeHeatSolve.xml
    DECVolumeHodgeDecomposition.xml)
  if (EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${volume_xml}")
    list(APPEND vtkdec_plugin_xmls ${volume_xml})
  endif ()
endforeach ()

list(TRANSFORM vtkdec_plugin_xmls PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/"
  OUTPUT_VARIABLE vtkdec_plugin_xml_paths)

paraview_add_plugin(DECPlugin
  VERSION "0.1"
  MODULES DEC::Core DEC::IO DEC::Filters
  SERVER_MANAGER_XML ${vtkdec_plugin_xmls})

# ParaView 5.11's paraview_client_documentation() lists an undefined variable
# (_paraview_client_doc_xmls_list) as the DEPENDS of its documentation command,
# so the generated help is not rebuilt when a proxy XML changes. Add the
# dependency to that (same-directory) custom command.
set(_vtkdec_plugin_doc "${CMAKE_CURRENT_BINARY_DIR}/paraview_help/DECPlugin_doc.xslt")
if (TARGET DECPlugin_doc)
  add_custom_command(OUTPUT "${_vtkdec_plugin_doc}" APPEND
    DEPENDS ${vtkdec_plugin_xml_paths})
endif ()
