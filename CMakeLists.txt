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

# One install layout for every prefix, Debian's (docs/install.md): the libraries and
# the plugin under lib/<multiarch>, where Debian's ParaView keeps its own, the Python
# package under lib/python3/dist-packages. `cmake --install --prefix P` and the .deb
# (cpack, prefix /usr) are then the same tree, made from the same build. A build
# folder configured before this layout kept GNUInstallDirs' "lib" default: that one
# is replaced, once; a CMAKE_INSTALL_LIBDIR given by hand is kept.
if (CMAKE_LIBRARY_ARCHITECTURE AND NOT VTKDEC_LIBDIR_CHOSEN)
  set(vtkdec_libdir "lib/${CMAKE_LIBRARY_ARCHITECTURE}")
  get_property(vtkdec_libdir_help CACHE CMAKE_INSTALL_LIBDIR PROPERTY HELPSTRING)
  if (NOT DEFINED CACHE{CMAKE_INSTALL_LIBDIR} OR vtkdec_libdir_help STREQUAL "Object code libraries (lib)")
    set(CMAKE_INSTALL_LIBDIR "${vtkdec_libdir}" CACHE PATH
      "Object code libraries (${vtkdec_libdir}, the layout of Debian's ParaView)" FORCE)
  endif ()
endif ()
set(VTKDEC_LIBDIR_CHOSEN ON CACHE INTERNAL "CMAKE_INSTALL_LIBDIR has its vtkDEC default or the user's")
include(GNUInstallDirs)
set(VTKDEC_PYTHON_DESTINATION "lib/python3/dist-packages" CACHE STRING
  "Where the vtkdec Python package is installed, relative to the prefix")
mark_as_advanced(VTKDEC_PYTHON_DESTINATION)

# Debian 12 ships VTK only inside ParaView 5.11; building against ParaView's VTK
# gives one set of binaries that both plain Python and pvpython can load.
find_package(ParaView REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")

# Installed binaries find each other relative to themselves ($ORIGIN), so an
# install tree can be moved; the plugin and the Python modules add the way from
# their folders to the libraries' (ADD_INSTALL_RPATHS, LIBRARY_DESTINATION).
set(CMAKE_INSTALL_RPATH "$ORIGIN")

# Three modules, each a folder of Filters/: DEC::Core (the complex and the
# solvers, no pipeline code), DEC::IO (readers), DEC::Filters (the filters).
vtk_module_scan(
  MODULE_FILES      "${CMAKE_SOURCE_DIR}/Filters/Core/vtk.module"
                    "${CMAKE_SOURCE_DIR}/Filters/IO/vtk.module"
                    "${CMAKE_SOURCE_DIR}/Filters/Algorithms/vtk.module"
  REQUEST_MODULES   DEC::Core DEC::IO DEC::Filters
  PROVIDES_MODULES  vtkdec_modules
  ENABLE_TESTS      OFF)
set(vtkdec_cmake_destination "${CMAKE_INSTALL_LIBDIR}/cmake/vtkDEC")
vtk_module_build(
  MODULES           ${vtkdec_modules}
  INSTALL_EXPORT    DEC
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/vtkDEC"
  CMAKE_DESTINATION "${vtkdec_cmake_destination}"
  LICENSE_DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/licenses/vtkDEC")

if (VTKDEC_WRAP_PYTHON)
  find_package(Python3 COMPONENTS Interpreter Development REQUIRED)
  vtk_module_wrap_python(
    MODULES           ${vtkdec_modules}
    PYTHON_PACKAGE    "vtkdec"
    MODULE_DESTINATION "${VTKDEC_PYTHON_DESTINATION}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    BUILD_STATIC      OFF
    INSTALL_HEADERS   OFF
    TARGET            DEC::vtkdec_python)
  # MODULE_DESTINATION is both the install folder and the build-tree one; the build
  # tree keeps its package in python/vtkdec, where the tests and scripts look. The
  # extension of module DEC::X (library DECX) is the target DECXPython.
  foreach (module IN LISTS vtkdec_modules)
    string(REPLACE "::" "" library_name "${module}")
    if (NOT TARGET "${library_name}Python")
      message(FATAL_ERROR "vtkDEC: no Python extension target ${library_name}Python for ${module}")
    endif ()
    set_property(TARGET "${library_name}Python" PROPERTY
      LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/python/vtkdec")
  endforeach ()
  # The pure-Python layer lives beside the generated extension, in the build tree
  # and in the install tree.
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
  install(FILES ${vtkdec_python_sources}
    DESTINATION "${VTKDEC_PYTHON_DESTINATION}/vtkdec"
    COMPONENT   python)
endif ()

if (VTKDEC_BUILD_PLUGIN)
  paraview_plugin_scan(
    PLUGIN_FILES      "${CMAKE_SOURCE_DIR}/Plugin/paraview.plugin"
    PROVIDES_PLUGINS  vtkdec_plugins
    ENABLE_BY_DEFAULT ON)
  # Installed where Debian's ParaView keeps its own plugins: DECPlugin/DECPlugin.so and
  # vtkdec.plugins.xml (listed, auto_load="0") in <libdir>/paraview-5.11/plugins.
  set(vtkdec_plugin_subdirectory
    "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins")
  paraview_plugin_build(
    PLUGINS             ${vtkdec_plugins}
    TARGET              DEC::vtkdec_plugins
    INSTALL_EXPORT      DECPlugins
    CMAKE_DESTINATION   "${vtkdec_cmake_destination}"
    HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/vtkDEC"
    RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY "${vtkdec_plugin_subdirectory}"
    PLUGINS_COMPONENT   paraview_plugins
    TARGET_COMPONENT    development
    PLUGINS_FILE_NAME   "vtkdec.plugins.xml")
  # LIBRARY_SUBDIRECTORY is both the install folder and the build-tree one; the build
  # tree keeps its plugin in lib/paraview-plugins/DECPlugin, where the tests look.
  foreach (plugin IN LISTS vtkdec_plugins)
    set_property(TARGET "${plugin}" PROPERTY
      LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib/paraview-plugins/${plugin}")
  endforeach ()
endif ()

# The CMake package (find_package(vtkDEC): DEC::Core, DEC::IO, DEC::Filters) and the
# Debian package (cpack -G DEB); docs/install.md.
include(CMake/vtkDECInstall.cmake)
include(CMake/vtkDECPackaging.cmake)

if (BUILD_TESTING)
  enable_testing()
  add_subdirectory(Testing)
endif ()

if (VTKDEC_BUILD_FUZZERS)
  add_subdirectory(Testing/Fuzz)
endif ()
