# SPDX-License-Identifier: BSD-3-Clause
# What `cmake --install` adds to the modules, the Python package and the plugin: the
# CMake package, find_package(vtkDEC). The layout is in docs/install.md.

include(CMakePackageConfigHelpers)

# --- CMake package ----------------------------------------------------------------
# The exported interface of DEC::Core names OpenMP when the loops were built with it
# (Filters/Core finds it in its own scope: read the link interface).
set(vtkdec_config_openmp OFF)
get_property(vtkdec_core_interface TARGET DEC::Core PROPERTY INTERFACE_LINK_LIBRARIES)
if ("OpenMP::OpenMP_CXX" IN_LIST vtkdec_core_interface)
  set(vtkdec_config_openmp ON)
endif ()
set(vtkdec_config_python OFF)
set(vtkdec_python_directory "${VTKDEC_PYTHON_DESTINATION}")
if (VTKDEC_WRAP_PYTHON)
  set(vtkdec_config_python ON)
endif ()
set(vtkdec_config_plugin OFF)
set(vtkdec_plugin_directory "${CMAKE_INSTALL_LIBDIR}")
if (VTKDEC_BUILD_PLUGIN)
  set(vtkdec_config_plugin ON)
  set(vtkdec_plugin_directory "${CMAKE_INSTALL_LIBDIR}/${vtkdec_plugin_subdirectory}/DECPlugin")
endif ()

configure_package_config_file(
  "${CMAKE_CURRENT_LIST_DIR}/vtkDECConfig.cmake.in"
  "${CMAKE_BINARY_DIR}/CMakeFiles/vtkDECConfig.cmake"
  INSTALL_DESTINATION "${vtkdec_cmake_destination}"
  PATH_VARS vtkdec_python_directory vtkdec_plugin_directory)
# 0.x: a new minor version may change the interface.
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/CMakeFiles/vtkDECConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMinorVersion)
install(
  FILES       "${CMAKE_BINARY_DIR}/CMakeFiles/vtkDECConfig.cmake"
              "${CMAKE_BINARY_DIR}/CMakeFiles/vtkDECConfigVersion.cmake"
  DESTINATION "${vtkdec_cmake_destination}"
  COMPONENT   development)
