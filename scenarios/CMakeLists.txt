# Scenarios: YAML in, simulator + estimator + controller wired together, files out.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/default.yaml FORCESIM_DEFAULT_SCENARIO_YAML)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS default.yaml)
configure_file(default_scenario_text.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/scenarios/default_scenario_text.h @ONLY)

add_library(forcesim_scenarios
  scenario.cc
  trajectory.cc
  csv_writer.cc
  run_recorder.cc
  runner.cc
  estimator_bridge.cc
  estimate_grading.cc
  csv_reader.cc
  offline_estimation.cc
  sensor_log_description.cc
  run_plots.cc
  gnuplot_jobs.cc
  plot_decimation.cc
  video_overlays.cc
  robot_config.cc
  session.cc
  model_errors.cc
  line_fit.cc
  sweep.cc
  yarp_dumper_log.cc
  observers/stiffness_observer.cc
  observers/external_ft_observer.cc
  observers/contact_detection_observer.cc
  observers/limb_contact_observer.cc
  observers/control_observer.cc
  observers/csv_observer.cc
  observers/grading_observer.cc
  observers/plot_observer.cc
  observers/progress_observer.cc
  observers/sensor_statistics_observer.cc
  observers/video_observer.cc
)
add_library(forcesim::scenarios ALIAS forcesim_scenarios)
target_include_directories(forcesim_scenarios PUBLIC ${PROJECT_SOURCE_DIR}
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(forcesim_scenarios PUBLIC forcesim::sim forcesim::controllers forcesim::estimator
  PRIVATE yaml-cpp PkgConfig::LIBAV csv Boost::headers
  PUBLIC Threads::Threads)

add_executable(icub_forcesim_run main.cc)
target_link_libraries(icub_forcesim_run PRIVATE forcesim::scenarios CLI11::CLI11)
