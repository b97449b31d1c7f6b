// Wrenches and the one place where they change point, frame or direction. Shared by the
// simulator (which produces them) and the estimator (which consumes them); no MuJoCo here.
//
// A Wrench holds a force and a torque; which body exerts it on which, the point the torque
// is taken about and the frame both are expressed in are part of the name of every variable
// that holds one (e.g. wrench_parent_on_child_at_joint_in_child). Signs and frames change
// only through the helpers below, never through a stray minus sign.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

namespace forcesim::spatial {

struct Wrench {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // [N]
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  // [N m], about the point named by the variable
};

// The same wrench with its torque taken about point Q instead of P (same frame):
// torque_Q = torque_P + (p_P - p_Q) x force.
inline Wrench ShiftWrench(const Wrench& w_at_P, const Eigen::Vector3d& p_P, const Eigen::Vector3d& p_Q) {
  return {w_at_P.force, w_at_P.torque + (p_P - p_Q).cross(w_at_P.force)};
}

// Re-expresses a wrench given in frame A in frame B, where R_AB is the orientation of B in A.
inline Wrench ExpressIn(const Eigen::Matrix3d& R_AB, const Wrench& w_in_A) {
  return {R_AB.transpose() * w_in_A.force, R_AB.transpose() * w_in_A.torque};
}

// A wrench given in frame B about B's origin, as seen in frame A about A's origin, where B has
// orientation R_AB and origin p_AB in A: f_A = R f_B, tau_A = R tau_B + p_AB x f_A.
inline Wrench TransportToParent(const Eigen::Matrix3d& R_AB, const Eigen::Vector3d& p_AB, const Wrench& w_B) {
  const Eigen::Vector3d f = R_AB * w_B.force;
  return {f, R_AB * w_B.torque + p_AB.cross(f)};
}

// The inverse of TransportToParent: a wrench in A about A's origin seen in B about B's origin.
inline Wrench TransportToChild(const Eigen::Matrix3d& R_AB, const Eigen::Vector3d& p_AB, const Wrench& w_A) {
  return {R_AB.transpose() * w_A.force, R_AB.transpose() * (w_A.torque - p_AB.cross(w_A.force))};
}

inline Wrench operator+(const Wrench& a, const Wrench& b) { return {a.force + b.force, a.torque + b.torque}; }
inline Wrench operator-(const Wrench& a, const Wrench& b) { return {a.force - b.force, a.torque - b.torque}; }

// The reaction: the wrench that the other body exerts back (Newton's third law).
inline Wrench Reaction(const Wrench& w) { return {-w.force, -w.torque}; }

// Which side's wrench a 6-axis F/T sensor reports (URDF <measure_direction>): child_to_parent is
// the wrench the child (distal) side exerts on the parent (proximal) side, as iCub's sensors.
enum class FtMeasureDirection { kChildToParent, kParentToChild };

// The one conversion between an F/T reading and the wrenches on the two sides of the sensor
// (same frame and point as the reading). Used by the simulator's readout, its truth and the
// estimator alike.
inline Wrench FtReadingFromParentOnChild(const Wrench& parent_on_child, FtMeasureDirection direction) {
  return direction == FtMeasureDirection::kParentToChild ? parent_on_child : Reaction(parent_on_child);
}
// The URDF spelling of a direction ("child_to_parent", "parent_to_child") and back; false for
// any other text.
inline const char* FtMeasureDirectionName(FtMeasureDirection direction) {
  return direction == FtMeasureDirection::kChildToParent ? "child_to_parent" : "parent_to_child";
}
inline bool ParseFtMeasureDirection(const std::string& text, FtMeasureDirection& direction) {
  if (text != "child_to_parent" && text != "parent_to_child") return false;
  direction = text == "child_to_parent" ? FtMeasureDirection::kChildToParent : FtMeasureDirection::kParentToChild;
  return true;
}
inline Wrench ChildOnParentFromFtReading(const Wrench& reading, FtMeasureDirection direction) {
  return direction == FtMeasureDirection::kChildToParent ? reading : Reaction(reading);
}

}  // namespace forcesim::spatial