# ergoCub SN001 as data: what the estimator, the controllers and the runner need beyond its
# URDF and MJCF (models/robot_config/robot_config.h). Paths are relative to this file.
name: ergocub_sn001

estimator_urdf: ../ergocub_sn001_urdf/model.urdf

# The IMU the robot's own estimator reads: the waist's (robots-configuration
# ergoCubSN001/estimators/wholebodydynamics.xml, imuFrameName waist_imu_0).
imu_frame: waist_imu_0
base_link: root_link

# The 8 F/T sensors: Table 4.1's rows (arms, legs), then front and rear under each foot.
ft_sensors:
  - {sensor: r_arm_ft, limb: right arm}
  - {sensor: l_arm_ft, limb: left arm}
  - {sensor: r_leg_ft, limb: right leg}
  - {sensor: l_leg_ft, limb: left leg}
  - {sensor: r_foot_front_ft, limb: right foot front}
  - {sensor: r_foot_rear_ft, limb: right foot rear}
  - {sensor: l_foot_front_ft, limb: left foot front}
  - {sensor: l_foot_rear_ft, limb: left foot rear}

# One unknown wrench per sub-graph, where the robot's own estimator puts it (wholebodydynamics.xml's
# defaultContactFrames): palms, thighs, each half of each foot, the root link.
default_contacts:
  - {link: l_hand_palm}
  - {link: r_hand_palm}
  - {link: l_upper_leg}
  - {link: r_upper_leg}
  - {link: l_foot_front}
  - {link: l_foot_rear}
  - {link: r_foot_front}
  - {link: r_foot_rear}
  - {link: root_link}

joint_groups:
  torso: [torso_roll, torso_pitch, torso_yaw]
  head: [neck_pitch, neck_roll, neck_yaw, camera_tilt]
  left_arm: [l_shoulder_pitch, l_shoulder_roll, l_shoulder_yaw, l_elbow, l_wrist_yaw, l_wrist_roll, l_wrist_pitch]
  right_arm: [r_shoulder_pitch, r_shoulder_roll, r_shoulder_yaw, r_elbow, r_wrist_yaw, r_wrist_roll, r_wrist_pitch]
  left_hand: [l_thumb_add, l_thumb_prox, l_thumb_dist, l_index_add, l_index_prox, l_index_dist, l_middle_prox,
              l_middle_dist, l_ring_prox, l_ring_dist, l_pinkie_prox, l_pinkie_dist]
  right_hand: [r_thumb_add, r_thumb_prox, r_thumb_dist, r_index_add, r_index_prox, r_index_dist, r_middle_prox,
               r_middle_dist, r_ring_prox, r_ring_dist, r_pinkie_prox, r_pinkie_dist]
  left_leg: [l_hip_pitch, l_hip_roll, l_hip_yaw, l_knee, l_ankle_pitch, l_ankle_roll]
  right_leg: [r_hip_pitch, r_hip_roll, r_hip_yaw, r_knee, r_ankle_pitch, r_ankle_roll]

# No motors. robots-configuration's ergoCubSN001/hardware (commit f3caa03) gives the gears
# (Gearbox_M2J 100 or 160 on torso, shoulders, elbows and legs, 392 on the wrists, 159 on the
# hands), the motors' part numbers (Moog C2900575, C2900576, C2900580; Faulhaber; brushed DC) and
# a torque constant kt, but no resistance, inductance or rotor inertia; its couplings are all
# identity (the parallel wrist's kinematics run in the firmware), and the fingers follow a
# nonlinear four-bar law of their two motors per finger group (ergocub-software
# couplingXCubHandMk5), which a linear transmission cannot carry. Ideal joint torques.
ideal_actuation: "NO SOURCE for ergoCub's motor constants (robots-configuration ergoCubSN001: gears, Moog part numbers and kt only; fingers coupled nonlinearly)"
