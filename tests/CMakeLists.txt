# GoogleTest suite: `ctest --test-dir build` runs everything.
find_package(GTest REQUIRED)
include(GoogleTest)

# forcesim_add_test(<name> <libraries...>): tests/<name>.cc -> one executable, discovered tests.
function(forcesim_add_test name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    FORCESIM_MODELS_DIR="${FORCESIM_MODELS_DIR}"
    FORCESIM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    FORCESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FORCESIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

forcesim_add_test(robot_description_test forcesim::estimator)
forcesim_add_test(model_consistency_test forcesim::models_tools forcesim::robot forcesim::sim)
# MuJoCo's URDF importer and KDL only: no project code reads the files there
forcesim_add_test(independent_importers_test forcesim::mujoco forcesim::kdl Eigen3::Eigen)
target_include_directories(independent_importers_test PRIVATE ${PROJECT_SOURCE_DIR})
forcesim_add_test(simulator_test forcesim::sim forcesim::controllers forcesim::estimator)
forcesim_add_test(noise_model_test forcesim::sim)
forcesim_add_test(joint_torque_sensor_test forcesim::sim)
forcesim_add_test(scenario_test forcesim::app forcesim::video)
forcesim_add_test(plot_decimation_test forcesim::plots forcesim::app)
forcesim_add_test(gnuplot_jobs_test forcesim::plots)
forcesim_add_test(csv_writer_test forcesim::recording)
forcesim_add_test(adaptive_window_differentiator_test forcesim::estimator)
forcesim_add_test(render_test forcesim::render)
forcesim_add_test(eog_exactness_test forcesim::session forcesim::robot)
forcesim_add_test(eog_constraint_exactness_test forcesim::app forcesim::grading)
forcesim_add_test(eog_model_test forcesim::estimator forcesim::robot)
# It interposes malloc to count heap allocations, which AddressSanitizer's own malloc forbids: it
# runs in the default build only.
if(NOT FORCESIM_SANITIZE AND NOT FORCESIM_FUZZ)
  forcesim_add_test(allocation_test forcesim::session)
endif()
forcesim_add_test(robot_config_test forcesim::robot forcesim::grading)
forcesim_add_test(session_test forcesim::session)
forcesim_add_test(architecture_test)
forcesim_add_test(transmission_test forcesim::actuation forcesim::robot)
forcesim_add_test(brushless_motor_test forcesim::actuation forcesim::robot)
forcesim_add_test(motor_plant_test forcesim::sim forcesim::robot)
forcesim_add_test(joint_space_inertia_test forcesim::estimator forcesim::sim forcesim::robot)
forcesim_add_test(motor_decoupling_test forcesim::board forcesim::sim forcesim::robot)
forcesim_add_test(position_law_test forcesim::session)
forcesim_add_test(joint_pd_test forcesim::session)
forcesim_add_test(impedance_law_test forcesim::session)
forcesim_add_test(control_observer_test forcesim::experiment_observers forcesim::app)
forcesim_add_test(stiffness_test forcesim::experiment_observers forcesim::app)
forcesim_add_test(sweep_test forcesim::app forcesim::recording)
forcesim_add_test(experiments_test forcesim::experiment_observers forcesim::app)
add_dependencies(sweep_test icub_forcesim_run)  # it runs a printed command
forcesim_add_test(runner_stop_test forcesim::app forcesim::recording)
add_dependencies(runner_stop_test icub_forcesim_run)  # it signals the program
forcesim_add_test(command_line_test)
target_include_directories(command_line_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(command_line_test icub_forcesim_run)  # it runs the program
forcesim_add_test(torque_law_test forcesim::session)
forcesim_add_test(gravity_compensator_test forcesim::controllers forcesim::sim forcesim::robot)
forcesim_add_test(contact_detection_test forcesim::experiment_observers forcesim::app)
forcesim_add_test(eog_identities_test forcesim::session)
forcesim_add_test(eog_noise_test forcesim::app)
forcesim_add_test(estimate_grading_test forcesim::grading forcesim::app forcesim::recording)
forcesim_add_test(offline_estimation_test forcesim::offline forcesim::app)
forcesim_add_test(yarp_dumper_log_test forcesim::offline forcesim::app forcesim::recording yaml-cpp)
forcesim_add_test(whole_body_estimator_test forcesim::session)
forcesim_add_test(video_overlays_test forcesim::video forcesim::robot)

add_subdirectory(fuzz)
