cmake_minimum_required(VERSION 3.22)
project(faultbench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(FAULTBENCH_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(FAULTBENCH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FAULTBENCH_BENCHMARKS "Build the Google Benchmarks of tests/bench" ON)
option(FAULTBENCH_MPI "Run campaigns over MPI ranks when MPI is found (cluster/)" ON)
option(FAULTBENCH_EXTERNAL_TESTS
       "Build tools/ and register the tests whose subject is an outside tool (OWL API, Konclude)" ON)

# Determinism: no fused multiply-add contraction, never fast-math.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
if(FAULTBENCH_WERROR)
  add_compile_options(-Werror)
endif()
if(FAULTBENCH_SANITIZE)
  # -O1 with line tables only: a third of -O2 -g's compile time, and the reports still name
  # each frame's file and line (docs/performance.md, the test run).
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -O1 -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/dependencies.cmake)

# Includes are rooted at the repository root: #include "sim/world.h".
set(FAULTBENCH_ROOT ${CMAKE_CURRENT_SOURCE_DIR})
add_compile_definitions(FAULTBENCH_VERSION="${PROJECT_VERSION}")

add_subdirectory(base)
add_subdirectory(robots)
add_subdirectory(renders)
add_subdirectory(sim/nav)
add_subdirectory(sim)
add_subdirectory(scenarios)
add_subdirectory(ml)
add_subdirectory(kb)
add_subdirectory(diagnosis)
add_subdirectory(experiments)
if(FAULTBENCH_WITH_MPI)
  add_subdirectory(cluster)
endif()
add_subdirectory(app)
if(FAULTBENCH_EXTERNAL_TESTS)
  add_subdirectory(tools)
endif()

enable_testing()
add_subdirectory(tests)
