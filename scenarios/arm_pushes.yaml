# yaml-language-server: $schema=scenario.schema.json
# The thesis' claim for proximal sensors: a contact anywhere on the limb, not only at the end
# effector, is estimated from the F/T sensor after the shoulder once the skin locates it. The left
# arm holds its posture (the position law with its integral) while a 6 N push acts on one link
# (pushes[0].link: l_upper_arm, l_forearm or l_hand; scenarios/sweeps/push_location.yaml runs all
# three) from 1 s to 3 s; realistic sensors. The summary grades the estimated external wrench
# against the truth, in the contact link's frame at the contact point.
name: arm_push
scene: icub_mjcf/scene.xml
duration: 3.5
noise: realistic
# the thesis-era observer: every 10 ms, its F/T offsets found in the still start (pushes from 1 s)
estimator: {period: 0.01, ft_offset_calibration: {start: 0.4}}
controllers:
  - {law: position, groups: all, gains: {kp: 400, kd: 40, ki: 2000, integral_limit: 1}}
pushes:
  - {link: l_forearm, force: [2.0, 3.0, -5.0], start: 1.0, duration: 2.0}
output:
  video: {newtons_per_meter: 40, transparent_robot: true}
