# The MuJoCo side: scenes, sensor streams, ground truth, off-screen rendering and video.
add_library(forcesim_sim
  robot_layout.cc
  noise_model.cc
  sensor_readout.cc
  ground_truth.cc
  simulator.cc
  offscreen_renderer.cc
  video_writer.cc
  png_writer.cc
  transmission.cc
  brushless_motor.cc
  motor_plant.cc
)
add_library(forcesim::sim ALIAS forcesim_sim)
target_include_directories(forcesim_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(forcesim_sim PUBLIC forcesim::mujoco forcesim::spatial Eigen3::Eigen)
target_link_libraries(forcesim_sim PRIVATE PkgConfig::OSMESA PkgConfig::LIBAV PkgConfig::PNG)
target_compile_definitions(forcesim_sim PUBLIC FORCESIM_MODELS_DIR="${FORCESIM_MODELS_DIR}")
