# Google Benchmark programs; run them from the build folder, e.g. ./benchmarks/render_benchmark
# (they find the models as the program does: models/robot_config/data_files.h).
find_package(benchmark REQUIRED)

add_executable(render_benchmark render_benchmark.cc)
target_link_libraries(render_benchmark PRIVATE forcesim::render forcesim::robot benchmark::benchmark
  benchmark::benchmark_main)

add_executable(simulation_benchmark simulation_benchmark.cc)
target_link_libraries(simulation_benchmark PRIVATE forcesim::session benchmark::benchmark)

# The EOG estimator tick against MuJoCo's and Orocos KDL's inverse dynamics on the same iCub.
add_executable(estimator_benchmark estimator_benchmark.cc)
target_link_libraries(estimator_benchmark PRIVATE forcesim::session forcesim::kdl benchmark::benchmark)

# A run's CSV writer per number against std::to_chars alone.
add_executable(csv_benchmark csv_benchmark.cc)
target_link_libraries(csv_benchmark PRIVATE forcesim::recording benchmark::benchmark)

# Today's robots against the thesis iCub: closed-loop real-time factor, estimator tick against mj_rne.
add_executable(robots_benchmark robots_benchmark.cc)
target_link_libraries(robots_benchmark PRIVATE forcesim::session forcesim::robot benchmark::benchmark)
