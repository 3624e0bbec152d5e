# SPDX-License-Identifier: BSD-3-Clause
# libFuzzer targets. Added by the top level only when VTKDEC_BUILD_FUZZERS is
# ON; they need clang (libFuzzer ships with it). In that build the modules
# themselves are compiled with coverage instrumentation, AddressSanitizer and
# UndefinedBehaviorSanitizer, and the targets link them.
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

# The modules are built instrumented (see the top-level CMakeLists.txt); each
# target only adds libFuzzer's driver and links the module it exercises.
set(vtkdec_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer
  -fno-sanitize-recover=undefined)
foreach (target_and_module IN ITEMS FuzzDECOFFReader=DEC::IO FuzzDECPLYReader=DEC::IO
    FuzzDECFilters=DEC::Filters FuzzDECVolumeFilters=DEC::Filters)
  string(REPLACE "=" ";" pair "${target_and_module}")
  list(GET pair 0 target)
  list(GET pair 1 module)
  add_executable("${target}" "${target}.cxx")
  target_compile_options("${target}" PRIVATE ${vtkdec_fuzz_flags})
  target_link_options("${target}" PRIVATE ${vtkdec_fuzz_flags})
  # Every target also builds the complex of what it read (DEC::Core).
  target_link_libraries("${target}" PRIVATE "${module}" DEC::Core VTK::CommonCore
    VTK::CommonDataModel VTK::CommonExecutionModel)
endforeach ()

if (BUILD_TESTING)
  # Regression runs: every seed and former crash, once (no new inputs).
  add_test(NAME fuzz.FuzzDECOFFReader
    COMMAND FuzzDECOFFReader -runs=0 "${CMAKE_CURRENT_SOURCE_DIR}/corpus/off")
  add_test(NAME fuzz.FuzzDECPLYReader
    COMMAND FuzzDECPLYReader -runs=0 "${CMAKE_CURRENT_SOURCE_DIR}/corpus/ply")
  add_test(NAME fuzz.FuzzDECFilters
    COMMAND FuzzDECFilters -runs=0 "${CMAKE_CURRENT_SOURCE_DIR}/corpus/filters")
  add_test(NAME fuzz.FuzzDECVolumeFilters
    COMMAND FuzzDECVolumeFilters -runs=0 "${CMAKE_CURRENT_SOURCE_DIR}/corpus/volume")
  set_tests_properties(fuzz.FuzzDECOFFReader fuzz.FuzzDECPLYReader fuzz.FuzzDECFilters
    fuzz.FuzzDECVolumeFilters PROPERTIES LABELS "fuzz")
endif ()
