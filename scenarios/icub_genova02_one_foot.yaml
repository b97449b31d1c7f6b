# yaml-language-server: $schema=scenario.schema.json
# iCubGenova02 stands on its left foot, as in a real log of 2016 the robot balanced on one foot:
# from the standing keyframe it sways its pelvis over the left sole (both hip rolls and ankle
# rolls by 0.2 rad, mirrored, so both soles stay flat), lifts the right foot 5 cm (hip 0.4, knee -0.8, ankle -0.4 rad: the sole
# stays parallel to the floor), raises its arms sideways, stands still for a second (5.5 to 6.5 s)
# and then swings both arms forward and back twice, so that the leg's torques change. Ideal sensors and the estimator's exact-derivative oracle: the run's own
# estimates are those from the truth's kinematics, which an offline replay of its 2016-style
# yarpdatadumper folders without an IMU, kinematics from --base-link l_sole, is held to
# (tests/scenarios/offline/yarp_dumper_log_test.cc). A joint PD on every joint through the robot's
# motors, stiffer on the legs and torso than in icub_genova02_stand.yaml: at kp 400 N m/rad the
# robot on one sole fell over.
name: icub_genova02_one_foot
robot: icub_genova02/robot.yaml
scene: icub_genova02_mjcf/scene_floating.xml
keyframe: stand
duration: 10.5
noise: ideal
estimator: {derivatives: exact}

controllers:
  - law: joint_pd
    groups: [head, left_arm, right_arm]
    gains: {kp: 60, kd: 2}
  - law: joint_pd
    groups: [torso, left_leg, right_leg]
    gains: {kp: 1500, kd: 15}

trajectory:
  # the pelvis over the left sole: a parallelogram (the hip and ankle roll axes are mirrored)
  - {joint: l_hip_roll, type: waypoints, points: [[0.5, 0.0], [2.5, -0.2]]}
  - {joint: r_hip_roll, type: waypoints, points: [[0.5, 0.0], [2.5, 0.2]]}
  - {joint: l_ankle_roll, type: waypoints, points: [[0.5, 0.0], [2.5, 0.2]]}
  - {joint: r_ankle_roll, type: waypoints, points: [[0.5, 0.0], [2.5, -0.2]]}
  # the right foot up, its sole level
  - {joint: r_hip_pitch, type: waypoints, points: [[3.0, 0.0], [5.0, 0.4]]}
  - {joint: r_knee, type: waypoints, points: [[3.0, 0.0], [5.0, -0.8]]}
  - {joint: r_ankle_pitch, type: waypoints, points: [[3.0, 0.0], [5.0, -0.4]]}
  # both arms out to the side (clear of the body and the lifted thigh), still from 5.5 to 6.5 s,
  # then forward and back, twice
  - {joint: l_shoulder_roll, type: waypoints, points: [[5.0, 0.15], [5.5, 0.5]]}
  - {joint: r_shoulder_roll, type: waypoints, points: [[5.0, 0.15], [5.5, 0.5]]}
  - {joint: l_shoulder_pitch, type: waypoints, points: [[6.5, 0.0], [7.5, -0.6], [8.5, 0.0], [9.5, -0.6], [10.5, 0.0]]}
  - {joint: r_shoulder_pitch, type: waypoints, points: [[6.5, 0.0], [7.5, -0.6], [8.5, 0.0], [9.5, -0.6], [10.5, 0.0]]}

output:
  video: {width: 640, height: 480, fps: 30, newtons_per_meter: 300, transparent_robot: true, camera_azimuth: 150,
          camera_elevation: -10, camera_distance: 2.2, camera_lookat: [0.0, 0.0, -0.15]}
