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

# Determinism: no fused multiply-add contraction, never fast-math.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
if(FAULTBENCH_WERROR)
  add_compile_options(-Werror)
endif()
if(FAULTBENCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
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
add_subdirectory(app)
add_subdirectory(tools)

enable_testing()
add_subdirectory(tests)
