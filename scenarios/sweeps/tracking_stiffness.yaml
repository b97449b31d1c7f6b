# The thesis' Fig. 5.9 as a sweep: trajectory tracking in impedance mode (../impedance_gravity.yaml,
# gravity compensation on, K_i = 0) at the three stiffnesses of Fig. 5.8, 0.1, 0.3 and 0.6 N m/deg:
# the RMS tracking error of each joint over the movement.
#   build/scenarios/icub_forcesim_run sweep scenarios/sweeps/tracking_stiffness.yaml | parallel -j2
#   build/scenarios/icub_forcesim_run collect scenarios/sweeps/tracking_stiffness.yaml
name: tracking_stiffness
scenario: ../impedance_gravity.yaml
output: runs/tracking_stiffness
grid:
  - {field: "controllers[0].gains.stiffness", values: [5.73, 17.2, 34.4]}
flags: [--no-video]
plot:
  x: "controllers[0].gains.stiffness"
  y: [control.r_shoulder_pitch.q_rms_deg, control.r_shoulder_roll.q_rms_deg, control.r_shoulder_yaw.q_rms_deg,
      control.r_elbow.q_rms_deg]
