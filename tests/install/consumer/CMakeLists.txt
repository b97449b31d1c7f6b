# A project of someone else's: the installed estimator through find_package, and nothing else.
cmake_minimum_required(VERSION 3.24)
project(icub_forcesim_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(icub_forcesim 0.1 REQUIRED)
add_executable(static_estimate static_estimate.cc)
target_link_libraries(static_estimate PRIVATE icub_forcesim::estimator)
target_compile_definitions(static_estimate PRIVATE ICUB_URDF="${icub_forcesim_DATA_DIR}/models/icub_urdf/icub.urdf")
