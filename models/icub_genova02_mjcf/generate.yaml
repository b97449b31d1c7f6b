# Inputs of the MJCF generator that a URDF cannot carry (models/tools/urdf_to_mjcf.h). After
# editing this file or ../icub_genova02_urdf/model.urdf, regenerate with:
#   cmake --build build --target regenerate_mjcf
urdf: ../icub_genova02_urdf/model.urdf
model_name: icub_genova02
timestep: 0.001          # [s], 1 kHz as the robot's control loop

imu:
  frame: imu_frame      # the head IMU the robot's own estimator reads (wholebodydynamics.xml)
  name: imu

# The robot configuration: its motors and transmissions become one fixed tendon per motor (as
# the thesis robot's, ../icub_mjcf/generate.yaml) and each hinge's armature is the rotor inertia
# reflected onto it. Couplings and gears from robots-configuration's iCubGenova02 files, motor
# constants iCubGenova01's as a stand-in (../icub_genova02/robot.yaml says which).
robot: ../icub_genova02/robot.yaml

joint_damping: 0         # the URDF's damping has no physical source (as for the thesis robot)

collision:
  exclusion_margin: 0.005
  friction: [1.0, 0.005, 0.0001]

# The URDF draws every link with meshes that are not redistributed: each becomes a box of the
# link's mass and inertia (models/tools/urdf_to_mjcf.h, InertiaBox).
mesh_geometry: inertia_box
# Each mesh's inertia box is drawn and collided alike: one geom does both (the visual duplicate
# cost the broadphase about 4 us of a 47 us step).
share_identical_geoms: true

# The feet stand on flat boxes at the sole frames the robot's balancing controllers use
# (l_sole, r_sole; whole-body-controllers' iCubGenova02 configRobot.m), the footprint of
# the foot link's inertia box (0.193 x 0.087 m; whole-body-controllers' torque balancing
# takes 0.19 x 0.095 m for iCub's foot).
soles:
  thickness: 0.01        # [m]
  feet:
    - {frame: l_sole, links: [l_foot]}
    - {frame: r_sole, links: [r_foot]}

# Home and standing: straight legs, arms down and 0.15 rad away from the body (at 0 the
# shoulder roll sits on its lower limit, a constraint row every step), feet flat, the centre of
# mass above the soles; the generator reports its margin.
home: &stand {l_shoulder_roll: 0.15, r_shoulder_roll: 0.15}
standing: *stand

outputs:
  - file: icub_genova02.xml           # root_link welded to the world, facing +x
    base: fixed
    base_position: [0, 0, 0.75]
    base_quaternion: [0, 0, 0, 1]     # root_link x points backward
  - file: icub_genova02_floating.xml  # free-floating, standing on z = 0
    base: floating
    base_position: on_soles
