# GoogleTest suite, one folder per source folder (tests/<folder>/<name>.cc tests <folder>/), and
# integration/ for what crosses the layers: exactness against MuJoCo, the thesis' experiments,
# the architecture. `ctest --test-dir build` runs everything; `-L <label>` one kind:
#   unit          one component, no whole run (all of them in well under a minute)
#   system        whole runs, the program, offline mode, sweeps
#   exactness     the estimator against the simulator's truth and independent solvers
#   experiment    the thesis' experiments and the noise tables
#   architecture  the layers, the function lengths, allocation-free ticks
#   fuzz          the fuzz corpora replayed
#   docs          the generated references are up to date
find_package(GTest REQUIRED)
include(GoogleTest)

# Sanitized builds run several times slower: their timeouts grow with them.
set(FORCESIM_TEST_TIMEOUT_SCALE 1)
if(FORCESIM_SANITIZE OR FORCESIM_FUZZ)
  set(FORCESIM_TEST_TIMEOUT_SCALE 10)
endif()

# forcesim_add_test(<folder>/<name> LABEL <label> TIMEOUT <s> LINKS <targets...>): one executable
# from tests/<folder>/<name>.cc, its tests discovered, each given the label and a timeout of
# about ten times its slowest test here (seconds, scaled for sanitized builds).
function(forcesim_add_test path)
  cmake_parse_arguments(T "" "LABEL;TIMEOUT" "LINKS" ${ARGN})
  get_filename_component(name ${path} NAME)
  add_executable(${name} ${path}.cc)
  target_link_libraries(${name} PRIVATE ${T_LINKS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    FORCESIM_MODELS_DIR="${FORCESIM_MODELS_DIR}"
    FORCESIM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    FORCESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FORCESIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
  math(EXPR timeout "${T_TIMEOUT} * ${FORCESIM_TEST_TIMEOUT_SCALE}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${T_LABEL} TIMEOUT ${timeout})
endfunction()

# estimator/
forcesim_add_test(estimator/adaptive_window_differentiator_test LABEL unit TIMEOUT 20 LINKS forcesim::estimator)
forcesim_add_test(estimator/robot_description_test LABEL unit TIMEOUT 20 LINKS forcesim::estimator)
forcesim_add_test(estimator/eog_model_test LABEL unit TIMEOUT 20 LINKS forcesim::estimator forcesim::robot)
forcesim_add_test(estimator/joint_space_inertia_test LABEL unit TIMEOUT 20
  LINKS forcesim::estimator forcesim::sim forcesim::robot)
forcesim_add_test(estimator/whole_body_estimator_test LABEL unit TIMEOUT 20 LINKS forcesim::estimator forcesim::robot)
forcesim_add_test(estimator/low_pass_front_end_test LABEL unit TIMEOUT 20 LINKS forcesim::estimator forcesim::robot)
forcesim_add_test(estimator/estimation_loop_test LABEL unit TIMEOUT 20 LINKS forcesim::estimator forcesim::robot)
forcesim_add_test(estimator/ft_prediction_test LABEL unit TIMEOUT 20 LINKS forcesim::estimator forcesim::robot)

# sim/
forcesim_add_test(sim/simulator_test LABEL unit TIMEOUT 20 LINKS forcesim::sim forcesim::controllers)
forcesim_add_test(sim/noise_model_test LABEL unit TIMEOUT 20 LINKS forcesim::sim)
forcesim_add_test(sim/sensor_faults_test LABEL unit TIMEOUT 20 LINKS forcesim::sim)
forcesim_add_test(sim/joint_torque_sensor_test LABEL unit TIMEOUT 20 LINKS forcesim::sim)
forcesim_add_test(sim/motor_plant_test LABEL unit TIMEOUT 20 LINKS forcesim::sim forcesim::robot)
forcesim_add_test(sim/transmission_test LABEL unit TIMEOUT 20 LINKS forcesim::actuation forcesim::robot)
forcesim_add_test(sim/brushless_motor_test LABEL unit TIMEOUT 20 LINKS forcesim::actuation forcesim::robot)
forcesim_add_test(sim/render/render_test LABEL unit TIMEOUT 30 LINKS forcesim::render)

# controllers/ (the laws in closed loop: on a session)
forcesim_add_test(controllers/joint_pd_test LABEL unit TIMEOUT 20 LINKS forcesim::controllers forcesim::session)
forcesim_add_test(controllers/position_law_test LABEL unit TIMEOUT 20 LINKS forcesim::controllers forcesim::session)
forcesim_add_test(controllers/impedance_law_test LABEL unit TIMEOUT 20 LINKS forcesim::controllers forcesim::session)
forcesim_add_test(controllers/torque_law_test LABEL unit TIMEOUT 20 LINKS forcesim::controllers forcesim::session)
forcesim_add_test(controllers/gravity_compensator_test LABEL unit TIMEOUT 20
  LINKS forcesim::controllers forcesim::sim forcesim::robot)
forcesim_add_test(controllers/board/motor_decoupling_test LABEL unit TIMEOUT 20
  LINKS forcesim::board forcesim::sim forcesim::robot)

# models/
forcesim_add_test(models/robot_config/robot_config_test LABEL unit TIMEOUT 20 LINKS forcesim::robot forcesim::grading)
# today's robots: their static F/T against KDL, standing, the README's repairs
forcesim_add_test(models/tools/robots_test LABEL system TIMEOUT 60
  LINKS forcesim::models_tools forcesim::robot forcesim::sim forcesim::session forcesim::kdl)
forcesim_add_test(models/tools/model_consistency_test LABEL system TIMEOUT 20
  LINKS forcesim::models_tools forcesim::robot forcesim::sim)

# scenarios/
forcesim_add_test(scenarios/config/scenario_test LABEL unit TIMEOUT 60
  LINKS forcesim::scenario_config forcesim::app forcesim::video)
forcesim_add_test(scenarios/config/scenario_schema_test LABEL docs TIMEOUT 30 LINKS forcesim::scenario_config)
forcesim_add_test(scenarios/session/session_test LABEL unit TIMEOUT 20 LINKS forcesim::session)
forcesim_add_test(scenarios/observers/grading/estimate_grading_test LABEL system TIMEOUT 20
  LINKS forcesim::grading forcesim::app forcesim::recording)
forcesim_add_test(scenarios/observers/recording/csv_writer_test LABEL unit TIMEOUT 20 LINKS forcesim::recording)
forcesim_add_test(scenarios/observers/recording/mat_channels_test LABEL unit TIMEOUT 20 LINKS forcesim::recording)
forcesim_add_test(scenarios/observers/recording/run_log_test LABEL system TIMEOUT 120
  LINKS forcesim::recording forcesim::app PkgConfig::MATIO)
add_dependencies(run_log_test icub_forcesim_run)
forcesim_add_test(scenarios/observers/plots/plot_decimation_test LABEL unit TIMEOUT 20
  LINKS forcesim::plots forcesim::app)
forcesim_add_test(scenarios/observers/plots/gnuplot_jobs_test LABEL unit TIMEOUT 20 LINKS forcesim::plots)
forcesim_add_test(scenarios/observers/experiments/control_observer_test LABEL system TIMEOUT 20
  LINKS forcesim::experiment_observers forcesim::app)
forcesim_add_test(scenarios/observers/experiments/stiffness_test LABEL system TIMEOUT 20
  LINKS forcesim::experiment_observers forcesim::app)
forcesim_add_test(scenarios/observers/experiments/contact_detection_test LABEL system TIMEOUT 20
  LINKS forcesim::experiment_observers forcesim::app)
forcesim_add_test(scenarios/observers/video/video_overlays_test LABEL unit TIMEOUT 20
  LINKS forcesim::video forcesim::robot)
forcesim_add_test(scenarios/offline/offline_estimation_test LABEL system TIMEOUT 60
  LINKS forcesim::offline forcesim::app yaml-cpp)
forcesim_add_test(scenarios/offline/yarp_joint_data_test LABEL unit TIMEOUT 20 LINKS forcesim::offline)
forcesim_add_test(scenarios/offline/yarp_dumper_log_test LABEL system TIMEOUT 90
  LINKS forcesim::offline forcesim::app forcesim::recording yaml-cpp)
# these run the program: built first
forcesim_add_test(scenarios/app/command_line_test LABEL system TIMEOUT 30)
forcesim_add_test(scenarios/app/runner_stop_test LABEL system TIMEOUT 60 LINKS forcesim::app forcesim::recording)
forcesim_add_test(scenarios/app/sensor_fault_run_test LABEL system TIMEOUT 60 LINKS forcesim::app forcesim::recording)
forcesim_add_test(scenarios/app/sweep_test LABEL system TIMEOUT 60 LINKS forcesim::app forcesim::recording)
add_dependencies(command_line_test icub_forcesim_run)
add_dependencies(runner_stop_test icub_forcesim_run)
add_dependencies(sweep_test icub_forcesim_run)

# integration/: across the layers
forcesim_add_test(integration/eog_exactness_test LABEL exactness TIMEOUT 20 LINKS forcesim::session forcesim::robot)
forcesim_add_test(integration/eog_constraint_exactness_test LABEL exactness TIMEOUT 20
  LINKS forcesim::app forcesim::grading)
forcesim_add_test(integration/eog_identities_test LABEL exactness TIMEOUT 20 LINKS forcesim::session)
# MuJoCo's URDF importer and KDL only: no project code reads the files there
forcesim_add_test(integration/independent_importers_test LABEL exactness TIMEOUT 20
  LINKS forcesim::mujoco forcesim::kdl Eigen3::Eigen)
forcesim_add_test(integration/experiments_test LABEL experiment TIMEOUT 60
  LINKS forcesim::experiment_observers forcesim::app)
forcesim_add_test(integration/eog_noise_test LABEL experiment TIMEOUT 30 LINKS forcesim::app)
forcesim_add_test(integration/architecture_test LABEL architecture TIMEOUT 20)
# It interposes malloc to count heap allocations, which AddressSanitizer's own malloc forbids: it
# runs in the default build only.
if(NOT FORCESIM_SANITIZE AND NOT FORCESIM_FUZZ)
  forcesim_add_test(integration/allocation_test LABEL architecture TIMEOUT 20 LINKS forcesim::session)
endif()

# Scripts run by ctest: Debian's python3 (with python3-yaml and python3-jsonschema) and
# universal-ctags, from scripts/debian_packages.txt. /usr/bin first: a user's own python3 on PATH
# (pyenv, conda) lacks Debian's modules.
find_program(FORCESIM_PYTHON3 python3 HINTS /usr/bin REQUIRED)
add_test(NAME ScenarioSchema.ShippedScenariosValidateAgainstTheJsonSchema
  COMMAND ${FORCESIM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/config/scenario_schema_validation_test.py
          ${PROJECT_SOURCE_DIR})
set_tests_properties(ScenarioSchema.ShippedScenariosValidateAgainstTheJsonSchema PROPERTIES LABELS docs TIMEOUT 60)
add_test(NAME Architecture.NoFunctionOutsideTestsIsLongerThan80Lines
  COMMAND ${FORCESIM_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/function_lengths.py --check --max 80
          --root ${PROJECT_SOURCE_DIR})
set_tests_properties(Architecture.NoFunctionOutsideTestsIsLongerThan80Lines PROPERTIES LABELS architecture TIMEOUT 60)

add_test(NAME DeriveUrdf.RepairsWhatASimulatorCannotTakeAndReportsIt
  COMMAND ${FORCESIM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/models/tools/derive_urdf_test.py
          ${PROJECT_SOURCE_DIR}/models/tools/derive_urdf.py $<TARGET_FILE:forcesim_urdf_to_mjcf>
          ${CMAKE_CURRENT_BINARY_DIR}/derive_urdf_scratch)
set_tests_properties(DeriveUrdf.RepairsWhatASimulatorCannotTakeAndReportsIt PROPERTIES LABELS unit TIMEOUT 60)

add_test(NAME RunLog.RunMatReadsAsRobotLogVisualizerReadsItsLogs
  COMMAND ${FORCESIM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/observers/recording/run_mat_h5py_test.py
          $<TARGET_FILE:icub_forcesim_run> ${CMAKE_CURRENT_BINARY_DIR}/run_mat_h5py_scratch)
set_tests_properties(RunLog.RunMatReadsAsRobotLogVisualizerReadsItsLogs PROPERTIES LABELS system TIMEOUT 120)

add_test(NAME OfflineEstimation.MatLogsGiveTheEstimatesOfTheirCsv
  COMMAND ${FORCESIM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/offline/mat_log_test.py
          $<TARGET_FILE:icub_forcesim_run> ${CMAKE_CURRENT_BINARY_DIR}/mat_log_scratch)
set_tests_properties(OfflineEstimation.MatLogsGiveTheEstimatesOfTheirCsv PROPERTIES LABELS system TIMEOUT 180)

add_test(NAME Sweep.InterruptedAndResumedThroughGnuParallelGivesTheSameTable
  COMMAND ${FORCESIM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/app/sweep_resume_test.py
          $<TARGET_FILE:icub_forcesim_run> ${CMAKE_CURRENT_BINARY_DIR}/sweep_resume_scratch)
set_tests_properties(Sweep.InterruptedAndResumedThroughGnuParallelGivesTheSameTable PROPERTIES LABELS system TIMEOUT 180)

# A real single-node Slurm on this machine, when slurm-wlm and munge are installed and ctest runs
# as root (else skipped: status 77).
add_test(NAME Sweep.RunsAsASlurmArrayJob COMMAND ${PROJECT_SOURCE_DIR}/scripts/slurm_sweep.sh $<TARGET_FILE:icub_forcesim_run>)
set_tests_properties(Sweep.RunsAsASlurmArrayJob PROPERTIES LABELS system TIMEOUT 180 SKIP_RETURN_CODE 77)

# The Python module (python/) through pytest: against the command line and the truth.
if(FORCESIM_BUILD_PYTHON)
  add_test(NAME Python.SessionAgainstTheCommandLineAndTheTruth
    COMMAND ${FORCESIM_PYTHON3} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(Python.SessionAgainstTheCommandLineAndTheTruth PROPERTIES LABELS system TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;FORCESIM_SOURCE_DIR=${PROJECT_SOURCE_DIR};FORCESIM_BINARY_DIR=${PROJECT_BINARY_DIR}")
endif()

# The installation: staged, consumed by a project of its own through find_package, moved, run.
add_test(NAME Install.ConsumedMovedAndRun COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(Install.ConsumedMovedAndRun PROPERTIES LABELS system TIMEOUT 300)

add_subdirectory(fuzz)
