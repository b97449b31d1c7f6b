# The thesis' Fig. 6.12 as a sweep: the impedance movement of ../impedance_gravity.yaml with and
# without gravity compensation, and with and without the torque integral (ki 0 or 2 1/s): the
# steady-state error of each joint at the end of the run.
#   build/scenarios/icub_forcesim_run sweep scenarios/sweeps/gravity_integral.yaml | parallel -j2
#   build/scenarios/icub_forcesim_run collect scenarios/sweeps/gravity_integral.yaml
name: gravity_integral
scenario: ../impedance_gravity.yaml
output: runs/gravity_integral
grid:
  - {field: "controllers[0].gains.gravity_compensation", values: [0, 1]}
  - {field: "controllers[0].gains.ki", values: [0, 2]}
flags: [--no-video]
plot:
  x: "controllers[0].gains.gravity_compensation"
  y: [control.r_shoulder_pitch.q_final_error_deg, control.r_shoulder_roll.q_final_error_deg,
      control.r_shoulder_yaw.q_final_error_deg, control.r_elbow.q_final_error_deg]
