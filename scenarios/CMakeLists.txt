# Scenarios: the data a user edits (the scenario YAMLs, sweeps/, figures/) at this folder's top,
# the code in one folder per layer below, each its own target that links only the layers under it:
#   config/    the scenario file: schema, loading, --set overrides       forcesim::scenario_config
#   session/   the 1 kHz loop: simulator -> estimator -> controllers      forcesim::session
#   observers/ what watches a run: grading, recording, plots, video      forcesim::grading, ...
#   offline/   a recorded log in place of the simulator                   forcesim::offline
#   app/       the runner, sweeps and the command line                    forcesim::app, icub_forcesim_run
add_subdirectory(config)
add_subdirectory(session)
add_subdirectory(observers)
add_subdirectory(offline)
add_subdirectory(app)
