# yaml-language-server: $schema=scenario.schema.json
# The thesis' Fig. 6.4 (Sect. 6.3): contact detection at the proximal F/T sensor (eq. 6.1). The
# left hand, its arm in position control, rises (shoulder pitch -0.6 rad), then comes down onto a
# table by extending the elbow (the palm descends nearly vertically: 10 cm down for 5 cm
# forward), rests on it pressed by the position loop's error, and lifts off. The detector compares
# |f_measured - f_predicted| of the arm's sensor with eta = 6 x its no-contact RMS of the first
# second; the summary grades xi against the true contact (latency at touch and lift-off,
# false-positive and missed time) and plots/contact_detection.png shows the residual, eta, xi and
# the truth against time, as the thesis' figure. Thesis hardware, observer every 10 ms.
name: table_contact
scene: icub_mjcf/scene_table.xml
duration: 9.0
noise: realistic
estimator: {period: 0.01, ft_offset_calibration: {start: 0.4}}
contact_detection: {calibration_time: 1.0, k: 6}

controllers:  # the left arm without the integral, so that the press stays the PD's (eq. 5.26's gains)
  - {law: position, groups: [left_arm], gains: {kp: 400, kd: 40, ki: 0}}
  - {law: position, groups: [torso, head, right_arm, left_leg, right_leg], gains: {kp: 400, kd: 40, ki: 2000, integral_limit: 1}}

trajectory:  # minimum jerk between the waypoints [s, rad]; the elbow's 0.25 lies about 0.08 rad below the touch
  - {joint: l_shoulder_pitch, type: waypoints, points: [[1.5, -0.3], [2.5, -0.6]]}
  - {joint: l_elbow, type: waypoints, points: [[3.0, 0.8], [5.0, 0.25], [6.5, 0.25], [8.0, 0.8]]}

output:
  video: {newtons_per_meter: 60, camera_azimuth: 120, camera_lookat: [0.15, 0.1, -0.05]}
