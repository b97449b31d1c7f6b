# yaml-language-server: $schema=scenario.schema.json
# iCubGenova02 (6 F/T) standing on both feet is pushed on the right forearm (1 to 3 s, 10 N sideways) and on
# the chest (4 to 6 s, 15 N backward), each ramped over 0.3 s and felt by the skin. The thesis-era
# sensors (noise: realistic; the robot's own F/T figures have no source here) and the estimator
# differentiating the encoders: each pushed sub-graph's wrench and the feet's, estimate beside
# truth. Balance: a stiff joint PD through the robot configuration's motors and transmissions
# (couplings and gears of iCubGenova02, motor constants iCubGenova01's as a stand-in).
name: icub_genova02_push
robot: icub_genova02/robot.yaml
scene: icub_genova02_mjcf/scene_floating.xml
keyframe: stand
duration: 7.0
noise: realistic

controllers:
  - law: joint_pd
    groups: [head, left_arm, right_arm]
    gains: {kp: 60, kd: 2}
  - law: joint_pd
    groups: [torso, left_leg, right_leg]
    gains: {kp: 400, kd: 8}

pushes:
  - {link: r_forearm, point: [0.0, 0.0, 0.0], force: [0.0, -10.0, 0.0], start: 1.0, duration: 2.0, ramp: 0.3}
  - {link: chest, point: [0.0, 0.0, 0.0], force: [-15.0, 0.0, 0.0], start: 4.0, duration: 2.0, ramp: 0.3}

output:
  video: {width: 640, height: 480, fps: 30, newtons_per_meter: 150, transparent_robot: true, camera_azimuth: 120,
          camera_elevation: -10, camera_distance: 2.5, camera_lookat: [0.0, 0.0, -0.15]}
