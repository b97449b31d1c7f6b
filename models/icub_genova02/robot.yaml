# iCubGenova02 (an iCub of the 2.x generation) as data: what the estimator, the controllers
# and the runner need beyond its URDF and MJCF (models/robot_config/robot_config.h). Paths are
# relative to this file.
name: icub_genova02

estimator_urdf: ../icub_genova02_urdf/model.urdf

# Kinematic sources: the head IMU (icub-models' head_imu_0 frame) for a free robot; the
# grounded link for a robot on its pole.
imu_frame: head_imu_0
base_link: root_link

# The 6 F/T sensors: the thesis' Table 4.1 rows (arms, legs), then the two under the feet.
ft_sensors:
  - {sensor: r_arm_ft, limb: right arm}
  - {sensor: l_arm_ft, limb: left arm}
  - {sensor: r_leg_ft, limb: right leg}
  - {sensor: l_leg_ft, limb: left leg}
  - {sensor: r_foot_ft, limb: right foot}
  - {sensor: l_foot_ft, limb: left foot}

# One unknown wrench per sub-graph where the skin reports no contact: the hands, the feet's
# soles, the legs between their two sensors at the thigh (as whole-body-estimators' iCub
# configurations place it) and the root link.
default_contacts:
  - {link: l_hand_dh_frame}
  - {link: r_hand_dh_frame}
  - {link: l_upper_leg}
  - {link: r_upper_leg}
  - {link: l_sole}
  - {link: r_sole}
  - {link: root_link}

# The control boards' parts.
joint_groups:
  torso: [torso_pitch, torso_roll, torso_yaw]
  head: [neck_pitch, neck_roll, neck_yaw]
  left_arm: [l_shoulder_pitch, l_shoulder_roll, l_shoulder_yaw, l_elbow, l_wrist_prosup, l_wrist_pitch, l_wrist_yaw]
  right_arm: [r_shoulder_pitch, r_shoulder_roll, r_shoulder_yaw, r_elbow, r_wrist_prosup, r_wrist_pitch, r_wrist_yaw]
  left_leg: [l_hip_pitch, l_hip_roll, l_hip_yaw, l_knee, l_ankle_pitch, l_ankle_roll]
  right_leg: [r_hip_pitch, r_hip_roll, r_hip_yaw, r_knee, r_ankle_pitch, r_ankle_roll]

# No motors: robots-configuration's iCubGenova02 files give motor and gearbox figures per
# board, but this project has not checked them against this URDF's joints, and the thesis'
# motor tables are for the 2010 robot. The joints have ideal torque motors.
ideal_actuation: "NO SOURCE checked: robots-configuration iCubGenova02 motor and coupling files not yet read into this configuration"
