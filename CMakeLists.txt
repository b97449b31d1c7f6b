cmake_minimum_required(VERSION 3.24)
project(icub_forcesim VERSION 0.1.0 LANGUAGES C CXX)

# The reference simulation testbed for whole-body force perception on iCub.
# Data flow, one folder per stage:
#   models/ (URDF -> MJCF) -> sim/ (MuJoCo, sensor + truth frames) -> estimator/ (EOG)
#   -> controllers/ -> scenarios/ (runner), with tests/ and benchmarks/ on the side.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FORCESIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FORCESIM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(FORCESIM_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(FORCESIM_WARNINGS_AS_ERRORS)
  add_compile_options(-Werror)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Debian's mujocoConfig.cmake (2.2.2-3) points at a qhull include folder that the package
# does not install, so the library is found directly.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
add_library(forcesim_mujoco INTERFACE)
add_library(forcesim::mujoco ALIAS forcesim_mujoco)
target_include_directories(forcesim_mujoco INTERFACE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(forcesim_mujoco INTERFACE ${MUJOCO_LIBRARY})
find_package(urdfdom REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
# Boost.Math (header-only): Student's t quantiles for the stiffness fits' confidence intervals.
find_package(Boost 1.74 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)

# Model files are found through compile definitions, never through guessed relative paths.
set(FORCESIM_MODELS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/models")

add_subdirectory(estimator)
add_subdirectory(sim)
add_subdirectory(controllers)
add_subdirectory(models/tools)
add_subdirectory(scenarios)

if(FORCESIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FORCESIM_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
