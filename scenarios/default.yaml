# yaml-language-server: $schema=scenario.schema.json
# The built-in default scenario (compiled into icub_forcesim_run; `run --print-default` shows it).
# Every field, its default, unit and meaning: scenarios/README.md (generated from the schema).
name: left_arm_push
description: >-
  iCub on its pole moves its left arm (shoulder pitch and elbow sinusoids) while its left
  hand is pushed sideways and down from t = 2 s to t = 4 s.
scene: icub_mjcf/scene.xml
duration: 6.0
keyframe: home
noise: ideal

controllers:
  - law: joint_pd
    groups: all
    period: 0.001
    gains: {kp: 60, kd: 2}
    joint_gains:
      torso: {kp: 400, kd: 8}
      l_wrist: {kp: 5, kd: 0.05}
      r_wrist: {kp: 5, kd: 0.05}

trajectory:
  - {joint: l_shoulder_pitch, type: sine, amplitude: 0.35, frequency: 0.25}
  - {joint: l_shoulder_roll, type: sine, amplitude: 0.15, frequency: 0.25, phase: 1.5708}
  - {joint: l_elbow, type: sine, amplitude: 0.3, frequency: 0.5}

pushes:
  - link: l_hand
    point: [0.06, 0.0, -0.01]
    force: [0.0, 4.0, -6.0]
    start: 2.0
    duration: 2.0

output:
  csv: true
  video: {width: 640, height: 480, fps: 30, newtons_per_meter: 25}
