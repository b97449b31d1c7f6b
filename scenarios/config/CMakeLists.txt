# A scenario file (YAML) read, checked against the scene and the robot configuration, and turned
# into the settings every other layer takes; the built-in default scenario is compiled in.
file(READ ${PROJECT_SOURCE_DIR}/scenarios/default.yaml FORCESIM_DEFAULT_SCENARIO_YAML)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/default.yaml)
configure_file(default_scenario_text.h.in
  ${CMAKE_CURRENT_BINARY_DIR}/generated/scenarios/config/default_scenario_text.h @ONLY)

add_library(forcesim_scenario_config scenario.cc scenario_schema.cc)
add_library(forcesim::scenario_config ALIAS forcesim_scenario_config)
forcesim_export(forcesim_scenario_config scenario_config)
target_include_directories(forcesim_scenario_config PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(forcesim_scenario_config
  PUBLIC forcesim::robot forcesim::sim forcesim::controllers forcesim::board forcesim::estimator
  PRIVATE yaml-cpp)
