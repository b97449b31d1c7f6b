# The robot's measurements as the robot's software receives them: one frame per tick (header-only,
# no MuJoCo), what the simulator produces and the controllers read.
add_library(forcesim_sensors INTERFACE)
add_library(forcesim::sensors ALIAS forcesim_sensors)
forcesim_export(forcesim_sensors sensors)
target_link_libraries(forcesim_sensors INTERFACE forcesim::spatial Eigen3::Eigen)

# The actuation's parameters and algebra without MuJoCo (transmissions, motor electrics): the
# plant is built from them here and the controllers' nominal models in controllers/.
add_library(forcesim_actuation transmission.cc brushless_motor.cc)
add_library(forcesim::actuation ALIAS forcesim_actuation)
forcesim_export(forcesim_actuation actuation)
target_link_libraries(forcesim_actuation PUBLIC Eigen3::Eigen)

# The MuJoCo side: scenes, the motor plant, sensor streams and ground truth (physics only; the
# off-screen renderer and the video writer are sim/render/).
add_library(forcesim_sim
  robot_layout.cc
  noise_model.cc
  sensor_faults.cc
  sensor_readout.cc
  ground_truth.cc
  simulator.cc
  motor_plant.cc
  external_ft_sensor.cc
  joint_torque_sensor.cc
)
add_library(forcesim::sim ALIAS forcesim_sim)
forcesim_export(forcesim_sim sim)
target_link_libraries(forcesim_sim PUBLIC forcesim::mujoco forcesim::sensors forcesim::actuation Eigen3::Eigen)

add_subdirectory(render)
