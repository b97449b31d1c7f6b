# The thesis' Fig. 5.8 as a sweep: the right-arm impedance experiment (../impedance_right_arm.yaml)
# at one desired stiffness per run, 0.1, 0.3 and 0.6 N m/deg (5.73, 17.2, 34.4 N m/rad), two noise
# seeds each; the plot shows the fitted stiffness of each joint against the desired one.
#   build/scenarios/icub_forcesim_run sweep scenarios/sweeps/impedance_stiffness.yaml | parallel -j2
#   build/scenarios/icub_forcesim_run collect scenarios/sweeps/impedance_stiffness.yaml
name: impedance_stiffness
scenario: ../impedance_right_arm.yaml
output: runs/impedance_stiffness
set:
  "controllers[0].schedule": []   # one stiffness for the whole run
grid:
  - {field: "controllers[0].gains.stiffness", values: [5.73, 17.2, 34.4]}
  - {field: noise, values: [{preset: icub_2010, seed: 1}, {preset: icub_2010, seed: 2}]}
flags: [--no-video]
plot:
  x: "controllers[0].gains.stiffness"
  y: [stiffness.r_shoulder_pitch.phase0.fit, stiffness.r_shoulder_roll.phase0.fit, stiffness.r_shoulder_yaw.phase0.fit,
      stiffness.r_elbow.phase0.fit]
