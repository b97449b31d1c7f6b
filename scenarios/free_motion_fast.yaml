# yaml-language-server: $schema=scenario.schema.json
# A harder free motion than iCub's yoga demo (scenarios/yoga_realistic.yaml): iCub on its pole
# moves all its limbs along sines of 0.15-0.5 Hz without a pause (up to 54 deg/s and 170 deg/s^2;
# the demo's minimum-jerk moves reach similar peaks but come to rest at every posture), on the
# thesis' sensors (noise: realistic). The estimator
# predicts the four F/T readings from the model alone and the summary prints predicted minus
# measured, per axis and limb, beside the thesis' Table 4.1. The model-error sweeps
# (scenarios/sweeps/model_error_*.yaml) run on it. Motion: no source (chosen to stress the
# differentiators).
name: free_motion_fast
scene: icub_mjcf/icub.xml      # the robot alone: nothing to touch
duration: 8.0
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
      torso: {kp: 400, kd: 8}
      l_hip: {kp: 150, kd: 4}
      r_hip: {kp: 150, kd: 4}
      l_knee: {kp: 150, kd: 4}
      r_knee: {kp: 150, kd: 4}
      l_wrist: {kp: 5, kd: 0.05}
      r_wrist: {kp: 5, kd: 0.05}

trajectory:
  - {joint: l_shoulder_pitch, type: sine, amplitude: 0.4, frequency: 0.3}
  - {joint: r_shoulder_pitch, type: sine, amplitude: 0.4, frequency: 0.3, phase: 3.1416}
  - {joint: l_shoulder_roll, type: sine, amplitude: 0.25, frequency: 0.2, phase: 1.0}
  - {joint: r_shoulder_roll, type: sine, amplitude: 0.25, frequency: 0.2, phase: 2.0}
  - {joint: l_elbow, type: sine, amplitude: 0.35, frequency: 0.4}
  - {joint: r_elbow, type: sine, amplitude: 0.35, frequency: 0.4, phase: 1.5}
  - {joint: l_wrist_prosup, type: sine, amplitude: 0.3, frequency: 0.5}
  - {joint: r_wrist_prosup, type: sine, amplitude: 0.3, frequency: 0.5, phase: 1.0}
  - {joint: l_hip_pitch, type: sine, offset: 0.3, amplitude: 0.3, frequency: 0.25}
  - {joint: r_hip_pitch, type: sine, offset: 0.3, amplitude: 0.3, frequency: 0.25, phase: 3.1416}
  - {joint: l_hip_roll, type: sine, offset: 0.15, amplitude: 0.1, frequency: 0.2}
  - {joint: r_hip_roll, type: sine, offset: 0.15, amplitude: 0.1, frequency: 0.2, phase: 1.0}
  - {joint: l_knee, type: sine, offset: -0.5, amplitude: 0.35, frequency: 0.3}
  - {joint: r_knee, type: sine, offset: -0.5, amplitude: 0.35, frequency: 0.3, phase: 2.0}
  - {joint: l_ankle_pitch, type: sine, amplitude: 0.2, frequency: 0.4}
  - {joint: r_ankle_pitch, type: sine, amplitude: 0.2, frequency: 0.4, phase: 1.0}
  - {joint: torso_yaw, type: sine, amplitude: 0.2, frequency: 0.15}
  - {joint: neck_pitch, type: sine, amplitude: 0.2, frequency: 0.3}

output:
  video: {width: 640, height: 480, fps: 30, camera_lookat: [0, 0, -0.3], camera_distance: 2.0}
