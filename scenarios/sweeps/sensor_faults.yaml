# Sensor faults of the right arm's F/T sensor (issue "the robot's failure modes"): each kind that
# takes a magnitude, over four decades of it, on the force axes for 1 s of the impedance scenario
# (../impedance_right_arm.yaml, its first stiffness, the thesis-era sensors: their 16-bit
# converter's full scale 1500 N in x and y, 2000 N in z). Per run: the error of the estimates the
# sensor bounds during the fault against before it, when the input checks flagged it (a reading at
# the full scale; an offset or a drift inside it is not detectable there), and the seconds the
# impedance law fell back to holding position. sweep.png: one panel per metric, one curve per kind.
#   build/scenarios/icub_forcesim_run sweep scenarios/sweeps/sensor_faults.yaml | parallel -j2
#   build/scenarios/icub_forcesim_run collect scenarios/sweeps/sensor_faults.yaml
name: sensor_faults
scenario: ../impedance_right_arm.yaml
output: runs/sensor_faults
set:
  duration: 4.0
  "controllers[0].schedule": []
  faults: [{channel: ft.r_arm_ft.force, kind: offset, magnitude: 1, start: 2.5, duration: 1.0}]
grid:
  - {field: "faults[0].kind", values: [offset, drift, spike, garbage]}
  - {field: "faults[0].magnitude", values: [1, 10, 100, 1000, 3000]}
flags: [--no-video]
plot:
  x: "faults[0].magnitude"
  y: [faults.1.torque_rms_during, faults.1.flagged_updates, faults.1.detection_delay, faults.1.fallback_seconds.1]
  by: "faults[0].kind"
  log: [x]
