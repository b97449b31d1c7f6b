# Inputs of the MJCF generator that a URDF cannot carry (models/tools/urdf_to_mjcf.h). After
# editing this file or ../ergocub_sn001_urdf/model.urdf, regenerate with:
#   cmake --build build --target regenerate_mjcf
urdf: ../ergocub_sn001_urdf/model.urdf
model_name: ergocub_sn001
timestep: 0.001          # [s], 1 kHz as the robot's control loop

imu:
  frame: waist_imu_0    # the waist IMU the robot's own estimator reads (wholebodydynamics.xml)
  name: imu

# No robot configuration with motors (../ergocub_sn001/robot.yaml says why): ideal joint
# torque motors, no armature.
joint_damping: 0

# Rotor inertia reflected onto each joint. NO SOURCE for this robot's motors (see above): the
# thesis robot's Kollmorgen RBE-01210 rotor (9.2e-6 kg m^2, thesis Table 5.1) through a 100:1
# harmonic drive stands in for every joint, the fingers included. Without it the lightest
# links (7 g fingers, wrists of 1e-5 kg m^2) make the 1 ms explicit step unstable under any
# useful joint damping (h kd / I > 2).
stand_in_armature: {value: 0.092, source: "NO SOURCE: thesis Table 5.1 RBE-01210 rotor through 100:1 as a stand-in"}

collision:
  exclusion_margin: 0.005
  friction: [1.0, 0.005, 0.0001]

# Meshes are not redistributed: each becomes a box of the link's mass and inertia. The feet's
# URDF collision boxes (0.117 x 0.1 x 0.006 m, 2 mm above the sole frame) give the sole boxes
# their footprint.
mesh_geometry: inertia_box
# Each mesh's inertia box is drawn and collided alike: one geom does both (the visual duplicate
# cost the broadphase about 4 us of a 47 us step).
share_identical_geoms: true

# Each foot stands on two F/T sensors, front and rear: each half of the foot gets its own flat
# box on the sole plane, so that each sensor carries the load under its half.
soles:
  thickness: 0.006       # [m], the URDF's foot plates
  feet:
    - {frame: l_sole, links: [l_foot_front, l_foot_rear]}
    - {frame: r_sole, links: [r_foot_front, r_foot_rear]}

# Home and standing: straight legs, arms down, the fingers 0.1 rad off the lower limit that 12 of
# them have at 0 (a limit constraint row each, every step, at 0).
home: &stand {l_index_add: 0.1, l_thumb_add: 0.1, l_thumb_dist: 0.1, l_ring_dist: 0.1, l_middle_dist: 0.1,
              l_index_dist: 0.1, r_index_add: 0.1, r_thumb_add: 0.1, r_thumb_dist: 0.1, r_ring_dist: 0.1,
              r_middle_dist: 0.1, r_index_dist: 0.1}
standing: *stand

outputs:
  - file: ergocub_sn001.xml           # root_link welded to the world
    base: fixed
    base_position: [0, 0, 1.0]
    base_quaternion: [1, 0, 0, 0]     # ergoCub's root_link x points forward
  - file: ergocub_sn001_floating.xml  # free-floating, standing on z = 0
    base: floating
    base_position: on_soles
