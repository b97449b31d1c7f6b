# yaml-language-server: $schema=scenario.schema.json
# ergoCub SN001 (8 F/T: arms, legs, front and rear under each foot) stands on both feet for 3 s, then slowly
# squats and rises (hips and ankles 0.25 rad, knees 0.5 rad, minimum jerk); the fingers held by
# the joint PD. Ideal sensors and the
# estimator's exact-derivative oracle: each half-foot's external wrench from the 8 F/T sensors equals
# the simulator's resultant of the contact points under the sole. Balance kept simple: a joint PD
# on every joint, stiff on legs and torso (the impedance law needs the motors, which this robot's
# configuration does not have: ideal joint torques).
name: ergocub_sn001_stand
robot: ergocub_sn001/robot.yaml
scene: ergocub_sn001_mjcf/scene_floating.xml
keyframe: stand
duration: 8.0
noise: ideal
actuation: ideal_joint_torque
estimator: {derivatives: exact}

controllers:
  - law: joint_pd
    groups: [head, left_arm, right_arm, left_hand, right_hand]
    gains: {kp: 60, kd: 2}
  - law: joint_pd
    groups: [torso, left_leg, right_leg]
    gains: {kp: 1000, kd: 10}

trajectory:  # squat: hip +a, knee -2a, ankle -a keeps the centre of mass above the soles
  - {joint: l_hip_pitch, type: waypoints, points: [[3.0, 0.0], [5.0, 0.25], [7.0, 0.0]]}
  - {joint: r_hip_pitch, type: waypoints, points: [[3.0, 0.0], [5.0, 0.25], [7.0, 0.0]]}
  - {joint: l_knee, type: waypoints, points: [[3.0, 0.0], [5.0, -0.5], [7.0, 0.0]]}
  - {joint: r_knee, type: waypoints, points: [[3.0, 0.0], [5.0, -0.5], [7.0, 0.0]]}
  - {joint: l_ankle_pitch, type: waypoints, points: [[3.0, 0.0], [5.0, -0.25], [7.0, 0.0]]}
  - {joint: r_ankle_pitch, type: waypoints, points: [[3.0, 0.0], [5.0, -0.25], [7.0, 0.0]]}

output:
  video: {width: 640, height: 480, fps: 30, newtons_per_meter: 500, transparent_robot: true, camera_azimuth: 120,
          camera_elevation: -10, camera_distance: 2.8, camera_lookat: [0.0, 0.0, -0.15]}
