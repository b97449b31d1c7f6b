# yaml-language-server: $schema=scenario.schema.json
# The thesis' Sect. 6.2.1, Figs. 6.8 and 6.9: the iCub v2.0 arm, whose shoulder pitch, roll and
# elbow have load-side joint torque sensors (the yaw's torque read from the proximal 6-axis F/T,
# i.e. the virtual torque), and an additional 6-axis F/T sensor at the end of the forearm through
# which the external wrench is applied. Three measures of the joints' torque in contact: tau_e =
# -J^T w^E from the external sensor, the virtual tau_v from the proximal F/T (the EOG), and tau_s
# from the joint torque sensors (Fig. 6.8); and three of the external wrench: the external
# sensor's, the EOG's, and w_tau = -(J_m^T)^+ (tau_s - tau_s^I) from the four joint torques
# (eqs. 6.2, 6.3), which cannot give the six components: J_m^T has rank 4 (Fig. 6.9).
# The simulated arm is the v1.x geometry (the v2.0 arm's kinematics are not in the project's
# URDF). The joint torque sensors' noise and offsets have no source (the thesis gives none):
# 0.02 N m white noise, offsets of 0.1 N m spread. Thesis hardware otherwise, observer every 10 ms;
# four stimuli through the forearm sensor, one with a moment.
name: v2_arm
scene: icub_mjcf/scene.xml
duration: 7.5
noise: realistic
estimator: {period: 0.01, ft_offset_calibration: {start: 0.4}}
controllers:
  - {law: position, groups: all, gains: {kp: 400, kd: 40, ki: 2000, integral_limit: 1}}
external_ft: {link: l_forearm, point: [0.0, 0.12, 0.03], force_sigma: 0.25, torque_sigma: 0.005}
joint_torque_sensors: {joints: [l_shoulder_pitch, l_shoulder_roll, l_elbow], virtual_joints: [l_shoulder_yaw],
                       sigma: 0.02, offset_sigma: 0.1, seed: 7}
pushes:
  - {link: l_forearm, point: [0.0, 0.12, 0.03], force: [0.0, 0.0, -5.0], start: 1.0, duration: 1.0, ramp: 0.3}
  - {link: l_forearm, point: [0.0, 0.12, 0.03], force: [3.0, -2.0, -4.0], start: 2.7, duration: 1.0, ramp: 0.3}
  - {link: l_forearm, point: [0.0, 0.12, 0.03], force: [-4.0, 0.0, -2.0], torque: [0.0, 0.15, 0.0], start: 4.4, duration: 1.0, ramp: 0.3}
  - {link: l_forearm, point: [0.0, 0.12, 0.03], force: [2.0, 5.0, -1.0], start: 6.1, duration: 1.0, ramp: 0.3}
output:
  video: {newtons_per_meter: 40, transparent_robot: true}
