# Google Benchmark programs; run them from the build folder, e.g. ./benchmarks/render_benchmark.
find_package(benchmark REQUIRED)

add_executable(render_benchmark render_benchmark.cc)
target_link_libraries(render_benchmark PRIVATE forcesim::sim benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(render_benchmark PRIVATE FORCESIM_MODELS_DIR="${FORCESIM_MODELS_DIR}")

add_executable(simulation_benchmark simulation_benchmark.cc)
target_link_libraries(simulation_benchmark PRIVATE forcesim::scenarios benchmark::benchmark)
target_compile_definitions(simulation_benchmark PRIVATE FORCESIM_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios")

# The EOG estimator tick against MuJoCo's and Orocos KDL's inverse dynamics on the same iCub.
# Debian's kdl_parserConfig.cmake (catkin) pulls in ROS urdf -> pluginlib -> ament_cmake_core,
# which fails to configure unless the first python3 on PATH has ament_package, and then links
# about 25 ROS libraries. The library itself needs none of that at build time: it is found
# directly (its own ROS dependencies load at run time through its DT_NEEDED entries).
find_package(orocos_kdl REQUIRED)
find_path(KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp REQUIRED)
find_library(KDL_PARSER_LIBRARY kdl_parser REQUIRED)
add_executable(estimator_benchmark estimator_benchmark.cc)
target_include_directories(estimator_benchmark PRIVATE ${orocos_kdl_INCLUDE_DIRS} ${KDL_PARSER_INCLUDE_DIR}
                           ${urdfdom_INCLUDE_DIRS})
target_link_libraries(estimator_benchmark PRIVATE forcesim::scenarios benchmark::benchmark
                      ${KDL_PARSER_LIBRARY} ${orocos_kdl_LIBRARIES} ${urdfdom_LIBRARIES})
target_compile_definitions(estimator_benchmark PRIVATE FORCESIM_MODELS_DIR="${FORCESIM_MODELS_DIR}")
