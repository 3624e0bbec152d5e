# SPDX-License-Identifier: BSD-3-Clause
# Test registration. Every Testing/Python/test_*.py is one CTest test "py.<stem>"
# run with the system interpreter's pytest; every Testing/ParaView/test_*.py is one
# test "pv.<stem>" run with pvpython. New files are picked up at the next build
# (CONFIGURE_DEPENDS). Any non-zero exit fails, including pytest's 5 ("no tests
# collected"), so a file that no longer collects is noticed.

if (NOT Python3_EXECUTABLE)
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
endif ()

get_filename_component(vtkdec_default_meshes "${CMAKE_SOURCE_DIR}/../shared/data/meshes" ABSOLUTE)
set(VTKDEC_SHARED_MESHES "${vtkdec_default_meshes}"
  CACHE PATH "Folder of third-party meshes for the tests (tests skip when absent, fail under CI=true)")

find_program(VTKDEC_XVFB_RUN xvfb-run)
find_program(VTKDEC_PVPYTHON pvpython)
mark_as_advanced(VTKDEC_XVFB_RUN VTKDEC_PVPYTHON)

# Tests that render need an X display; xvfb-run -a gives each test its own.
# Each test starts its search for a free display at its own number so that
# tests started at the same moment by ctest -j do not race for one display;
# 24-bit depth because xvfb-run's default (8 bit) has no usable GL visual;
# -noreset because Xvfb otherwise resets when its last client disconnects, and
# a connection made during the reset fails: pvpython opens and closes a window
# to probe OpenGL before its render window, which then failed ("bad X server
# connection", abort) in about one run in four on a loaded machine.
set(vtkdec_display_number 200)
function (vtkdec_display_wrapper out)
  if (VTKDEC_XVFB_RUN)
    math(EXPR next "${vtkdec_display_number} + 7")
    set(vtkdec_display_number "${next}" PARENT_SCOPE)
    set("${out}" "${VTKDEC_XVFB_RUN}" -a -n "${vtkdec_display_number}"
      -s "-screen 0 1280x1024x24 -noreset" PARENT_SCOPE)
  else ()
    set("${out}" "" PARENT_SCOPE)
  endif ()
endfunction ()

set(vtkdec_test_environment
  "PYTHONPATH=${CMAKE_BINARY_DIR}/python"
  "VTKDEC_BUILD_DIR=${CMAKE_BINARY_DIR}"
  "VTKDEC_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
  "VTKDEC_SHARED_MESHES=${VTKDEC_SHARED_MESHES}"
  "VTKDEC_PLUGIN=${CMAKE_BINARY_DIR}/lib/paraview-plugins/DECPlugin/DECPlugin.so"
  "PV_PLUGIN_PATH=${CMAKE_BINARY_DIR}/lib/paraview-plugins/DECPlugin"
  # Keep Python from writing __pycache__ into the source tree.
  "PYTHONDONTWRITEBYTECODE=1")
# The tests also see ctest's own environment, CI among it: under CI=true (as
# .ci/run is started) a missing shared-meshes folder, plugin or pvpython fails
# the tests that need it instead of skipping them (Testing/Python/dectest.py).

# --- pytest ------------------------------------------------------------------
file(GLOB vtkdec_python_tests CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_*.py")
list(SORT vtkdec_python_tests)
foreach (test_file IN LISTS vtkdec_python_tests)
  get_filename_component(stem "${test_file}" NAME_WE)
  vtkdec_display_wrapper(wrapper)
  add_test(
    NAME "py.${stem}"
    COMMAND ${wrapper} "${Python3_EXECUTABLE}" -m pytest -q
            -p no:cacheprovider "${test_file}"
    WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/Python")
  set_tests_properties("py.${stem}" PROPERTIES
    ENVIRONMENT "${vtkdec_test_environment}"
    LABELS "python")
  if (stem STREQUAL "test_debian_package")
    # It installs vtkdec system-wide for a minute: ParaView then lists a second
    # DECPlugin and python3 finds a second vtkdec, so nothing else runs meanwhile.
    set_tests_properties("py.${stem}" PROPERTIES RUN_SERIAL TRUE TIMEOUT 900)
  endif ()
endforeach ()

# --- pvpython / ParaView -----------------------------------------------------
file(GLOB vtkdec_paraview_tests CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/ParaView/test_*.py")
list(SORT vtkdec_paraview_tests)
if (vtkdec_paraview_tests AND NOT VTKDEC_PVPYTHON)
  message(WARNING "vtkDEC: pvpython not found, the ParaView tests are not registered")
elseif (vtkdec_paraview_tests)
  foreach (test_file IN LISTS vtkdec_paraview_tests)
    get_filename_component(stem "${test_file}" NAME_WE)
    vtkdec_display_wrapper(wrapper)
    add_test(
      NAME "pv.${stem}"
      COMMAND ${wrapper} "${VTKDEC_PVPYTHON}" --dr "${test_file}"
      WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/ParaView")
    set_tests_properties("pv.${stem}" PROPERTIES
      ENVIRONMENT "${vtkdec_test_environment}"
      LABELS "paraview")
    if (stem MATCHES "^test_gui")
      # The GUI test starts a whole paraview client; keep it alone on the machine.
      set_tests_properties("pv.${stem}" PROPERTIES RUN_SERIAL TRUE TIMEOUT 600)
    endif ()
  endforeach ()
endif ()

# --- C++ ---------------------------------------------------------------------
# A C++ consumer of DEC::Core and DEC::Filters, as a user would link them.
add_executable(TestDECComplexCxx Cxx/TestDECComplexCxx.cxx)
target_link_libraries(TestDECComplexCxx PRIVATE DEC::Core DEC::Filters)
add_test(NAME cxx.TestDECComplexCxx COMMAND TestDECComplexCxx)
set_tests_properties(cxx.TestDECComplexCxx PROPERTIES LABELS "cxx")

# Unit tests of the solver classes of DEC::Core, outside the pipeline. They use the private
# (Eigen) headers of the core, which are not installed: only the build tree has them.
foreach (name IN ITEMS TestDECBettiNumbers TestDECComplexTables TestDECFactorizationCache
    TestDECCornerAngle TestDECGeodesicSolver TestDECHeatSolver TestDECHodgeSolver TestDECParallel
    TestDECPoissonSolver)
  add_executable(${name} Cxx/${name}.cxx)
  target_link_libraries(${name} PRIVATE DEC::Core Eigen3::Eigen)
  target_include_directories(${name} PRIVATE "${CMAKE_SOURCE_DIR}/Filters/Core")
  add_test(NAME cxx.${name} COMMAND ${name})
  set_tests_properties(cxx.${name} PROPERTIES LABELS "cxx")
endforeach ()

# --- fuzzing -------------------------------------------------------------------
# Builds the libFuzzer targets with clang in build-fuzz/ (once) and runs each for
# a bounded time on the seed corpus; a crash fails the test and leaves its input
# in build-fuzz/crashes/. Longer runs by hand: see scripts/run-fuzzers.sh.
find_program(VTKDEC_CLANGXX clang++)
mark_as_advanced(VTKDEC_CLANGXX)
set(VTKDEC_FUZZ_SECONDS 30 CACHE STRING "Seconds each fuzzer runs in the fuzz.bounded test")
if (VTKDEC_CLANGXX)
  add_test(NAME fuzz.bounded COMMAND bash "${CMAKE_SOURCE_DIR}/scripts/run-fuzzers.sh"
    WORKING_DIRECTORY "${CMAKE_SOURCE_DIR}")
  set_tests_properties(fuzz.bounded PROPERTIES
    ENVIRONMENT "VTKDEC_FUZZ_SECONDS=${VTKDEC_FUZZ_SECONDS};VTKDEC_FUZZ_BUILD_DIR=${CMAKE_BINARY_DIR}/fuzz"
    TIMEOUT 1800
    LABELS "fuzz")
else ()
  message(WARNING "vtkDEC: clang++ not found, the bounded fuzz test is not registered")
endif ()
