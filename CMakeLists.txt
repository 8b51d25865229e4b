cmake_minimum_required(VERSION 3.25)
project(vsss-bt VERSION 0.1.0 DESCRIPTION "Deterministic VSSS simulator and behavior-tree coach"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VSSS_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (CI turns this on)" OFF)
option(VSSS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VSSS_BUILD_TESTS "Build the unit tests and register the scenarios with CTest" ON)
option(VSSS_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(VSSS_FUZZ "Build libFuzzer targets (needs clang)" OFF)

# Determinism: the same binary must give bit-identical games. No FMA contraction, no fast-math,
# no host-specific instruction sets.
add_compile_options(-ffp-contract=off)
if(VSSS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(VsssTargets)

find_package(box2d REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(cxxopts REQUIRED)
# cxxopts' std::regex patterns are constructed in every file that includes it: 7 s of compile
# time per file in release and 40 s under the sanitizers. Its hand-written parser takes the same
# flags.
set_property(TARGET cxxopts::cxxopts APPEND PROPERTY INTERFACE_COMPILE_DEFINITIONS CXXOPTS_NO_REGEX)
find_package(Threads REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Boost 1.74 REQUIRED)       # Boost.Math (header-only): the t distribution
find_package(nlohmann_json 3 REQUIRED)
find_package(LibLZMA REQUIRED)        # vsss stats reads FIRASim frames logs (.csv.xz)

add_subdirectory(sim)
add_subdirectory(strategy)
add_subdirectory(render)
add_subdirectory(app)
add_subdirectory(examples/plugin)  # --plugin's example (docs/EXTENDING.md)
if(VSSS_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(VSSS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
