# Grading: the estimates against the simulator's truth tick by tick, in the thesis' units and
# layout (Table 4.1), and the sensor statistics.
add_library(forcesim_grading estimate_grading.cc fault_grading_observer.cc grading_observer.cc input_flags_observer.cc
  sensor_statistics_observer.cc)
add_library(forcesim::grading ALIAS forcesim_grading)
target_link_libraries(forcesim_grading PUBLIC forcesim::observer forcesim::robot)
forcesim_export(forcesim_grading grading)
