// Ideal (noise-free) sensor readings from MuJoCo's state after mj_step2: F/T in the
// sensor's own convention, IMU in its frame, encoders, tactile skin.
#pragma once

#include <mujoco/mujoco.h>

#include <vector>

#include "sim/push.h"
#include "sim/robot_layout.h"
#include "sim/sensor_frame.h"

namespace forcesim::sim {

// Fills frame.ft, frame.imu and frame.joint_positions (from qpos_at_t, the state the
// sensors describe). frame.skin is left to ReadTactileSkin. Allocation-free when frame
// was sized by SizeSensorFrame.
void ReadIdealSensors(const mjData* d, const RobotLayout& layout, const mjtNum* qpos_at_t, sensors::SensorFrame& frame);

// The skin: for each robot link touched (contacts with anything, and pushes marked as
// sensed), the centroid of its contact points in the link frame and their number.
void ReadTactileSkin(const mjModel* m, const mjData* d, const RobotLayout& layout,
                     const std::vector<ResolvedPush>& active_pushes, std::vector<sensors::SkinContact>& skin);

void SizeSensorFrame(const RobotLayout& layout, sensors::SensorFrame& frame);
// The frame's time, and every channel's sample time, set to `time` (all received this tick);
// sampled_at.motors sized like motor_positions beforehand.
void StampSensorFrame(double time, sensors::SensorFrame& frame);

}  // namespace forcesim::sim
