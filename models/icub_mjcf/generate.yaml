# Inputs of the MJCF generator that a URDF cannot carry. After editing this file or
# models/icub_urdf/icub.urdf, regenerate with:
#   cmake --build build --target regenerate_mjcf
# (tests/model_consistency_test fails while the committed MJCF is stale).
urdf: ../icub_urdf/icub.urdf
model_name: icub
timestep: 0.001          # [s], 1 kHz as the robot's control loop

imu:
  frame: imu_frame       # the head IMU frame (a fixed-joint link of the URDF)
  name: imu              # sensors: imu_gyro, imu_accelerometer, imu_angular_acceleration_world

# The robot configuration: its motors and transmissions become one fixed tendon per motor
# (length = shaft angle, damping = D_m, frictionloss = static friction) with a motor on it, and
# each hinge's armature is the rotor inertia reflected onto it (diag of G^T I_m G, eq. 5.18).
robot: ../icub/robot.yaml

# Joint damping [N m s/rad]. The URDF's damping="1" (icub-models) has no physical source; the
# damping the real joints have comes from the motor side: D_m and the back-EMF (simulated with
# the motors) and the static friction (tendon frictionloss). Nothing remains at the joints.
joint_damping: 0

collision:
  exclusion_margin: 0.005    # [m] bodies closer than this at home do not collide
  friction: [1.0, 0.005, 0.0001]

# The home keyframe [rad]; joints not listed are at 0.
home:
  l_shoulder_pitch: -0.3
  l_shoulder_roll: 0.4
  l_elbow: 0.8
  r_shoulder_pitch: -0.3
  r_shoulder_roll: 0.4
  r_elbow: 0.8

outputs:
  - file: icub.xml             # iCub on its pole: root_link welded to the world
    base: fixed
    base_position: [0, 0, 0.75]
    base_quaternion: [0, 0, 0, 1]   # root_link x points backward: turn to face world +x
  - file: icub_floating.xml    # free-floating iCub standing on the floor
    base: floating
    base_position: [0, 0, 0.5985]
    base_quaternion: [0, 0, 0, 1]
