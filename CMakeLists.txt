cmake_minimum_required(VERSION 3.24)
project(icub_forcesim VERSION 0.1.0 LANGUAGES C CXX)

# The reference simulation testbed for whole-body force perception on iCub.
# Data flow, one folder per stage:
#   models/ (URDF -> MJCF, robot.yaml) -> sim/ (MuJoCo, sensor + truth frames) -> estimator/ (EOG)
#   -> controllers/ -> actuation (controllers/board, sim/) ; scenarios/ wires them, with its
#   observers (grading, recording, plots, video) on the side; tests/ and benchmarks/ beside.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FORCESIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FORCESIM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(FORCESIM_BUILD_PYTHON "Build the Python module icub_forcesim (pybind11)" ON)
option(FORCESIM_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
# Every target with AddressSanitizer and UndefinedBehaviorSanitizer (GCC or clang).
option(FORCESIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The libFuzzer harnesses of tests/fuzz/ (clang only), the sanitizers included: scripts/fuzz.sh
# runs them and scripts/sanitize.sh the test suite from the same build (build-fuzz/).
option(FORCESIM_FUZZ "Build the libFuzzer harnesses (clang only)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(FORCESIM_WARNINGS_AS_ERRORS)
  add_compile_options(-Werror)
endif()
if(FORCESIM_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FORCESIM_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++")
endif()
if(FORCESIM_SANITIZE OR FORCESIM_FUZZ)
  set(FORCESIM_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  if(FORCESIM_FUZZ)
    list(APPEND FORCESIM_SANITIZER_FLAGS -fsanitize=fuzzer-no-link)
  endif()
  add_compile_options(${FORCESIM_SANITIZER_FLAGS})
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Debian's mujocoConfig.cmake (2.2.2-3) points at a qhull include folder that the package
# does not install, so the library is found directly.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
include(cmake/ForcesimInstall.cmake)
add_library(forcesim_mujoco INTERFACE)
add_library(forcesim::mujoco ALIAS forcesim_mujoco)
target_include_directories(forcesim_mujoco INTERFACE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(forcesim_mujoco INTERFACE ${MUJOCO_LIBRARY})
set_target_properties(forcesim_mujoco PROPERTIES EXPORT_NAME mujoco)
set_property(GLOBAL APPEND PROPERTY FORCESIM_EXPORTED_TARGETS forcesim_mujoco)
find_package(urdfdom REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
find_package(ZLIB REQUIRED)  # the run log's chunks, deflated as HDF5's filter does
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)   # the MAT v7.3 run log (scenarios/observers/recording/mat_file.h)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio) # the tests read run.mat with MATLAB's other reader
# TinyXML 1, the parser urdfdom reads a URDF with: the URDF loader checks the tree urdfdom sees.
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
# Orocos KDL and kdl_parser: an independent reader and solver of the URDF, for the tests that
# check the generated MJCF and for the estimator benchmark's peer. Debian's
# kdl_parserConfig.cmake (catkin) pulls in ROS urdf -> pluginlib -> ament_cmake_core, which fails
# to configure unless the first python3 on PATH has ament_package, and then links about 25 ROS
# libraries. The library itself needs none of that at build time: it is found directly (its own
# ROS dependencies load at run time through its DT_NEEDED entries).
find_package(orocos_kdl REQUIRED)
find_path(KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp REQUIRED)
find_library(KDL_PARSER_LIBRARY kdl_parser REQUIRED)
add_library(forcesim_kdl INTERFACE)
add_library(forcesim::kdl ALIAS forcesim_kdl)
target_include_directories(forcesim_kdl INTERFACE ${orocos_kdl_INCLUDE_DIRS} ${KDL_PARSER_INCLUDE_DIR} ${urdfdom_INCLUDE_DIRS})
target_link_libraries(forcesim_kdl INTERFACE ${KDL_PARSER_LIBRARY} ${orocos_kdl_LIBRARIES} ${urdfdom_LIBRARIES})

# The source's models folder, for the build rules and the tests only: the libraries and programs
# find their data at run time (models/robot_config/data_files.h), in the build tree through
# share/icub_forcesim/ below, which links the source's models/ and scenarios/ as an installation
# has them.
set(FORCESIM_MODELS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/models")
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/icub_forcesim)
foreach(data models scenarios)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${data} ${PROJECT_BINARY_DIR}/share/icub_forcesim/${data} SYMBOLIC)
endforeach()

# One folder per layer, in the order of the data flow (each links only the ones above it here):
add_subdirectory(estimator)        # the EOG estimator: URDF model, per-tick passes (no MuJoCo)
add_subdirectory(sim)              # MuJoCo: plant, sensor frame, truth; sim/render: pictures
add_subdirectory(models/robot_config)  # robot.yaml, the YAML reader, where the data are
add_subdirectory(controllers)      # control laws; controllers/board: the motor boards' pieces
add_subdirectory(scenarios)        # scenario config -> session -> observers, offline, the app
add_subdirectory(models/tools)     # the MJCF generator and the model picture
if(FORCESIM_BUILD_PYTHON)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the module is built for")
  add_subdirectory(python)         # the Python module over the session and its frames
endif()

if(FORCESIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
elseif(FORCESIM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(FORCESIM_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# Installation (`cmake --install build --prefix P`): the libraries, their headers under
# P/include/icub_forcesim/, the package configuration P/lib/cmake/icub_forcesim/, the program, and
# the data the program finds beside it (models/robot_config/data_files.h) under P/share/icub_forcesim/.
set(FORCESIM_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/icub_forcesim)
get_property(FORCESIM_EXPORTED_TARGETS GLOBAL PROPERTY FORCESIM_EXPORTED_TARGETS)
install(TARGETS ${FORCESIM_EXPORTED_TARGETS} EXPORT icub_forcesim_targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS icub_forcesim_run RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(folder estimator sim controllers models/robot_config scenarios/config scenarios/session scenarios/observers
               scenarios/offline scenarios/app)
  install(DIRECTORY ${folder}/ DESTINATION ${FORCESIM_INSTALL_INCLUDEDIR}/${folder} FILES_MATCHING PATTERN "*.h")
endforeach()
install(EXPORT icub_forcesim_targets NAMESPACE icub_forcesim:: FILE icub_forcesimTargets.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/icub_forcesim)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/icub_forcesimConfig.cmake.in
  ${PROJECT_BINARY_DIR}/icub_forcesimConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/icub_forcesim PATH_VARS FORCESIM_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/icub_forcesimConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/icub_forcesimConfig.cmake ${PROJECT_BINARY_DIR}/icub_forcesimConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/icub_forcesim)
# the data: the models without the tools' and the configuration reader's code, the scenarios
# without the layers' code
install(DIRECTORY models/ DESTINATION ${FORCESIM_INSTALL_DATADIR}/models
  PATTERN "tools" EXCLUDE PATTERN "robot_config" EXCLUDE PATTERN "*.cc" EXCLUDE PATTERN "*.h" EXCLUDE PATTERN "CMakeLists.txt" EXCLUDE)
install(DIRECTORY scenarios/ DESTINATION ${FORCESIM_INSTALL_DATADIR}/scenarios
  PATTERN "config" EXCLUDE PATTERN "session" EXCLUDE PATTERN "observers" EXCLUDE PATTERN "offline" EXCLUDE
  PATTERN "app" EXCLUDE PATTERN "CMakeLists.txt" EXCLUDE)

# The target graph as built, for tests/architecture_test: one line per library and program of the
# project, "<target>: <what it links directly, PUBLIC and PRIVATE>".
function(forcesim_collect_targets dir out)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub ${subdirs})
    forcesim_collect_targets(${sub} sub_targets)
    list(APPEND targets ${sub_targets})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()
forcesim_collect_targets(${PROJECT_SOURCE_DIR} FORCESIM_ALL_TARGETS)
set(FORCESIM_TARGET_LINKS "")
foreach(target ${FORCESIM_ALL_TARGETS})
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "UTILITY")
    continue()
  endif()
  get_target_property(source_dir ${target} SOURCE_DIR)
  file(RELATIVE_PATH folder ${PROJECT_SOURCE_DIR} ${source_dir})
  get_target_property(links ${target} LINK_LIBRARIES)
  if(type STREQUAL "INTERFACE_LIBRARY")
    get_target_property(links ${target} INTERFACE_LINK_LIBRARIES)
  endif()
  if(NOT links)
    set(links "")
  endif()
  string(REPLACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,forcesim_controllers>" "forcesim_controllers" links "${links}")
  # a program's first source and the programs it needs built (a test that runs icub_forcesim_run)
  set(source "")
  set(needs "")
  if(type STREQUAL "EXECUTABLE")
    get_target_property(sources ${target} SOURCES)
    list(GET sources 0 source)
    get_target_property(needs ${target} MANUALLY_ADDED_DEPENDENCIES)
    if(NOT needs)
      set(needs "")
    endif()
  endif()
  string(APPEND FORCESIM_TARGET_LINKS "${target} ${type} ${folder}: ${links} | ${source} | ${needs}\n")
endforeach()
file(WRITE ${PROJECT_BINARY_DIR}/architecture/target_links.txt "${FORCESIM_TARGET_LINKS}")
