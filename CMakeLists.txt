cmake_minimum_required(VERSION 3.25)
project(ReachStim VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "NMES arm neuroprosthesis with a lockable passive exoskeleton")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Executables land in one folder so scripts and tests find them without searching.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# -Wno-restrict: GCC 12 false positive on std::string operator+ (GCC bug 105329).
add_compile_options(-Wall -Wextra -Wpedantic $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(mujoco REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets PrintSupport Sql SerialPort Network Test LinguistTools)
find_package(QCustomPlotQt6 REQUIRED)
qt_standard_project_setup()

# Tests, benchmarks and the demo tools (tools/) are built on request: ./test.sh and CI turn this on; the
# clinical build (./run.sh on a fresh machine) leaves them out.
option(REACHSTIM_BUILD_TESTS "Build the tests, the benchmarks and the tools (screenshots, scripted therapist)" OFF)

# Fuzzing (scripts/fuzz.sh): clang's libFuzzer over every parser of outside input, all code built with
# coverage instrumentation and the address and undefined-behaviour sanitizers.
option(REACHSTIM_FUZZ "Build the libFuzzer targets (clang) into bin/fuzz_*" OFF)
if(REACHSTIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "REACHSTIM_FUZZ needs clang (CXX=clang++-14); scripts/fuzz.sh configures it")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/ReachStimTest.cmake)
enable_testing()

add_subdirectory(engine)
add_subdirectory(devices)
add_subdirectory(widgets)
add_subdirectory(app)
include(cmake/Packaging.cmake)
if(REACHSTIM_BUILD_TESTS OR REACHSTIM_FUZZ)
  add_subdirectory(fuzz)  # libFuzzer targets, or their corpus replays as tests
endif()
if(REACHSTIM_BUILD_TESTS)
  add_subdirectory(tools)
  add_subdirectory(benchmarks)
  add_subdirectory(tests)
endif()
