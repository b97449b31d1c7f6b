# The thesis' Figs. 5.1 and 5.2 as a sweep: tracking in impedance mode (../impedance_gravity.yaml,
# gravity compensation on, 0.3 N m/deg) against the back-EMF compensation gain of the decoupled
# input (eq. 5.25: 0 off, 1 full) and the desired damping D_d (0.01 to 0.1 N m s/deg): the RMS
# tracking error of the elbow and the shoulder pitch as a map (Fig. 5.1), each run's
# plots/control_positions.png for the trajectories (Fig. 5.2).
#   build/scenarios/icub_forcesim_run sweep scenarios/sweeps/back_emf_damping.yaml | parallel -j2
#   build/scenarios/icub_forcesim_run collect scenarios/sweeps/back_emf_damping.yaml
name: back_emf_damping
scenario: ../impedance_gravity.yaml
output: runs/back_emf_damping
grid:
  - {field: decoupling.back_emf_compensation, values: [0, 0.5, 1]}
  - {field: "controllers[0].gains.damping", values: [0.57, 1.43, 2.86, 5.73]}
flags: [--no-video]
plot:
  x: decoupling.back_emf_compensation
  y: [control.r_elbow.q_rms_deg, control.r_shoulder_pitch.q_rms_deg]
map: {x: decoupling.back_emf_compensation, y: "controllers[0].gains.damping", z: control.r_elbow.q_rms_deg}
