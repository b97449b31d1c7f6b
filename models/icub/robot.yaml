# iCub's configuration as data: everything the estimator, the controllers, the runner and the
# benchmarks need to know about this robot beyond its URDF and MJCF. Read by
# models/robot_config/robot_config.cc; names are checked against the estimator's URDF when it loads.
# Paths are relative to this file.
name: icub

# The estimator's own model of the robot (and offline mode's default).
estimator_urdf: ../icub_urdf/icub.urdf

# Kinematic sources (thesis Sect. 3.3.2): the head IMU's frame (a URDF link) for a free robot;
# the grounded link for a robot on its pole (fixed base).
imu_frame: imu_frame
base_link: root_link

# The proximal 6-axis F/T sensors, in the row order of the thesis' Table 4.1, with the limb
# label each row carries there; the graded tables print the thesis' own rows beside them.
thesis_robot: true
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

# ---------------------------------------------------------------------------------------------
# Actuation (thesis Sect. 5.1): brushless motors and their transmissions to the joints.
# Conventions (robots-configuration's *-mec.xml): q_j = M2J q_m with q_m the motor angles after
# the gearbox; motor shaft angle = gear_ratio * q_m. Every movable joint is in one transmission.
# Where a value has no source for that joint it says so; sim/README.md lists the same gaps.
motor_types:
  # Shoulder motor 1 (shoulder pitch side): thesis Table 5.1, column M1. The thesis gives no
  # inductance or static friction: L and the static friction are iCubGenova01's shoulder motor
  # (robots-configuration robots-icebox/iCubGenova01/hardware/motorSpecs/icub_left_arm.xml).
  # Supply 48 V: iCubGenova01. h = 33.25 duty/V: thesis Table 5.1; full scale 800: the
  # brushless boards (icub-firmware motorControllerDsp56f807; 800 / h = 24.1 V binds before the
  # supply does).
  rbe_shoulder_1:
    {resistance: 0.664, inductance: 0.32e-3, torque_constant: 0.0410, back_emf_constant: 0.0410,
     rotor_inertia: 9.2e-6, viscous_friction: 2.09e-6, static_friction: 0.015,
     supply_voltage: 48, duty_per_volt: 33.25, duty_full_scale: 800,
     source: "thesis Table 5.1 M1; L and static friction iCubGenova01 icub_left_arm.xml (shoulder); supply iCubGenova01; h Table 5.1; full scale 800 brushless boards"}
  # Kollmorgen RBE-01210 (thesis Table 6.1: shoulder, elbow, legs, torso): the electrical and
  # mechanical values of thesis Table 5.1, columns M2/M3; L and static friction iCubGenova01's
  # elbow motor (same R = 0.698 ohm and back-EMF 0.0236 V s/rad).
  rbe_01210:
    {resistance: 0.698, inductance: 0.28e-3, torque_constant: 0.0236, back_emf_constant: 0.0236,
     rotor_inertia: 9.2e-6, viscous_friction: 9.18e-7, static_friction: 0.012,
     supply_voltage: 48, duty_per_volt: 33.25, duty_full_scale: 800,
     source: "thesis Table 5.1 M2/M3 (RBE-01210, Table 6.1); L and static friction iCubGenova01 icub_left_arm.xml (elbow); supply iCubGenova01; h Table 5.1; full scale 800 brushless boards"}
  # Wrists, neck: the thesis-era robot has brushed Faulhaber motors with planetary gearboxes
  # there (thesis Sect. 2, Table 6.1) whose parameters no source gives; the issue's stand-in is
  # the RBE-01210 set through 100:1. NO SOURCE for these joints' motors.
  stand_in_no_source:
    {resistance: 0.698, inductance: 0.28e-3, torque_constant: 0.0236, back_emf_constant: 0.0236,
     rotor_inertia: 9.2e-6, viscous_friction: 9.18e-7, static_friction: 0.012,
     supply_voltage: 48, duty_per_volt: 33.25, duty_full_scale: 800,
     source: "NO SOURCE: brushed Faulhaber motors on the real robot; RBE-01210 values used as a stand-in"}

transmissions:
  # Shoulder cable differential, thesis eq. 5.42 (a = 40/65): M2J = [[1,0,0],[1,a,0],[0,-a,a]];
  # robots-configuration iCubLisboa01/hardware/mechanicals/left_arm-eb1-j0_3-mec.xml and
  # right_arm-eb3-j0_3-mec.xml. Three motors in the torso, 100:1 harmonic drives (CSD).
  - name: l_shoulder
    joints: [l_shoulder_pitch, l_shoulder_roll, l_shoulder_yaw]
    motor_types: [rbe_shoulder_1, rbe_01210, rbe_01210]
    motor_to_joint: [[1, 0, 0], [1, 0.6153846153846154, 0], [0, -0.6153846153846154, 0.6153846153846154]]
    gear_ratio: [100, 100, 100]
    source: "thesis eq. 5.42, a = 40/65; iCubLisboa01 left_arm-eb1-j0_3-mec.xml; gears thesis Table 5.1"
    # Measured on iCubGenova01's arms (2014), in place of the motor types' datasheet-style values
    # (iCubGenova01 motorSpecs MaxStaticFriction 0.015/0.012 N m, which no code reads): 2-10x less.
    static_friction: [0.00855, 0.00445, 0.0066]
    friction_source: "robotology/codyco-modules motorFrictionIdentification results/iCubGenova01/iCubGenova01_frictionParameters.ini (identified 2014-04-29, PWM = kt tau + kv dq + kc sign(dq)): Coulomb kc/kt, the mean of the positive and negative direction, at the motor output (motor space), /100 to the shaft; left arm 0.855, 0.445, 0.66 N m"
  - name: r_shoulder
    joints: [r_shoulder_pitch, r_shoulder_roll, r_shoulder_yaw]
    motor_types: [rbe_shoulder_1, rbe_01210, rbe_01210]
    motor_to_joint: [[1, 0, 0], [1, 0.6153846153846154, 0], [0, -0.6153846153846154, 0.6153846153846154]]
    gear_ratio: [100, 100, 100]
    source: "thesis eq. 5.42, a = 40/65; iCubLisboa01 right_arm-eb3-j0_3-mec.xml; gears thesis Table 5.1"
    static_friction: [0.0086, 0.0037, 0.00465]
    friction_source: "robotology/codyco-modules motorFrictionIdentification results/iCubGenova01/iCubGenova01_frictionParameters.ini (identified 2014-04-29, PWM = kt tau + kv dq + kc sign(dq)): Coulomb kc/kt, the mean of the positive and negative direction, at the motor output (motor space), /100 to the shaft; right arm 0.86, 0.37, 0.465 N m"
  # Torso differential, alpha = 22/80: iCubLisboa01/hardware/mechanicals/torso-eb5-j0_2-mec.xml,
  # rows in its AxisName order (torso_yaw, torso_roll, torso_pitch); Gearbox_M2J 100 (the file's
  # sign, -100, only sets the motors' positive direction).
  - name: torso
    joints: [torso_yaw, torso_roll, torso_pitch]
    motor_types: [rbe_01210, rbe_01210, rbe_01210]
    motor_to_joint: [[0.5, 0.5, 0], [-0.5, 0.5, 0], [0.275, 0.275, 0.55]]
    gear_ratio: [100, 100, 100]
    source: "iCubLisboa01 torso-eb5-j0_2-mec.xml (matrixM2J, Gearbox_M2J)"
  # Wrist pitch/yaw semi-differential (tendons): pitch = m1 + m2, yaw = m2 as the project's
  # reference notes give the rows; NO robotology file found for it. Gears: NO SOURCE (100:1 stand-in).
  - name: l_wrist
    joints: [l_wrist_pitch, l_wrist_yaw]
    motor_types: [stand_in_no_source, stand_in_no_source]
    motor_to_joint: [[1, 1], [0, 1]]
    gear_ratio: [100, 100]
    source: "semi-differential rows [1 1; 0 1]: NO robotology file; gears NO SOURCE"
  - name: r_wrist
    joints: [r_wrist_pitch, r_wrist_yaw]
    motor_types: [stand_in_no_source, stand_in_no_source]
    motor_to_joint: [[1, 1], [0, 1]]
    gear_ratio: [100, 100]
    source: "semi-differential rows [1 1; 0 1]: NO robotology file; gears NO SOURCE"

# Every other joint: one motor through a 100:1 harmonic drive (thesis Sect. 5.1: brushless
# motors with CSD harmonic drives "1:100 or bigger"; legs and torso 100:1).
single_joint_transmissions:
  # The elbows' friction measured on iCubGenova01 (codyco-modules, as the shoulders'): left
  # (0.39 + 0.61)/2, right (0.16 + 0.43)/2 N m at the joint.
  - joints: [l_elbow]
    motor_type: rbe_01210
    gear_ratio: 100
    source: "RBE-01210 with 100:1 CSD harmonic drive (thesis Sect. 5.1, Table 6.1)"
    static_friction: 0.0050
    friction_source: "robotology/codyco-modules motorFrictionIdentification results/iCubGenova01/iCubGenova01_frictionParameters.ini (2014-04-29): l_elbow Coulomb kc/kt 0.39/0.61 N m, mean /100 to the shaft"
  - joints: [r_elbow]
    motor_type: rbe_01210
    gear_ratio: 100
    source: "RBE-01210 with 100:1 CSD harmonic drive (thesis Sect. 5.1, Table 6.1)"
    static_friction: 0.00295
    friction_source: "robotology/codyco-modules motorFrictionIdentification results/iCubGenova01/iCubGenova01_frictionParameters.ini (2014-04-29): r_elbow Coulomb kc/kt 0.16/0.43 N m, mean /100 to the shaft"
  - joints: [l_hip_pitch, l_hip_roll, l_hip_yaw, l_knee, l_ankle_pitch, l_ankle_roll,
             r_hip_pitch, r_hip_roll, r_hip_yaw, r_knee, r_ankle_pitch, r_ankle_roll]
    motor_type: rbe_01210
    gear_ratio: 100
    source: "RBE-01210 with 100:1 CSD harmonic drive (thesis Sect. 5.1, Table 6.1)"
  - joints: [l_wrist_prosup, r_wrist_prosup, neck_pitch, neck_roll, neck_yaw]
    motor_type: stand_in_no_source
    gear_ratio: 100
    source: "NO SOURCE: brushed motors with planetary gearboxes (1:256-1:1024) on the real robot; 100:1 stand-in"
