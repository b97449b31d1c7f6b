# yaml-language-server: $schema=scenario.schema.json
# The thesis' model-validation experiment (Sect. 4.3.2.1, Table 4.1, Fig. 4.10) in simulation:
# iCub on its pole performs iCub's yoga demo, the thesis' sensors (noise: realistic); the estimator
# predicts the four F/T readings from the model alone and the summary prints predicted minus
# measured, per axis and limb, beside the thesis' numbers.
#
# The motion is robotology's demoYoga (icub-basic-demos, demoYoga/app/conf/yoga.ini and yoga/*.ini):
# five postures per part, visited in turn, each reached in `time 3` s (the demo sets every joint's
# speed to its distance over 3 s; the boards' trajectory generator makes the move minimum-jerk, as
# `waypoints` does here), twice. Degrees in the files, radians here. The arms' and legs' postures
# are the same left and right. Two changes, where this model's joint limits are narrower than the
# robot's: hip roll 35 -> 15 deg (the URDF stops it at 17 deg) and neck pitch 30.01 -> 29.5 deg (30).
# The torso's entries are under half a degree. The eyes and fingers are rigid here.
#
# The position loops: the arms, legs and torso with iCubGenova01's position PIDs (robots-configuration
# robots-icebox/iCubGenova01/hardware/motorControl/icub_left_arm.xml, icub_left_leg.xml,
# icub_torso.xml: the thesis-era robot), which the 2010 boards ran on the joint encoders in ticks,
# PWM = (kp e + kd de + ki sum e) >> shift at 1 kHz. Converted to joint torque through the encoder
# (11.375 ticks/deg = 651.9 ticks/rad) and the motor's stall torque per PWM unit, c = k_t N / (h R)
# (0.1857 N m per unit for the shoulder-pitch motor, 0.1017 for the RBE-01210s; robot.yaml):
#   kp [N m/rad] = kp / 2^shift x 651.9 x c;  ki [N m/(rad s)] = ki / 2^shift x 651.9 x 1000 x c;
#   kd [N m s/rad] = kd / 2^shift x 0.6519 x c;  integral_limit = maxInt x c.
# Shoulder pitch, roll, elbow, legs, torso: kp 32000, ki 60, shift 13 (shoulders kd 50, elbow 20,
# legs 100 -> under 0.001: left out; torso kd 6000 -> 0.049), maxInt 800 (torso 1333); shoulder yaw
# kp 10000, ki 10. The firmware clamps the integral at maxInt after the shift, in PWM units. The
# coupled shoulder and torso are converted joint by joint with the motor each joint's board
# channel drives: an approximation. Neck and wrists: brushed motors whose constants no source
# gives (robot.yaml's stand-in), so their gains cannot be converted; the joint PD below (no source).
name: yoga_realistic
scene: icub_mjcf/icub.xml      # the robot alone: nothing to touch
duration: 30.5
trajectory_start: 0.5        # still at the start: the estimator calibrates its F/T offsets
noise: realistic
estimator:
  derivatives: differentiate   # adaptive-window least squares on the encoders, as on the robot
  kinematics: imu              # from the head IMU (its angular acceleration differentiated)
  period: 0.01                 # the real observer's 10 ms (icub-main wholeBodyTorqueObserver)
  # F/T offsets as the observer finds them: 10 samples at start-up, in the still pose (the
  # robot has settled from its keyframe by 0.4 s; the motion starts at 0.5 s)
  ft_offset_calibration: {start: 0.4, samples: 10}

controllers:
  - law: joint_pd
    groups: all
    gains: {kp: 60, kd: 2}
    joint_gains:
      torso: {kp: 259.0, kd: 0.049, ki: 485.6, integral_limit: 135.6}
      l_shoulder_pitch: {kp: 472.9, kd: 0, ki: 886.6, integral_limit: 148.6}
      r_shoulder_pitch: {kp: 472.9, kd: 0, ki: 886.6, integral_limit: 148.6}
      l_shoulder_roll: {kp: 259.0, kd: 0, ki: 485.6, integral_limit: 81.4}
      r_shoulder_roll: {kp: 259.0, kd: 0, ki: 485.6, integral_limit: 81.4}
      l_shoulder_yaw: {kp: 80.9, kd: 0, ki: 80.9, integral_limit: 81.4}
      r_shoulder_yaw: {kp: 80.9, kd: 0, ki: 80.9, integral_limit: 81.4}
      l_elbow: {kp: 259.0, kd: 0, ki: 485.6, integral_limit: 81.4}
      r_elbow: {kp: 259.0, kd: 0, ki: 485.6, integral_limit: 81.4}
      l_hip: {kp: 259.0, kd: 0, ki: 485.6, integral_limit: 81.4}
      r_hip: {kp: 259.0, kd: 0, ki: 485.6, integral_limit: 81.4}
      l_knee: {kp: 259.0, kd: 0, ki: 485.6, integral_limit: 81.4}
      r_knee: {kp: 259.0, kd: 0, ki: 485.6, integral_limit: 81.4}
      l_ankle: {kp: 259.0, kd: 0, ki: 485.6, integral_limit: 81.4}
      l_wrist: {kp: 5, kd: 0.05}
      r_ankle: {kp: 259.0, kd: 0, ki: 485.6, integral_limit: 81.4}
      r_wrist: {kp: 5, kd: 0.05}

# demoYoga's postures P0..P4 at 3, 6, 9, 12, 15 s after the start, then again (t in s from
# trajectory_start, q in rad)
trajectory:
  - {joint: l_shoulder_pitch, type: waypoints, points: [[3, -0.4496], [6, -0.4573], [9, -1.5708], [12, -0.0935], [15, -0.7472], [18, -0.4496], [21, -0.4573], [24, -1.5708], [27, -0.0935], [30, -0.7472]]}
  - {joint: l_shoulder_roll, type: waypoints, points: [[3, 0.3412], [6, 1.8403], [9, 0.3316], [12, 2.4740], [15, 0.4095], [18, 0.3412], [21, 1.8403], [24, 0.3316], [27, 2.4740], [30, 0.4095]]}
  - {joint: l_shoulder_yaw, type: waypoints, points: [[3, -0.0017], [6, 0.0017], [9, 0.2431], [12, -0.2377], [15, 0.0037], [18, -0.0017], [21, 0.0017], [24, 0.2431], [27, -0.2377], [30, 0.0037]]}
  - {joint: l_elbow, type: waypoints, points: [[3, 0.8842], [6, 0.1093], [9, 0.1079], [12, 0.1185], [15, 1.8139], [18, 0.8842], [21, 0.1093], [24, 0.1079], [27, 0.1185], [30, 1.8139]]}
  - {joint: l_wrist_prosup, type: waypoints, points: [[3, -0.0002], [6, -0.0003], [9, 0.8723], [12, -0.8725], [15, -0.6981], [18, -0.0002], [21, -0.0003], [24, 0.8723], [27, -0.8725], [30, -0.6981]]}
  - {joint: l_wrist_pitch, type: waypoints, points: [[3, 0.0003], [6, 0.0003], [9, 0.0003], [12, 0.0002], [15, -0.0002], [18, 0.0003], [21, 0.0003], [24, 0.0003], [27, 0.0002], [30, -0.0002]]}
  - {joint: l_wrist_yaw, type: waypoints, points: [[3, -0.0000], [6, -0.0000], [9, -0.0003], [12, -0.0003], [15, -0.0003], [18, -0.0000], [21, -0.0000], [24, -0.0003], [27, -0.0003], [30, -0.0003]]}
  - {joint: l_hip_pitch, type: waypoints, points: [[3, -0.0035], [6, -0.0035], [9, 1.5708], [12, 0.6109], [15, 1.5708], [18, -0.0035], [21, -0.0035], [24, 1.5708], [27, 0.6109], [30, 1.5708]]}
  - {joint: l_hip_roll, type: waypoints, points: [[3, 0.1745], [6, 0.1745], [9, -0.0094], [12, 0.2618], [15, 0.0000], [18, 0.1745], [21, 0.1745], [24, -0.0094], [27, 0.2618], [30, 0.0000]]}
  - {joint: l_hip_yaw, type: waypoints, points: [[3, 0.0035], [6, 0.0019], [9, 0.0003], [12, 0.0000], [15, 0.0000], [18, 0.0035], [21, 0.0019], [24, 0.0003], [27, 0.0000], [30, 0.0000]]}
  - {joint: l_knee, type: waypoints, points: [[3, 0.0016], [6, 0.0108], [9, 0.0000], [12, 0.0000], [15, -1.5708], [18, 0.0016], [21, 0.0108], [24, 0.0000], [27, 0.0000], [30, -1.5708]]}
  - {joint: l_ankle_pitch, type: waypoints, points: [[3, -0.0003], [6, -0.0003], [9, -0.0003], [12, 0.0000], [15, 0.0000], [18, -0.0003], [21, -0.0003], [24, -0.0003], [27, 0.0000], [30, 0.0000]]}
  - {joint: l_ankle_roll, type: waypoints, points: [[3, 0.0066], [6, 0.0066], [9, 0.0066], [12, 0.0000], [15, 0.0000], [18, 0.0066], [21, 0.0066], [24, 0.0066], [27, 0.0000], [30, 0.0000]]}
  - {joint: r_shoulder_pitch, type: waypoints, points: [[3, -0.4496], [6, -0.4573], [9, -1.5708], [12, -0.0935], [15, -0.7472], [18, -0.4496], [21, -0.4573], [24, -1.5708], [27, -0.0935], [30, -0.7472]]}
  - {joint: r_shoulder_roll, type: waypoints, points: [[3, 0.3412], [6, 1.8403], [9, 0.3316], [12, 2.4740], [15, 0.4095], [18, 0.3412], [21, 1.8403], [24, 0.3316], [27, 2.4740], [30, 0.4095]]}
  - {joint: r_shoulder_yaw, type: waypoints, points: [[3, -0.0017], [6, 0.0017], [9, 0.2431], [12, -0.2377], [15, 0.0037], [18, -0.0017], [21, 0.0017], [24, 0.2431], [27, -0.2377], [30, 0.0037]]}
  - {joint: r_elbow, type: waypoints, points: [[3, 0.8842], [6, 0.1093], [9, 0.1079], [12, 0.1185], [15, 1.8139], [18, 0.8842], [21, 0.1093], [24, 0.1079], [27, 0.1185], [30, 1.8139]]}
  - {joint: r_wrist_prosup, type: waypoints, points: [[3, -0.0002], [6, -0.0003], [9, 0.8723], [12, -0.8725], [15, -0.6981], [18, -0.0002], [21, -0.0003], [24, 0.8723], [27, -0.8725], [30, -0.6981]]}
  - {joint: r_wrist_pitch, type: waypoints, points: [[3, 0.0003], [6, 0.0003], [9, 0.0003], [12, 0.0002], [15, -0.0002], [18, 0.0003], [21, 0.0003], [24, 0.0003], [27, 0.0002], [30, -0.0002]]}
  - {joint: r_wrist_yaw, type: waypoints, points: [[3, -0.0000], [6, -0.0000], [9, -0.0003], [12, -0.0003], [15, -0.0003], [18, -0.0000], [21, -0.0000], [24, -0.0003], [27, -0.0003], [30, -0.0003]]}
  - {joint: r_hip_pitch, type: waypoints, points: [[3, -0.0035], [6, -0.0035], [9, 1.5708], [12, 0.6109], [15, 1.5708], [18, -0.0035], [21, -0.0035], [24, 1.5708], [27, 0.6109], [30, 1.5708]]}
  - {joint: r_hip_roll, type: waypoints, points: [[3, 0.1745], [6, 0.1745], [9, -0.0094], [12, 0.2618], [15, 0.0000], [18, 0.1745], [21, 0.1745], [24, -0.0094], [27, 0.2618], [30, 0.0000]]}
  - {joint: r_hip_yaw, type: waypoints, points: [[3, 0.0035], [6, 0.0019], [9, 0.0003], [12, 0.0000], [15, 0.0000], [18, 0.0035], [21, 0.0019], [24, 0.0003], [27, 0.0000], [30, 0.0000]]}
  - {joint: r_knee, type: waypoints, points: [[3, 0.0016], [6, 0.0108], [9, 0.0000], [12, 0.0000], [15, -1.5708], [18, 0.0016], [21, 0.0108], [24, 0.0000], [27, 0.0000], [30, -1.5708]]}
  - {joint: r_ankle_pitch, type: waypoints, points: [[3, -0.0003], [6, -0.0003], [9, -0.0003], [12, 0.0000], [15, 0.0000], [18, -0.0003], [21, -0.0003], [24, -0.0003], [27, 0.0000], [30, 0.0000]]}
  - {joint: r_ankle_roll, type: waypoints, points: [[3, 0.0066], [6, 0.0066], [9, 0.0066], [12, 0.0000], [15, 0.0000], [18, 0.0066], [21, 0.0066], [24, 0.0066], [27, 0.0000], [30, 0.0000]]}
  - {joint: torso_yaw, type: waypoints, points: [[3, 0.0017], [6, 0.0033], [9, -0.0075], [12, -0.0075], [15, 0.0033], [18, 0.0017], [21, 0.0033], [24, -0.0075], [27, -0.0075], [30, 0.0033]]}
  - {joint: torso_roll, type: waypoints, points: [[3, 0.0000], [6, 0.0000], [9, 0.0000], [12, 0.0000], [15, 0.0000], [18, 0.0000], [21, 0.0000], [24, 0.0000], [27, 0.0000], [30, 0.0000]]}
  - {joint: torso_pitch, type: waypoints, points: [[3, -0.0012], [6, 0.0003], [9, -0.0042], [12, -0.0042], [15, 0.0051], [18, -0.0012], [21, 0.0003], [24, -0.0042], [27, -0.0042], [30, 0.0051]]}
  - {joint: neck_pitch, type: waypoints, points: [[3, -0.0000], [6, 0.5149], [9, -0.0000], [12, -0.0000], [15, -0.6807], [18, -0.0000], [21, 0.5149], [24, -0.0000], [27, -0.0000], [30, -0.6807]]}
  - {joint: neck_roll, type: waypoints, points: [[3, 0.0002], [6, 0.0003], [9, 0.0002], [12, 0.0002], [15, 0.0000], [18, 0.0002], [21, 0.0003], [24, 0.0002], [27, 0.0002], [30, 0.0000]]}
  - {joint: neck_yaw, type: waypoints, points: [[3, -0.0000], [6, 0.0000], [9, -0.0000], [12, -0.0000], [15, 0.0000], [18, -0.0000], [21, 0.0000], [24, -0.0000], [27, -0.0000], [30, 0.0000]]}

output:
  video: {width: 640, height: 480, fps: 30, camera_lookat: [0, 0, -0.3], camera_distance: 2.0}
