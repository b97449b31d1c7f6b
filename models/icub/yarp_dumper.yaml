# iCub's own logs -> the offline sensor log (scenarios/offline/yarp_dumper_log.h): what each
# yarpdatadumper folder under the log holds, for iCub's ports of 2011. Folder names are the ones
# `yarpdatadumper --name /dump/<folder>` gives; rename them to match your dump.
# Sources: icub-main dataDumper (data.log: packet id, time stamp, values), the iCub wiki's standard
# port names (state:o in degrees; analog:o fx fy fz [N] tx ty tz [N m]; /icub/inertial: 12 values),
# icub-main XSensMTx.cpp (the inertial layout), icub-main commit 71aedb6 (August 2011: the gyro in
# deg/s; rad/s before). Joint order per part as the control boards number it (torso: yaw, roll,
# pitch; arms: 7 joints then the 9 of the hand; head: 3 neck joints then the eyes).
period: 0.01                    # rows every 10 ms, the observer's rate (the ports' own stamps jitter)
ft:
  - {folder: left_arm_analog, sensor: l_arm_ft}
  - {folder: right_arm_analog, sensor: r_arm_ft}
  - {folder: left_leg_analog, sensor: l_leg_ft}
  - {folder: right_leg_analog, sensor: r_leg_ft}
inertial: {folder: inertial, gyro_unit: deg/s}
joints:
  - {folder: torso_state, values: [torso_yaw, torso_roll, torso_pitch]}
  - {folder: head_state, values: [neck_pitch, neck_roll, neck_yaw, "-", "-", "-"]}
  - folder: left_arm_state
    values: [l_shoulder_pitch, l_shoulder_roll, l_shoulder_yaw, l_elbow, l_wrist_prosup, l_wrist_pitch, l_wrist_yaw,
             "-", "-", "-", "-", "-", "-", "-", "-", "-"]
  - folder: right_arm_state
    values: [r_shoulder_pitch, r_shoulder_roll, r_shoulder_yaw, r_elbow, r_wrist_prosup, r_wrist_pitch, r_wrist_yaw,
             "-", "-", "-", "-", "-", "-", "-", "-", "-"]
  - {folder: left_leg_state, values: [l_hip_pitch, l_hip_roll, l_hip_yaw, l_knee, l_ankle_pitch, l_ankle_roll]}
  - {folder: right_leg_state, values: [r_hip_pitch, r_hip_roll, r_hip_yaw, r_knee, r_ankle_pitch, r_ankle_roll]}
