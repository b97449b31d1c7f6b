# Everything that only watches a run (RunObserver): it sees the session after each tick and writes
# its files and summary lines at the end. One target per role, each linking only those below it:
#   forcesim::observer     the interface and the six-axis statistics          (here)
#   forcesim::grading      estimates against the truth, Table 4.1              grading/
#   forcesim::recording    CSV streams and their reader, sensors.yaml          recording/
#   forcesim::plots        gnuplot scripts, their data and jobs                plots/
#   forcesim::experiment_observers  the thesis' experiments (control, stiffness, contacts)  experiments/
#   forcesim::video        the MP4 with force arrows (OSMesa, libav)           video/
add_library(forcesim_observer six_axis_statistics.cc)
add_library(forcesim::observer ALIAS forcesim_observer)
forcesim_export(forcesim_observer observer)
target_link_libraries(forcesim_observer PUBLIC forcesim::session Eigen3::Eigen)

add_subdirectory(grading)
add_subdirectory(recording)
add_subdirectory(plots)
add_subdirectory(experiments)
add_subdirectory(video)
