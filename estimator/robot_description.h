// The robot as a URDF describes it: links with mass properties and primitive geometry,
// joints, and the F/T sensors declared as in icub-models (a fixed joint plus a
// <sensor type="force_torque"> naming it). This is the one description that both the
// MJCF generator (models/tools) and the estimator's model are built from.
//
// Units SI throughout; every pose X_AB is the pose of frame B in frame A.
#pragma once

#include <Eigen/Geometry>
#include <stdexcept>
#include <string>
#include <vector>

#include "estimator/spatial.h"

namespace forcesim::estimator {

// Thrown when a robot description cannot be loaded; what() names the file, the element
// and what was expected.
class DescriptionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct GeometryDescription {
  enum class Shape { kBox, kCylinder, kSphere, kMesh };
  Shape shape = Shape::kBox;
  Eigen::Isometry3d X_link_geometry = Eigen::Isometry3d::Identity();
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();  // full edge lengths [m]
  double radius = 0;                                   // cylinder, sphere [m]
  double length = 0;                                   // cylinder, along its z [m]
  Eigen::Vector4d rgba{0.8, 0.8, 0.8, 1.0};
  std::string mesh_filename;  // kMesh only (the estimator never reads geometry)
};

struct LinkDescription {
  std::string name;
  double mass = 0;                                                      // [kg]
  Eigen::Vector3d com_in_link = Eigen::Vector3d::Zero();                // centre of mass [m]
  Eigen::Matrix3d inertia_about_com_in_link = Eigen::Matrix3d::Zero();  // [kg m^2]
  std::vector<GeometryDescription> visuals;
  std::vector<GeometryDescription> collisions;
  int parent_joint = -1;          // index into RobotDescription::joints, -1 for the root
  std::vector<int> child_joints;  // indices into RobotDescription::joints
};

struct JointDescription {
  enum class Type { kRevolute, kContinuous, kFixed };
  std::string name;
  Type type = Type::kFixed;
  int parent_link = -1;
  int child_link = -1;
  // Pose of the child link frame (= joint frame) in the parent link frame at q = 0.
  Eigen::Isometry3d X_parent_child = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis_in_child = Eigen::Vector3d::UnitZ();  // unit, for movable joints
  bool has_position_limits = false;
  double lower = 0, upper = 0;  // [rad]
  double effort = 0;            // [N m], 0 when not given
  double velocity = 0;          // [rad/s], 0 when not given
  double damping = 0;           // [N m s / rad]
  double friction = 0;          // [N m]
  bool movable() const { return type != Type::kFixed; }
};

struct ForceTorqueSensorDescription {
  enum class Frame { kChild, kParent, kSensor };
  std::string name;
  int joint = -1;  // the fixed joint that cuts the link in two
  Frame frame = Frame::kChild;
  spatial::FtMeasureDirection direction = spatial::FtMeasureDirection::kChildToParent;
  // Pose of the sensor frame in the child link frame (identity for Frame::kChild).
  Eigen::Isometry3d X_child_sensor = Eigen::Isometry3d::Identity();
};

struct RobotDescription {
  std::string source_file;
  std::string name;
  int root_link = -1;
  std::vector<LinkDescription> links;
  std::vector<JointDescription> joints;
  std::vector<ForceTorqueSensorDescription> ft_sensors;

  // Index of the named element, or -1.
  int FindLink(const std::string& name) const;
  int FindJoint(const std::string& name) const;
  int FindForceTorqueSensor(const std::string& name) const;
  // The F/T sensor on `joint`, or -1.
  int ForceTorqueSensorOnJoint(int joint) const;
  // Pose of every link in the root link frame at q = 0 (indexed like links).
  std::vector<Eigen::Isometry3d> ZeroPosePoses() const;
  double TotalMass() const;
  // Mass of the child link of `joint` and of everything beyond it [kg].
  double MassBeyond(int joint) const;
};

// How strictly mass properties are checked.
enum class MassPropertyCheck {
  // What the Newton-Euler equations need: finite, mass >= 0, inertia symmetric positive
  // semi-definite (point masses, massless links and zero inertias are fine). Real icub-models
  // URDFs pass.
  kEquations,
  // What a simulator also needs: every link with mass has a positive-definite inertia that
  // satisfies the triangle inequality, and a link without mass has no inertia.
  kSimulation,
};

// Loads a URDF with urdfdom and its <sensor type="force_torque"> tags. Mesh geometry is kept by
// file name only. Throws DescriptionError naming the file, the element and the expectation when
// the file is unreadable or malformed, a sensor names a missing or movable joint, a frame or
// direction is unknown, a joint type is unsupported, or a mass property fails `check`.
RobotDescription LoadRobotDescription(const std::string& urdf_path,
                                      MassPropertyCheck check = MassPropertyCheck::kEquations);

}  // namespace forcesim::estimator