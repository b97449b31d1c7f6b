# The estimator on a recorded sensor log instead of the simulator: the runner's sensors.csv (and
# skin.csv, sensors.yaml), iCub's yarpdatadumper folders or MAT v7.3 logs (run.mat, the lab's
# YarpRobotLoggerDevice files); estimates, Table 4.1 and plots.
add_library(forcesim_offline offline_estimation.cc offline_setup.cc yarp_dumper_log.cc yarp_joint_data.cc ft_offset_window.cc mat_log.cc reference_comparison.cc)
add_library(forcesim::offline ALIAS forcesim_offline)
forcesim_export(forcesim_offline offline)
target_link_libraries(forcesim_offline PUBLIC forcesim::robot forcesim::estimator
  PRIVATE forcesim::session forcesim::grading forcesim::recording forcesim::plots yaml-cpp PkgConfig::HDF5)
