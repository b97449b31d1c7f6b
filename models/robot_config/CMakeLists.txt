# A robot's configuration as data (models/<robot>/robot.yaml), the YAML field reader that every
# input file of the project shares, and where the project's data files are found at run time.
add_library(forcesim_robot robot_config.cc data_files.cc yaml_schema.cc)
add_library(forcesim::robot ALIAS forcesim_robot)
forcesim_export(forcesim_robot robot)
target_link_libraries(forcesim_robot PUBLIC forcesim::estimator forcesim::actuation yaml-cpp Eigen3::Eigen
  PRIVATE ${CMAKE_DL_LIBS})
