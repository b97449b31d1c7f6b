# Recording: the run's streams as CSV (each writer on a thread of its own) and their reader, or
# as one MATLAB v7.3 file through HDF5 (run_log.h),
# sensors.yaml, the progress lines.
add_library(forcesim_recording csv_writer.cc csv_reader.cc run_recorder.cc sensor_log_description.cc csv_observer.cc
  progress_observer.cc input_flags_recorder.cc mat_file.cc mat_channels.cc mat_table_writer.cc run_log.cc)
add_library(forcesim::recording ALIAS forcesim_recording)
target_link_libraries(forcesim_recording PUBLIC forcesim::grading Threads::Threads PRIVATE csv yaml-cpp PkgConfig::HDF5 ZLIB::ZLIB)
forcesim_export(forcesim_recording recording)
