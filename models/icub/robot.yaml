# iCub's configuration as data: everything the estimator, the controllers, the runner and the
# benchmarks need to know about this robot beyond its URDF and MJCF. Read by
# scenarios/robot_config.cc; names are checked against the estimator's URDF when it loads.
# Paths are relative to this file.
name: icub

# The estimator's own model of the robot (and offline mode's default).
estimator_urdf: ../icub_urdf/icub.urdf

# Kinematic sources (thesis Sect. 3.3.2): the head IMU's frame (a URDF link) for a free robot;
# the grounded link for a robot on its pole (fixed base).
imu_frame: imu_frame
base_link: root_link

# The proximal 6-axis F/T sensors, in the row order of the thesis' Table 4.1, with the limb
# label each row carries there.
ft_sensors:
  - {sensor: r_arm_ft, limb: right arm}
  - {sensor: l_arm_ft, limb: left arm}
  - {sensor: r_leg_ft, limb: right leg}
  - {sensor: l_leg_ft, limb: left leg}

# Where each sub-graph's unknown wrench sits when the skin reports no contact on it (thesis
# Sect. 4.2.2): the hands' and soles' frames; the central sub-graph's at the root_link origin,
# which for a fixed base is the pole's wrench on the robot.
default_contacts:
  - {link: l_hand_dh_frame, point: [0, 0, 0]}
  - {link: r_hand_dh_frame, point: [0, 0, 0]}
  - {link: l_sole, point: [0, 0, 0]}
  - {link: r_sole, point: [0, 0, 0]}
  - {link: root_link, point: [0, 0, 0]}

# The joints as iCub's control boards group them (one "part" each); every movable joint of
# the URDF is in exactly one group. Scenarios give a control law per group.
joint_groups:
  torso: [torso_pitch, torso_roll, torso_yaw]
  head: [neck_pitch, neck_roll, neck_yaw]
  left_arm: [l_shoulder_pitch, l_shoulder_roll, l_shoulder_yaw, l_elbow, l_wrist_prosup, l_wrist_pitch, l_wrist_yaw]
  right_arm: [r_shoulder_pitch, r_shoulder_roll, r_shoulder_yaw, r_elbow, r_wrist_prosup, r_wrist_pitch, r_wrist_yaw]
  left_leg: [l_hip_pitch, l_hip_roll, l_hip_yaw, l_knee, l_ankle_pitch, l_ankle_roll]
  right_leg: [r_hip_pitch, r_hip_roll, r_hip_yaw, r_knee, r_ankle_pitch, r_ankle_roll]
