# iCubGenova02 (an iCub of the 2.x generation) as data: what the estimator, the controllers
# and the runner need beyond its URDF and MJCF (models/robot_config/robot_config.h). Paths are
# relative to this file.
name: icub_genova02

estimator_urdf: ../icub_genova02_urdf/model.urdf

# Kinematic sources: the head IMU for a free robot (imu_frame, the frame the robot's own estimator
# reads: robots-configuration iCubGenova02/estimators/wholebodydynamics.xml, imuFrameName); the
# grounded link for a robot on its pole.
imu_frame: imu_frame
base_link: root_link

# The 6 F/T sensors: the thesis' Table 4.1 rows (arms, legs), then the two under the feet.
ft_sensors:
  - {sensor: r_arm_ft, limb: right arm}
  - {sensor: l_arm_ft, limb: left arm}
  - {sensor: r_leg_ft, limb: right leg}
  - {sensor: l_leg_ft, limb: left leg}
  - {sensor: r_foot_ft, limb: right foot}
  - {sensor: l_foot_ft, limb: left foot}

# One unknown wrench per sub-graph where the skin reports no contact, where the robot's own
# estimator puts it: wholebodydynamics.xml's defaultContactFrames (l_hand, r_hand, root_link,
# l_sole, r_sole, r_lower_leg, l_lower_leg, l_elbow_1, r_elbow_1; iDynTree takes the first of the
# list in each sub-graph, so the elbows are never used). The leg's sub-graph between its two
# sensors takes it at the shank: which link carries it decides the leg's joint torques when
# something touches the leg elsewhere (models/README.md).
default_contacts:
  - {link: l_hand}
  - {link: r_hand}
  - {link: l_lower_leg}
  - {link: r_lower_leg}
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

# ---------------------------------------------------------------------------------------------
# Actuation: robotology/robots-configuration iCubGenova02/hardware (commit f3caa03) gives the
# couplings, the gearboxes and the board types; it gives no motor's electrical or mechanical
# constants. Those are iCubGenova01's motorSpecs (robots-icebox/iCubGenova01/hardware/motorSpecs,
# commit 66f9bb8), the only iCub motor constants robotology publishes, as a stand-in.
# Conventions as models/icub/robot.yaml: q_j = M2J q_m, shaft angle = gear_ratio * q_m; a file's
# negative Gearbox_M2J only sets the motor's positive direction.
motor_types:
  # iCubGenova01 motorSpecs "Large" motor (torso Motor0-1, arm Motor0-2, every leg motor):
  # R 0.664 ohm, L 0.32 mH, back-EMF 0.04096648235185 V s/rad (= torque constant in SI), rotor
  # 8.47e-6 kg m^2, MaxStaticFriction 0.015 N m, ViscousDamping 1.995802986e-5 N m s/rad.
  # iCubGenova02's torso, shoulders, elbows and legs are brushless (2FOC boards, BLL_MOOG):
  # fullscalePWM 32000 (its *-mc.xml); supply 48 V as iCubGenova01, so 32000 / 48 duty per volt.
  large_stand_in:
    {resistance: 0.664, inductance: 0.32e-3, torque_constant: 0.04096648235185, back_emf_constant: 0.04096648235185,
     rotor_inertia: 8.47e-6, viscous_friction: 1.995802986e-5, static_friction: 0.015,
     supply_voltage: 48, duty_per_volt: 666.6666666666666, duty_full_scale: 32000,
     source: "iCubGenova01 motorSpecs Large (stand-in: iCubGenova02 has none); full scale iCubGenova02 2FOC fullscalePWM 32000; supply 48 V iCubGenova01"}
  # iCubGenova01 motorSpecs "Small" motor (torso Motor2, arm Motor3-7).
  small_stand_in:
    {resistance: 0.698, inductance: 0.28e-3, torque_constant: 0.0236, back_emf_constant: 0.0236,
     rotor_inertia: 5.15e-6, viscous_friction: 8.76625427e-6, static_friction: 0.012,
     supply_voltage: 48, duty_per_volt: 666.6666666666666, duty_full_scale: 32000,
     source: "iCubGenova01 motorSpecs Small (stand-in: iCubGenova02 has none); full scale iCubGenova02 2FOC fullscalePWM 32000; supply 48 V iCubGenova01"}
  # Neck and wrists: brushed DC motors (MC4PLUS and MC4 boards, DC and DC_FH) whose constants no
  # source gives: the Small motor's set as a stand-in. NO SOURCE.
  brushed_no_source:
    {resistance: 0.698, inductance: 0.28e-3, torque_constant: 0.0236, back_emf_constant: 0.0236,
     rotor_inertia: 5.15e-6, viscous_friction: 8.76625427e-6, static_friction: 0.012,
     supply_voltage: 48, duty_per_volt: 666.6666666666666, duty_full_scale: 32000,
     source: "NO SOURCE: brushed DC motors on the real robot; iCubGenova01 motorSpecs Small as a stand-in"}

transmissions:
  # Shoulder cable differential, a = 40/65: iCubGenova02 left_arm-eb1-j0_3-mec.xml and
  # right_arm-eb3-j0_3-mec.xml (matrixM2J; the file rounds a to 0.615), Gearbox_M2J 100.
  - name: l_shoulder
    joints: [l_shoulder_pitch, l_shoulder_roll, l_shoulder_yaw]
    motor_types: [large_stand_in, large_stand_in, large_stand_in]
    motor_to_joint: [[1, 0, 0], [1, 0.6153846153846154, 0], [0, -0.6153846153846154, 0.6153846153846154]]
    gear_ratio: [100, 100, 100]
    source: "iCubGenova02 left_arm-eb1-j0_3-mec.xml matrixM2J (a = 40/65), Gearbox_M2J 100"
  - name: r_shoulder
    joints: [r_shoulder_pitch, r_shoulder_roll, r_shoulder_yaw]
    motor_types: [large_stand_in, large_stand_in, large_stand_in]
    motor_to_joint: [[1, 0, 0], [1, 0.6153846153846154, 0], [0, -0.6153846153846154, 0.6153846153846154]]
    gear_ratio: [100, 100, 100]
    source: "iCubGenova02 right_arm-eb3-j0_3-mec.xml matrixM2J (a = 40/65), Gearbox_M2J -100"
  # Torso differential, alpha = 22/80, rows in the file's AxisName order (yaw, roll, pitch).
  # Which axis takes the Small motor (iCubGenova01's Motor2) is not said: the third, as listed.
  - name: torso
    joints: [torso_yaw, torso_roll, torso_pitch]
    motor_types: [large_stand_in, large_stand_in, small_stand_in]
    motor_to_joint: [[0.5, 0.5, 0], [-0.5, 0.5, 0], [0.275, 0.275, 0.55]]
    gear_ratio: [100, 100, 100]
    source: "iCubGenova02 torso-eb5-j0_2-mec.xml matrixM2J, Gearbox_M2J -100"
  # Neck pitch and roll, a differential: head-eb20-j0_1-mec.xml matrixM2J, Gearbox_M2J 161.68.
  - name: neck
    joints: [neck_pitch, neck_roll]
    motor_types: [brushed_no_source, brushed_no_source]
    motor_to_joint: [[0.5, -0.5], [0.5, 0.5]]
    gear_ratio: [161.68, 161.68]
    source: "iCubGenova02 head-eb20-j0_1-mec.xml matrixM2J, Gearbox_M2J 161.68"

# One motor per joint. Elbows and legs: Gearbox_M2J 100 (arm eb1/eb3, legs eb6-eb9 *-mec.xml);
# neck yaw: 100 (head-eb21-j2_5-mec.xml). Wrists: their file (left_arm-eb2-j4_15-mec.xml) says
# Gearbox_M2J 1 and no coupling (the MC4 boards read the joint's own encoder): the motor's
# gearhead and the wrist's tendon coupling have NO SOURCE; 100:1 stands in, uncoupled.
single_joint_transmissions:
  - joints: [l_elbow, r_elbow]
    motor_type: small_stand_in
    gear_ratio: 100
    source: "iCubGenova02 left_arm-eb1-j0_3-mec.xml / right_arm-eb3-j0_3-mec.xml Gearbox_M2J 100"
  - joints: [l_hip_pitch, l_hip_roll, l_hip_yaw, l_knee, l_ankle_pitch, l_ankle_roll,
             r_hip_pitch, r_hip_roll, r_hip_yaw, r_knee, r_ankle_pitch, r_ankle_roll]
    motor_type: large_stand_in
    gear_ratio: 100
    source: "iCubGenova02 left_leg-eb6/eb7, right_leg-eb8/eb9 *-mec.xml Gearbox_M2J 100, uncoupled"
  - joints: [neck_yaw]
    motor_type: brushed_no_source
    gear_ratio: 100
    source: "iCubGenova02 head-eb21-j2_5-mec.xml Gearbox_M2J 100"
  - joints: [l_wrist_prosup, l_wrist_pitch, l_wrist_yaw, r_wrist_prosup, r_wrist_pitch, r_wrist_yaw]
    motor_type: brushed_no_source
    gear_ratio: 100
    source: "NO SOURCE: the wrist's file gives Gearbox_M2J 1 (joint encoders); 100:1 stand-in"
