// Generates the MuJoCo models of models/icub_mjcf/ from the project URDF, so that the
// simulator and the estimator are built from one description and cannot silently disagree.
//
// Rules (see models/icub_mjcf/README.md for the full derivation):
//  - a movable joint gives a body with a hinge, its limits, friction, the armature of its
//    motors' rotors reflected through the transmission (the diagonal of G^T I_m G, thesis
//    eq. 5.18) and the joint damping of the options (the URDF's damping="1" has no physical
//    source), and an ideal joint-torque motor whose control range is the URDF effort limit;
//  - each motor of the robot configuration gives a fixed tendon (length = shaft angle
//    G_k q_j, with the motor's viscous and static friction as tendon damping and frictionloss)
//    and a motor on it (force = shaft torque, applied to the joints as G_k^T tau_m);
//  - a fixed joint that holds an F/T sensor keeps its child as a jointless body (the split
//    link: the proximal body keeps the joint, the distal body carries the distal mass
//    properties and the sensor site with a force and a torque sensor);
//  - any other fixed joint is fused: its child becomes a site on the parent body; it must
//    be massless;
//  - URDF boxes and spheres stay boxes and spheres; a URDF cylinder becomes a capsule on
//    the same axis segment (MuJoCo's most robust primitive);
//  - bodies whose collision geoms touch (closer than `exclusion_margin`) at the home keyframe do
//    not collide with each other; MuJoCo itself finds them on the generated model.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "models/tools/sole_box.h"

namespace forcesim::models {

struct MjcfOutputSpec {
  std::string file;       // output file name, relative to the options file
  bool floating = false;  // free joint on the root, or the root welded to the world
  double base_position[3] = {0, 0, 0};
  double base_quaternion[4] = {1, 0, 0, 0};  // w x y z
  bool base_on_soles = false;                // base_position: on_soles (floating): the standing keyframe's base pose
};

struct MjcfOptions {
  std::string options_file;  // the YAML file these came from
  std::string urdf;          // path of the URDF, resolved against the options file
  std::string model_name;
  double timestep = 0.001;
  std::string imu_frame;
  std::string imu_name;
  std::string robot_config;         // the robot configuration (motors, transmissions), resolved; empty: none
  double joint_damping = 0;         // [N m s/rad] on every hinge
  double exclusion_margin = 0.005;  // [m]
  double friction[3] = {1, 0.005, 0.0001};
  std::vector<std::pair<std::string, double>> home;  // joint name -> position [rad]
  // A mesh geometry (the generator writes no meshes): "error" (the default), or "inertia_box":
  // the link's meshes of a kind (visual, collision) become one box with the link's mass and
  // principal moments of inertia, at its centre of mass along its principal axes (InertiaBox).
  std::string mesh_geometry = "error";
  // Flat sole boxes (sole_box.h): each foot's links get one box on its sole frame's plane in
  // place of their collision geometry; empty: none.
  std::vector<SoleSpec> soles;
  double sole_thickness = 0.01;  // [m]
  // The standing keyframe `stand` (standing_pose.h): joint angles [rad] (others 0) that put the
  // soles flat on the floor in static balance; floating outputs get the base pose that stands.
  // Without a robot configuration's motors: the armature of every hinge [kg m^2], with its
  // source (stand_in_armature: {value, source}); 0: none.
  double stand_in_armature = 0;
  // A visual geom equal to one of its link's collision geoms (type, pose, size) is dropped and
  // the collision geom drawn in its place (visual group and colour); off: both are written.
  bool share_identical_geoms = false;
  bool has_standing = false;
  std::vector<std::pair<std::string, double>> standing;
  std::vector<MjcfOutputSpec> outputs;
};

// Reads the generator options. Throws std::runtime_error naming file, field and expectation.
MjcfOptions LoadMjcfOptions(const std::string& options_file);

// The box of uniform density with the given mass and inertia about its centre (principal axes
// R_link_box, full edge lengths `size`): I_xx = m (b^2 + c^2) / 12 and alike, so
// a = sqrt(6 (I_yy + I_zz - I_xx) / m). An edge the inertia leaves shorter than min_edge (a
// triangle inequality met with equality, a flat or massless link) is min_edge; `clamped` says so.
struct InertiaBox {
  Eigen::Matrix3d R_link_box = Eigen::Matrix3d::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  bool clamped = false;
};
InertiaBox InertiaBoxOf(double mass, const Eigen::Matrix3d& inertia_about_com, double min_edge = 0.01);

// Returns the MJCF text of one output.
// repairs: what the URDF needed to be simulated (e.g. meshes as inertia boxes), one line each.
std::string GenerateMjcf(const MjcfOptions& options, const MjcfOutputSpec& output,
                         std::vector<std::string>* repairs = nullptr);

// Writes every output next to the options file (or into out_dir when not empty);
// returns the written paths.
std::vector<std::string> WriteMjcfFiles(const MjcfOptions& options, const std::string& out_dir = "");

}  // namespace forcesim::models
