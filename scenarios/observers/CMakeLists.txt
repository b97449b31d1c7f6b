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
target_include_directories(forcesim_observer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(forcesim_observer PUBLIC forcesim::session Eigen3::Eigen)

add_library(forcesim_grading grading/estimate_grading.cc grading/grading_observer.cc
  grading/sensor_statistics_observer.cc)
add_library(forcesim::grading ALIAS forcesim_grading)
target_link_libraries(forcesim_grading PUBLIC forcesim::observer forcesim::robot)

# std::thread: each CSV writer writes on a thread of its own.
add_library(forcesim_recording recording/csv_writer.cc recording/csv_reader.cc recording/run_recorder.cc
  recording/sensor_log_description.cc recording/csv_observer.cc recording/progress_observer.cc)
add_library(forcesim::recording ALIAS forcesim_recording)
target_link_libraries(forcesim_recording PUBLIC forcesim::grading Threads::Threads PRIVATE csv yaml-cpp)

add_library(forcesim_plots plots/gnuplot_jobs.cc plots/plot_decimation.cc plots/run_plots.cc plots/plot_observer.cc)
add_library(forcesim::plots ALIAS forcesim_plots)
target_link_libraries(forcesim_plots PUBLIC forcesim::grading forcesim::recording)

# Boost.Math (header-only): Student's t quantiles for the stiffness fits' confidence intervals.
add_library(forcesim_experiment_observers experiments/control_observer.cc experiments/stiffness_observer.cc
  experiments/external_ft_observer.cc experiments/contact_detection_observer.cc
  experiments/limb_contact_observer.cc experiments/line_fit.cc)
add_library(forcesim::experiment_observers ALIAS forcesim_experiment_observers)
target_link_libraries(forcesim_experiment_observers PUBLIC forcesim::grading forcesim::recording forcesim::plots
  PRIVATE Boost::headers)

# std::thread: the video observer renders on a thread of its own.
add_library(forcesim_video video/video_overlays.cc video/video_observer.cc)
add_library(forcesim::video ALIAS forcesim_video)
target_link_libraries(forcesim_video PUBLIC forcesim::observer forcesim::render Threads::Threads
  PRIVATE PkgConfig::LIBAV)
