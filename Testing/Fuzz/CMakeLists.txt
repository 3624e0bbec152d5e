# SPDX-License-Identifier: BSD-3-Clause
# libFuzzer targets. Added by the top level only when VTKDEC_BUILD_FUZZERS is
# ON; they need clang (libFuzzer ships with it). The sources under test are
# compiled into the fuzzer itself, instrumented for coverage with AddressSanitizer
# and UndefinedBehaviorSanitizer, rather than linked from the (uninstrumented)
# DECFilters library.
#
#   cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ \
#         -DCMAKE_C_COMPILER=clang -DVTKDEC_BUILD_FUZZERS=ON
#   ninja -C build-fuzz FuzzDECOFFReader
#   mkdir -p /tmp/off-corpus
#   build-fuzz/bin/FuzzDECOFFReader -max_total_time=60 -timeout=5 \
#         /tmp/off-corpus Testing/Fuzz/corpus/off
#
# The first folder collects new inputs; corpus/off holds the seeds and every
# input that once crashed (kept as regression cases). ctest runs the target once
# over corpus/off (FuzzDECPLYReader likewise over corpus/ply).

if (NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "vtkDEC: VTKDEC_BUILD_FUZZERS needs clang, the C++ compiler is "
    "${CMAKE_CXX_COMPILER_ID}; no fuzzer is built")
  return ()
endif ()

set(vtkdec_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer
  -fno-sanitize-recover=undefined)

set(vtkdec_filters_dir "${CMAKE_SOURCE_DIR}/Filters")
add_executable(FuzzDECOFFReader
  FuzzDECOFFReader.cxx
  "${vtkdec_filters_dir}/vtkDECOFFReader.cxx"
  "${vtkdec_filters_dir}/vtkDECComplex.cxx"
  "${vtkdec_filters_dir}/vtkDECIntrinsicDelaunay.cxx")
# DECFiltersModule.h is generated into the module's binary folder.
target_include_directories(FuzzDECOFFReader PRIVATE
  "${vtkdec_filters_dir}"
  "${CMAKE_BINARY_DIR}/Filters")
target_compile_definitions(FuzzDECOFFReader PRIVATE DECFILTERS_STATIC_DEFINE)
target_compile_options(FuzzDECOFFReader PRIVATE ${vtkdec_fuzz_flags})
target_link_options(FuzzDECOFFReader PRIVATE ${vtkdec_fuzz_flags})
target_link_libraries(FuzzDECOFFReader PRIVATE
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel Eigen3::Eigen)

# The PLY reader, the same way (its own parser: no VTK::IOPLY).
add_executable(FuzzDECPLYReader
  FuzzDECPLYReader.cxx
  "${vtkdec_filters_dir}/vtkDECPLYReader.cxx"
  "${vtkdec_filters_dir}/vtkDECComplex.cxx"
  "${vtkdec_filters_dir}/vtkDECIntrinsicDelaunay.cxx")
target_include_directories(FuzzDECPLYReader PRIVATE
  "${vtkdec_filters_dir}"
  "${CMAKE_BINARY_DIR}/Filters")
target_compile_definitions(FuzzDECPLYReader PRIVATE DECFILTERS_STATIC_DEFINE)
target_compile_options(FuzzDECPLYReader PRIVATE ${vtkdec_fuzz_flags})
target_link_options(FuzzDECPLYReader PRIVATE ${vtkdec_fuzz_flags})
target_link_libraries(FuzzDECPLYReader PRIVATE
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel Eigen3::Eigen)

# Every filter and the core on arbitrary points, cells and arrays. The module's
# sources are compiled in (Eigen's Cholesky: CHOLMOD is not instrumented).
file(GLOB vtkdec_filter_sources "${vtkdec_filters_dir}/*.cxx")
add_executable(FuzzDECFilters FuzzDECFilters.cxx ${vtkdec_filter_sources})
target_include_directories(FuzzDECFilters PRIVATE
  "${vtkdec_filters_dir}"
  "${CMAKE_BINARY_DIR}/Filters")
target_compile_definitions(FuzzDECFilters PRIVATE DECFILTERS_STATIC_DEFINE)
target_compile_options(FuzzDECFilters PRIVATE ${vtkdec_fuzz_flags})
target_link_options(FuzzDECFilters PRIVATE ${vtkdec_fuzz_flags})
target_link_libraries(FuzzDECFilters PRIVATE
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonMisc
  Eigen3::Eigen)

if (BUILD_TESTING)
  # Regression runs: every seed and former crash, once (no new inputs).
  add_test(NAME fuzz.FuzzDECOFFReader
    COMMAND FuzzDECOFFReader -runs=0 "${CMAKE_CURRENT_SOURCE_DIR}/corpus/off")
  add_test(NAME fuzz.FuzzDECPLYReader
    COMMAND FuzzDECPLYReader -runs=0 "${CMAKE_CURRENT_SOURCE_DIR}/corpus/ply")
  add_test(NAME fuzz.FuzzDECFilters
    COMMAND FuzzDECFilters -runs=0 "${CMAKE_CURRENT_SOURCE_DIR}/corpus/filters")
  set_tests_properties(fuzz.FuzzDECOFFReader fuzz.FuzzDECPLYReader fuzz.FuzzDECFilters
    PROPERTIES LABELS "fuzz")
endif ()
