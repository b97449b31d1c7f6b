# yaml-language-server: $schema=scenario.schema.json
# iCubGenova02 (6 F/T: arms, legs, one under each foot) stands on both feet for 3 s, then slowly
# squats and rises (hips and ankles 0.25 rad, knees 0.5 rad, minimum jerk). Ideal sensors and the
# estimator's exact-derivative oracle: each foot's external wrench from the 6 F/T sensors equals
# the simulator's resultant of the contact points under the sole. Balance kept simple: a joint PD
# on every joint, stiff on legs and torso, through the robot configuration's motors and
# transmissions (models/icub_genova02/robot.yaml: couplings and gears of iCubGenova02, motor
# constants iCubGenova01's as a stand-in).
name: icub_genova02_stand
robot: icub_genova02/robot.yaml
scene: icub_genova02_mjcf/scene_floating.xml
keyframe: stand
duration: 8.0
noise: ideal
estimator: {derivatives: exact}

controllers:
  - law: joint_pd
    groups: [head, left_arm, right_arm]
    gains: {kp: 60, kd: 2}
  - law: joint_pd
    groups: [torso, left_leg, right_leg]
    gains: {kp: 400, kd: 8}

trajectory:  # squat: hip +a, knee -2a, ankle -a keeps the centre of mass above the soles
  - {joint: l_hip_pitch, type: waypoints, points: [[3.0, 0.0], [5.0, 0.25], [7.0, 0.0]]}
  - {joint: r_hip_pitch, type: waypoints, points: [[3.0, 0.0], [5.0, 0.25], [7.0, 0.0]]}
  - {joint: l_knee, type: waypoints, points: [[3.0, 0.0], [5.0, -0.5], [7.0, 0.0]]}
  - {joint: r_knee, type: waypoints, points: [[3.0, 0.0], [5.0, -0.5], [7.0, 0.0]]}
  - {joint: l_ankle_pitch, type: waypoints, points: [[3.0, 0.0], [5.0, -0.25], [7.0, 0.0]]}
  - {joint: r_ankle_pitch, type: waypoints, points: [[3.0, 0.0], [5.0, -0.25], [7.0, 0.0]]}

output:
  video: {width: 640, height: 480, fps: 30, newtons_per_meter: 300, transparent_robot: true, camera_azimuth: 120,
          camera_elevation: -10, camera_distance: 2.2, camera_lookat: [0.0, 0.0, -0.15]}
