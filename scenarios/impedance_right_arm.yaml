# yaml-language-server: $schema=scenario.schema.json
# Impedance control of the right arm on the EOG's virtual joint torques (thesis Sect. 5.2.3,
# eq. 5.37; Figs. 5.6-5.8): shoulder pitch, roll, yaw and elbow held at
# q_d = [-30, 37, 6, 73] deg (Fig. 5.7) while the hand is pushed down twice at each of the three
# stiffnesses of Fig. 5.8, changed during the run as iCub's high-level commands changed them.
#
# Sources and gaps:
#  - stiffness 0.6, 0.3, 0.1: the thesis' values, printed as N m/rad. iCub's impedance interface
#    takes N m/deg (yarp IImpedanceControl through icub-main embObjMotionControl: "stiffness and
#    damping read in xml file are in Nm/deg and Nm/(Deg/sec)"), and 0.1 is robots-configuration's
#    default arm stiffness (iCubGenova02 right_arm-eb3-j0_3-mc.xml), so they are taken as N m/deg:
#    34.4, 17.2 and 5.73 N m/rad. This reading of the unit is an inference.
#  - damping 0.05 N m s/deg = 2.86 N m s/rad: that same file's default (a later robot); the
#    thesis gives none.
#  - inertia I_d 0.05 kg m^2: no source (it sets the torque loop's gain, y = (tau_d - tau_hat) / I_d).
#  - the thesis-era sensors (noise icub_2010), the virtual torques every 10 ms, gravity
#    compensation tau_hat_d = tau_g (Sect. 6.3); the 2010 boards had no Coulomb compensation, so
#    the motors' static friction (measured on iCubGenova01's arms: 0.3-0.9 N m per motor after
#    its gears, models/icub/robot.yaml) stays in the loop and blurs the measured stiffness, most at
#    0.1 N m/deg (compare with `plant: {static_friction: 0}`).
name: impedance_right_arm
scene: icub_mjcf/scene.xml
duration: 28.5
noise: icub_2010
estimator: {period: 0.01}
gravity_compensation: {period: 0.01}
decoupling: {load_torque: true}

controllers:
  - law: impedance
    groups: [r_shoulder_pitch, r_shoulder_roll, r_shoulder_yaw, r_elbow]
    gains: {stiffness: 34.4, damping: 2.86, inertia: 0.05, gravity_compensation: 1}
    schedule:
      - {time: 10.5, gains: {stiffness: 17.2}}
      - {time: 19.5, gains: {stiffness: 5.73}}
  - law: position
    groups: [torso, head, left_arm, left_leg, right_leg, r_wrist_prosup, r_wrist_pitch, r_wrist_yaw]
    gains: {kp: 400, kd: 40, ki: 2000, integral_limit: 1}

trajectory:  # to q_d in 2 s (minimum jerk), then held
  - {joint: r_shoulder_pitch, type: waypoints, points: [[2.0, -0.5236]]}
  - {joint: r_shoulder_roll, type: waypoints, points: [[2.0, 0.6458]]}
  - {joint: r_shoulder_yaw, type: waypoints, points: [[2.0, 0.1047]]}
  - {joint: r_elbow, type: waypoints, points: [[2.0, 1.2741]]}

pushes:      # down on the hand, two levels per stiffness
  - {link: r_hand, force: [0, 0, -8], start: 3.0, duration: 2.5}
  - {link: r_hand, force: [0, 0, -16], start: 7.0, duration: 2.5}
  - {link: r_hand, force: [0, 0, -4], start: 12.0, duration: 2.5}
  - {link: r_hand, force: [0, 0, -8], start: 16.0, duration: 2.5}
  - {link: r_hand, force: [0, 0, -1.5], start: 21.0, duration: 3.5}
  - {link: r_hand, force: [0, 0, -3], start: 25.0, duration: 3.5}

output:
  video: {newtons_per_meter: 40, transparent_robot: true}
