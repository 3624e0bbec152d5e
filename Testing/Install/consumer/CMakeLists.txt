# SPDX-License-Identifier: BSD-3-Clause
# A C++ project outside vtkDEC's tree, built against an installed vtkDEC (the
# prefix on CMAKE_PREFIX_PATH): what find_package(vtkDEC) gives a user.
# Testing/Python/test_install_prefix.py configures, builds and runs it.
cmake_minimum_required(VERSION 3.16)
# C too: Debian's ParaView package runs FindHDF5, which test-compiles C.
project(vtkDECConsumer LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# vtkDEC's package finds ParaView (its VTK) itself; VTK::FiltersSources and
# VTK::FiltersCore are the consumer's own needs, from the same VTK.
find_package(vtkDEC 0.1 REQUIRED)
foreach (target IN ITEMS DEC::Core DEC::Filters VTK::FiltersSources VTK::FiltersCore)
  if (NOT TARGET "${target}")
    message(FATAL_ERROR "find_package(vtkDEC) did not give ${target}")
  endif ()
endforeach ()
message(STATUS "vtkDEC found in ${vtkDEC_DIR}")

add_executable(consumer consumer.cxx)
target_link_libraries(consumer PRIVATE DEC::Filters DEC::Core VTK::FiltersSources VTK::FiltersCore)
