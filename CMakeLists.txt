# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.16)
project(vtkDEC VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

option(VTKDEC_BUILD_PLUGIN "Build the ParaView plugin" ON)
option(VTKDEC_WRAP_PYTHON "Wrap the module for Python (package vtkdec)" ON)
option(VTKDEC_USE_CHOLMOD "Use SuiteSparse CHOLMOD for sparse Cholesky when found" ON)
option(VTKDEC_USE_PETSC
  "Solve the global systems of distributed (MPI) runs with PETSc when found" ON)
option(VTKDEC_USE_OPENMP "Run the hot loops of the complex on OpenMP threads when found" ON)
option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(BUILD_TESTING "Register the test suite with CTest" ON)
option(VTKDEC_ENABLE_SANITIZERS
  "Build with AddressSanitizer and UndefinedBehaviorSanitizer (see scripts/run-sanitizers.sh)" OFF)
option(VTKDEC_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)

if (VTKDEC_BUILD_FUZZERS AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  # The fuzz build instruments the modules themselves (coverage, ASan, UBSan);
  # the fuzz targets link them (Testing/Fuzz).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif ()

if (VTKDEC_ENABLE_SANITIZERS)
  # Everything we compile gets the sanitizers; VTK/ParaView themselves do not,
  # so the runtime is preloaded when Python loads the module.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif ()

# Debian 12 ships VTK only inside ParaView 5.11; building against ParaView's VTK
# gives one set of binaries that both plain Python and pvpython can load.
include(GNUInstallDirs)
find_package(ParaView REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")

# Three modules, each a folder of Filters/: DEC::Core (the complex and the
# solvers, no pipeline code), DEC::IO (readers), DEC::Filters (the filters).
vtk_module_scan(
  MODULE_FILES      "${CMAKE_SOURCE_DIR}/Filters/Core/vtk.module"
                    "${CMAKE_SOURCE_DIR}/Filters/IO/vtk.module"
                    "${CMAKE_SOURCE_DIR}/Filters/Algorithms/vtk.module"
  REQUEST_MODULES   DEC::Core DEC::IO DEC::Filters
  PROVIDES_MODULES  vtkdec_modules
  ENABLE_TESTS      OFF)
vtk_module_build(
  MODULES           ${vtkdec_modules}
  INSTALL_EXPORT    DEC
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LICENSE_DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/licenses/vtkDEC")

if (VTKDEC_WRAP_PYTHON)
  find_package(Python3 COMPONENTS Interpreter Development REQUIRED)
  vtk_module_wrap_python(
    MODULES           ${vtkdec_modules}
    PYTHON_PACKAGE    "vtkdec"
    MODULE_DESTINATION "python"
    BUILD_STATIC      OFF
    INSTALL_HEADERS   OFF
    TARGET            DEC::vtkdec_python)
  # The pure-Python layer lives beside the generated extension.
  file(GLOB vtkdec_python_sources CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/Python/vtkdec/*.py")
  set(vtkdec_python_outputs)
  foreach (src IN LISTS vtkdec_python_sources)
    get_filename_component(name "${src}" NAME)
    set(dst "${CMAKE_BINARY_DIR}/python/vtkdec/${name}")
    add_custom_command(OUTPUT "${dst}" DEPENDS "${src}"
      COMMAND "${CMAKE_COMMAND}" -E copy_if_different "${src}" "${dst}")
    list(APPEND vtkdec_python_outputs "${dst}")
  endforeach ()
  add_custom_target(vtkdec_python_layer ALL DEPENDS ${vtkdec_python_outputs})
endif ()

if (VTKDEC_BUILD_PLUGIN)
  paraview_plugin_scan(
    PLUGIN_FILES      "${CMAKE_SOURCE_DIR}/Plugin/paraview.plugin"
    PROVIDES_PLUGINS  vtkdec_plugins
    ENABLE_BY_DEFAULT ON)
  paraview_plugin_build(
    PLUGINS             ${vtkdec_plugins}
    RUNTIME_DESTINATION bin
    LIBRARY_DESTINATION lib
    LIBRARY_SUBDIRECTORY "paraview-plugins")
endif ()

if (BUILD_TESTING)
  enable_testing()
  add_subdirectory(Testing)
endif ()

if (VTKDEC_BUILD_FUZZERS)
  add_subdirectory(Testing/Fuzz)
endif ()
