# glidepath: mission planner for underwater gliders in time-varying currents.
# One build describes both sides: the onboard library (C++17, standard library only,
# no exceptions, no RTTI) and, unless GLIDEPATH_ONBOARD_ONLY, the host tools.
cmake_minimum_required(VERSION 3.20)
project(glidepath VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)  # for clang-tidy (scripts/tidy.sh)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(GLIDEPATH_ONBOARD_ONLY "Build only the onboard library and its tests (cross and sanitizer builds)" OFF)
option(GLIDEPATH_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(GLIDEPATH_FUZZ "Build the libFuzzer targets (clang; scripts/fuzz.sh)" OFF)
option(GLIDEPATH_STATIC_LINK "Link executables statically (set by the ARM toolchain files)" OFF)
set(GLIDEPATH_SHARED_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder of real ocean-model files used by tests (../shared/data beside the project)")

# A cross build (toolchains/*.cmake) builds the onboard side only, statically
# linked so that qemu-user can run its tests without a target sysroot.
if(CMAKE_CROSSCOMPILING)
  set(GLIDEPATH_ONBOARD_ONLY ON CACHE BOOL "" FORCE)
  set(GLIDEPATH_STATIC_LINK ON CACHE BOOL "" FORCE)
endif()

if(GLIDEPATH_SANITIZE OR GLIDEPATH_FUZZ)
  # Line tables are all a sanitizer's report needs; full debug information
  # made these builds a fifth slower to compile.
  string(REPLACE "-g" "-g1" CMAKE_CXX_FLAGS_RELWITHDEBINFO "${CMAKE_CXX_FLAGS_RELWITHDEBINFO}")
  string(REPLACE "-g" "-g1" CMAKE_C_FLAGS_RELWITHDEBINFO "${CMAKE_C_FLAGS_RELWITHDEBINFO}")
endif()
if(GLIDEPATH_SANITIZE AND NOT GLIDEPATH_FUZZ)  # (the fuzz flags below hold these sanitizers)
  # vptr checks need RTTI, which onboard code is built without.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(GLIDEPATH_FUZZ)
  # Everything instrumented for libFuzzer's coverage; only the fuzz_*
  # executables link libFuzzer's main (tests/fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

if(GLIDEPATH_STATIC_LINK)
  add_link_options(-static)
endif()

# Flags every onboard translation unit gets.
set(GLIDEPATH_ONBOARD_FLAGS -Wall -Wextra -Werror -fno-exceptions -fno-rtti)


enable_testing()
find_path(DOCTEST_INCLUDE_DIR doctest/doctest.h REQUIRED)
# Tests include <doctest/doctest.h> through a folder holding only doctest, so
# that cross builds never see the host's /usr/include.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/doctest_include)
file(CREATE_LINK ${DOCTEST_INCLUDE_DIR}/doctest ${CMAKE_BINARY_DIR}/doctest_include/doctest SYMBOLIC)
set(GLIDEPATH_DOCTEST_INCLUDE_DIR ${CMAKE_BINARY_DIR}/doctest_include)

add_subdirectory(shared)
add_subdirectory(onboard)
if(NOT GLIDEPATH_ONBOARD_ONLY)
  find_package(netCDF REQUIRED)
  find_package(PROJ REQUIRED CONFIG)
  find_package(CLI11 REQUIRED)
  add_subdirectory(host)
  add_subdirectory(fixtures/generator)
endif()
if(NOT GLIDEPATH_SANITIZE AND NOT GLIDEPATH_FUZZ)
  add_subdirectory(bench)  # run by hand, never under the sanitizers
endif()
add_subdirectory(tests)
