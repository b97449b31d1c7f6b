# yaml-language-server: $schema=scenario.schema.json
# The thesis' second and third experiments (Sect. 4.3.2.2 and 4.3.2.3, Figs. 4.11 and 4.12): an
# external 6-axis F/T sensor on the palm of the left hand measures the wrench an object applies
# there, for several stimuli. It is the ground truth the real robot had. The estimator's external
# wrench, from the proximal arm sensor and the skin's contact location, is compared with it
# (Fig. 4.11). So are the external joint torques: -J^T w^E of the external sensor, against
# tau_hat - tau_hat^I, where tau_hat^I is the estimate of the still arm before each stimulus
# (Fig. 4.12). The arm holds its posture with the position law.
# The thesis' sensors and observer: noise realistic, every 10 ms, offsets found in the still start.
# The external sensor's noise is an assumption, the same as the robot's own F/T (the thesis does
# not name that sensor). Each stimulus ramps up over 0.3 s, holds, and ramps down; 0.7 s lie
# between stimuli.
name: palm_push
scene: icub_mjcf/scene.xml
duration: 7.5
noise: realistic
estimator: {period: 0.01, ft_offset_calibration: {start: 0.4}}
controllers:
  - {law: position, groups: all, gains: {kp: 400, kd: 40, ki: 2000, integral_limit: 1}}
external_ft: {link: l_hand, point: [0.06, 0.0, -0.02], force_sigma: 0.25, torque_sigma: 0.005}
pushes:
  - {link: l_hand, point: [0.06, 0.0, -0.02], force: [0.0, 0.0, 4.0], start: 1.0, duration: 1.0, ramp: 0.3}
  - {link: l_hand, point: [0.06, 0.0, -0.02], force: [3.0, -2.0, -5.0], start: 2.7, duration: 1.0, ramp: 0.3}
  - {link: l_hand, point: [0.06, 0.0, -0.02], force: [-4.0, 3.0, 2.0], torque: [0.0, 0.1, 0.05], start: 4.4, duration: 1.0, ramp: 0.3}
  - {link: l_hand, point: [0.06, 0.0, -0.02], force: [1.0, 6.0, 0.0], start: 6.1, duration: 1.0, ramp: 0.3}
output:
  video: {newtons_per_meter: 40, transparent_robot: true}
