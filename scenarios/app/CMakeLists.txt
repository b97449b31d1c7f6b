# The application: a run (a session with the observers it asks for), sweeps of runs, and the
# command line (command_line.h) over them and offline mode; icub_forcesim_run is main.cc alone.
add_library(forcesim_app runner.cc sweep.cc command_line.cc)
add_library(forcesim::app ALIAS forcesim_app)
forcesim_export(forcesim_app app)
target_link_libraries(forcesim_app
  PUBLIC forcesim::session forcesim::observer
  PRIVATE forcesim::grading forcesim::recording forcesim::plots forcesim::experiment_observers forcesim::video
          forcesim::offline CLI11::CLI11 yaml-cpp)

add_executable(icub_forcesim_run main.cc)
target_link_libraries(icub_forcesim_run PRIVATE forcesim::app)
# where the manuals and the scripts run it from: build/scenarios/icub_forcesim_run
set_target_properties(icub_forcesim_run PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/scenarios)
