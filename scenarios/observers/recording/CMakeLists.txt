# Recording: the run's CSV streams (each writer on a thread of its own) and their reader,
# sensors.yaml, the progress lines.
add_library(forcesim_recording csv_writer.cc csv_reader.cc run_recorder.cc sensor_log_description.cc csv_observer.cc
  progress_observer.cc)
add_library(forcesim::recording ALIAS forcesim_recording)
target_link_libraries(forcesim_recording PUBLIC forcesim::grading Threads::Threads PRIVATE csv yaml-cpp)
forcesim_export(forcesim_recording recording)
