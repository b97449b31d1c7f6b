# The thesis' Fig. 5.10 as a sweep: trajectory tracking in impedance mode (../impedance_gravity.yaml,
# gravity compensation on) at the softest stiffness, 0.1 N m/deg, for several gains of the torque
# integral (eq. 5.38): the RMS tracking error of each joint over the movement.
#   build/scenarios/icub_forcesim_run sweep scenarios/sweeps/tracking_integral.yaml | parallel -j2
#   build/scenarios/icub_forcesim_run collect scenarios/sweeps/tracking_integral.yaml
name: tracking_integral
scenario: ../impedance_gravity.yaml
output: runs/tracking_integral
set:
  "controllers[0].gains.stiffness": 5.73
grid:
  - {field: "controllers[0].gains.ki", values: [0, 1, 2, 5]}
flags: [--no-video]
plot:
  x: "controllers[0].gains.ki"
  y: [control.r_shoulder_pitch.q_rms_deg, control.r_shoulder_roll.q_rms_deg, control.r_shoulder_yaw.q_rms_deg,
      control.r_elbow.q_rms_deg]
