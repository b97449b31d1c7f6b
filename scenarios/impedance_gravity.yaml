# yaml-language-server: $schema=scenario.schema.json
# The thesis' Fig. 6.12 setting: the right arm in impedance control (eq. 5.37, 0.3 N m/deg) moves
# its shoulder pitch and elbow between two postures and holds each, on the thesis-era sensors and
# motors. The gravity compensator (eq. 6.5) feeds tau_hat_d; the torque integral (eq. 5.38) is off.
# scenarios/sweeps/gravity_integral.yaml runs it with and without each; the summary's
# q_final_error_deg is the steady-state error. Gains: as scenarios/impedance_right_arm.yaml (its
# header gives their sources and gaps).
name: impedance_gravity
scene: icub_mjcf/scene.xml
duration: 12.0
noise: icub_2010
estimator: {period: 0.01}
gravity_compensation: {period: 0.01}
decoupling: {load_torque: true}

controllers:
  - law: impedance
    groups: [r_shoulder_pitch, r_shoulder_roll, r_shoulder_yaw, r_elbow]
    gains: {stiffness: 17.2, damping: 2.86, inertia: 0.05, gravity_compensation: 1, ki: 0, integral_limit: 2}
  - law: position
    groups: [torso, head, left_arm, left_leg, right_leg, r_wrist_prosup, r_wrist_pitch, r_wrist_yaw]
    gains: {kp: 400, kd: 40, ki: 2000, integral_limit: 1}

trajectory:  # minimum jerk to each posture, then held (the last 4 s graded as the steady state)
  - {joint: r_shoulder_pitch, type: waypoints, points: [[2.0, -0.5236], [5.0, -0.9], [8.0, -0.5236]]}
  - {joint: r_shoulder_roll, type: waypoints, points: [[2.0, 0.6458]]}
  - {joint: r_shoulder_yaw, type: waypoints, points: [[2.0, 0.1047]]}
  - {joint: r_elbow, type: waypoints, points: [[2.0, 1.2741], [5.0, 0.7], [8.0, 1.2741]]}

output:
  video: {newtons_per_meter: 40, transparent_robot: true}
