# yaml-language-server: $schema=scenario.schema.json
# The free-floating iCub standing on its feet is pushed at the chest. Kinematics from the head
# IMU; the feet's contacts are reported by the skin (sole sub-graphs), the push at the chest by
# the skin too (central sub-graph): five unknowns, three of them in contact.
name: stand_push
scene: icub_mjcf/scene_floating.xml
duration: 3.0
noise: realistic

controllers:
  - law: joint_pd
    groups: all
    gains: {kp: 60, kd: 2}
    joint_gains:
      torso: {kp: 400, kd: 8}
      l_hip: {kp: 400, kd: 8}
      r_hip: {kp: 400, kd: 8}
      l_knee: {kp: 400, kd: 8}
      r_knee: {kp: 400, kd: 8}
      l_ankle: {kp: 400, kd: 8}
      r_ankle: {kp: 400, kd: 8}
      l_wrist: {kp: 5, kd: 0.05}
      r_wrist: {kp: 5, kd: 0.05}

pushes:
  - {link: chest, point: [0.0, 0.12, 0.06], force: [-12.0, 0.0, 0.0], start: 1.0, duration: 1.0}

output:
  video: {width: 640, height: 480, fps: 30, newtons_per_meter: 150, transparent_robot: true, camera_azimuth: 100,
          camera_elevation: -10, camera_distance: 2.2, camera_lookat: [0.0, 0.0, -0.15]}
