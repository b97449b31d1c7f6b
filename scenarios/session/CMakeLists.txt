# One run stepped tick by tick: the simulator's sensor frame to the estimator, the estimates and
# the latest measurements to the control laws, their commands through the motor boards to the
# plant. What the runner, the benchmarks and the tests step.
add_library(forcesim_session session.cc estimator_bridge.cc trajectory.cc model_errors.cc)
add_library(forcesim::session ALIAS forcesim_session)
forcesim_export(forcesim_session session)
target_link_libraries(forcesim_session
  PUBLIC forcesim::scenario_config forcesim::sim forcesim::estimator forcesim::controllers forcesim::board)
