# iCubGenova02's own logs -> the offline sensor log (scenarios/offline/yarp_dumper_log.h): what
# each yarpdatadumper folder holds, for the ports of an iCub 2.x. Folder names are the ones
# `yarpdatadumper --name /dump/<folder>` gives; rename them to match your dump, drop the ports
# your dump lacks and hold their joints with `constants:`.
# Sources: icub-main dataDumper (data.log: packet id, time stamp, values); YARP
# src/libYARP_dev/src/idl/stateExt.thrift (stateExt:o's jointData: joint positions [deg] first,
# the torques [N m] seventh, each vector tagged [ok]/[fail]); the six F/T ports
# /icub/{left,right}_{arm,leg,foot}/analog:o, fx fy fz [N] tx ty tz [N m] (robotology
# codyco-modules' yarpWholeBodyInterface port table for iCub 2.x). Joint order per part as the
# control boards number it (torso: yaw, roll, pitch; head: 3 neck joints then the eyes; arms: 7
# joints then the 9 of the hand; legs: hip pitch, roll, yaw, knee, ankle pitch, roll). Many 2.x
# dumps have no inertial port: then estimate with --base-link (e.g. the sole the robot stands on).
period: 0.01                    # rows every 10 ms, the ports' usual rate (their stamps jitter)
ft:
  - {folder: left_arm_analog, sensor: l_arm_ft}
  - {folder: right_arm_analog, sensor: r_arm_ft}
  - {folder: left_leg_analog, sensor: l_leg_ft}
  - {folder: right_leg_analog, sensor: r_leg_ft}
  - {folder: left_foot_analog, sensor: l_foot_ft}
  - {folder: right_foot_analog, sensor: r_foot_ft}
joints:                         # stateExt:o: positions, and the boards' own joint torques as tau_log.<joint>
  - {folder: torso_stateExt, format: stateExt, torques: true, values: [torso_yaw, torso_roll, torso_pitch]}
  - {folder: head_stateExt, format: stateExt, torques: true, values: [neck_pitch, neck_roll, neck_yaw, "-", "-", "-"]}
  - folder: left_arm_stateExt
    format: stateExt
    torques: true
    values: [l_shoulder_pitch, l_shoulder_roll, l_shoulder_yaw, l_elbow, l_wrist_prosup, l_wrist_pitch, l_wrist_yaw,
             "-", "-", "-", "-", "-", "-", "-", "-", "-"]
  - folder: right_arm_stateExt
    format: stateExt
    torques: true
    values: [r_shoulder_pitch, r_shoulder_roll, r_shoulder_yaw, r_elbow, r_wrist_prosup, r_wrist_pitch, r_wrist_yaw,
             "-", "-", "-", "-", "-", "-", "-", "-", "-"]
  - {folder: left_leg_stateExt, format: stateExt, torques: true,
     values: [l_hip_pitch, l_hip_roll, l_hip_yaw, l_knee, l_ankle_pitch, l_ankle_roll]}
  - {folder: right_leg_stateExt, format: stateExt, torques: true,
     values: [r_hip_pitch, r_hip_roll, r_hip_yaw, r_knee, r_ankle_pitch, r_ankle_roll]}
