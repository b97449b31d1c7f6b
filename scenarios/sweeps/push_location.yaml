# A push on the upper arm, the forearm or the hand (../arm_pushes.yaml), located by the skin and
# estimated from the proximal F/T sensor: the external force's error against the truth per location.
#   build/scenarios/icub_forcesim_run sweep scenarios/sweeps/push_location.yaml | parallel -j2
#   build/scenarios/icub_forcesim_run collect scenarios/sweeps/push_location.yaml
name: push_location
scenario: ../arm_pushes.yaml
output: runs/push_location
grid:
  - {field: "pushes[0].link", values: [l_upper_arm, l_forearm, l_hand]}
flags: [--no-video]
