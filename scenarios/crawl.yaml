# yaml-language-server: $schema=scenario.schema.json
# The thesis' Fig. 4.5 (Sect. 4.2): the free-floating iCub crawling on hands and knees, where the
# contacts that each sub-graph's unknown must follow change all the time. A scripted gait in place
# after a still second: two cycles of a trot (the left hand with the right knee, then the right
# hand with the left knee, each lifted for about 0.35 s; the hands land a few centimetres ahead),
# then the left leg touches the floor at two places, the knee and the toes, for about a second.
# Knees are not end effectors: the leg's unknown sits at the skin's contact on the thigh's end.
# A trot because the weight rests mostly on the knees: a hand alone can be lifted statically, a
# knee alone cannot (the centre of mass stays outside the other three contacts' triangle).
#
# output.limb_contacts grades each sub-graph's external force against the truth by the skin's
# contact count: one contact, the contact's force; two, their resultant (which the equations fix)
# and each force (which they do not); the plot shows them against time with the contacts.
# Thesis hardware, observer every 10 ms. The F/T offsets are taken as calibrated before the robot
# was put down (the limbs touch the floor from the first tick, so no start-up calibration can see
# them free): their start-up offsets are zero, their drift and noise are the preset's.
# Gait timing and amplitudes: no source (the thesis gives none); the posture is in scene_crawl.xml.
name: crawl
scene: icub_mjcf/scene_crawl.xml
keyframe: crawl
duration: 6.5
trajectory_start: 1.0
noise:
  preset: realistic
  ft: {force_offset_sigma: 0, torque_offset_sigma: 0}
estimator: {period: 0.01}

# The boards' position loop on every joint, without the integral: with four contacts closing the
# kinematic loop, integrals fight each other through the floor and the body slides.
controllers:
  - {law: position, groups: all, gains: {kp: 400, kd: 40, ki: 0}}

# [t, q] in s and rad, from trajectory_start. A hand lifts by flexing its elbow 0.3 -> 0.9; a knee
# by extending its hip 0.7 -> 0.15 with the knee 0.18 rad more flexed. Then the left foot's toes
# come down: knee -1.6 -> -1.25, ankle 0.35 -> -0.73.
trajectory:
  - {joint: l_elbow, type: waypoints, points: [[0, 0.3], [0.15, 0.9], [0.35, 0.9], [0.5, 0.3],
                                               [1.4, 0.3], [1.55, 0.9], [1.75, 0.9], [1.9, 0.3]]}
  - {joint: r_hip_pitch, type: waypoints, points: [[0, 0.7], [0.15, 0.15], [0.35, 0.15], [0.5, 0.7],
                                                   [1.4, 0.7], [1.55, 0.15], [1.75, 0.15], [1.9, 0.7]]}
  - {joint: r_knee, type: waypoints, points: [[0, -1.6], [0.15, -1.78], [0.35, -1.78], [0.5, -1.6],
                                              [1.4, -1.6], [1.55, -1.78], [1.75, -1.78], [1.9, -1.6]]}
  - {joint: r_elbow, type: waypoints, points: [[0.7, 0.3], [0.85, 0.9], [1.05, 0.9], [1.2, 0.3],
                                               [2.1, 0.3], [2.25, 0.9], [2.45, 0.9], [2.6, 0.3]]}
  - {joint: l_hip_pitch, type: waypoints, points: [[0.7, 0.7], [0.85, 0.15], [1.05, 0.15], [1.2, 0.7],
                                                   [2.1, 0.7], [2.25, 0.15], [2.45, 0.15], [2.6, 0.7]]}
  - {joint: l_knee, type: waypoints, points: [[0.7, -1.6], [0.85, -1.78], [1.05, -1.78], [1.2, -1.6],
                                              [2.1, -1.6], [2.25, -1.78], [2.45, -1.78], [2.6, -1.6],
                                              [3.3, -1.6], [3.8, -1.25], [4.8, -1.25], [5.3, -1.6]]}
  - {joint: l_ankle_pitch, type: waypoints, points: [[3.3, 0.35], [3.8, -0.73], [4.8, -0.73], [5.3, 0.35]]}

output:
  limb_contacts: true
  video: {newtons_per_meter: 150, transparent_robot: true, camera_azimuth: 120, camera_elevation: -15, inset: l_upper_leg,
          camera_distance: 1.6, camera_lookat: [0.0, 0.0, -0.1]}
