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
  motor_plant.cc
  external_ft_sensor.cc
  joint_torque_sensor.cc
)
add_library(forcesim::sim ALIAS forcesim_sim)

# The actuation's parameters and algebra without MuJoCo (transmissions, motor electrics): the
# plant is built from them here and the controllers' nominal models in controllers/.
add_library(forcesim_actuation transmission.cc brushless_motor.cc)
add_library(forcesim::actuation ALIAS forcesim_actuation)
target_include_directories(forcesim_actuation PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(forcesim_actuation PUBLIC Eigen3::Eigen)
target_include_directories(forcesim_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(forcesim_sim PUBLIC forcesim::mujoco forcesim::spatial forcesim::actuation Eigen3::Eigen)
target_link_libraries(forcesim_sim PRIVATE PkgConfig::OSMESA PkgConfig::LIBAV PkgConfig::PNG)
target_compile_definitions(forcesim_sim PUBLIC FORCESIM_MODELS_DIR="${FORCESIM_MODELS_DIR}")
