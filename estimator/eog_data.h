// What the EOG estimator reads each tick (EogMeasurements) and the workspace it writes
// (EogData), sized once from an EogModel: nothing is allocated per tick.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "estimator/eog_model.h"
#include "estimator/spatial.h"

namespace forcesim::estimator {

// A contact the tactile skin reports: where, never how hard.
struct ContactLocation {
  int link = -1;                                            // EogModel::link_names index
  Eigen::Vector3d point_in_link = Eigen::Vector3d::Zero();  // contact centroid [m]
};

struct EogMeasurements {
  // Joint positions [rad], velocities [rad/s], accelerations [rad/s^2], EogModel joint order.
  Eigen::VectorXd q, dq, ddq;
  // IMU, in the IMU frame (used for a floating base): angular velocity [rad/s], angular
  // acceleration [rad/s^2], proper linear acceleration [m/s^2] (gravity included: +9.81 up at rest).
  Eigen::Vector3d imu_angular_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d imu_angular_acceleration = Eigen::Vector3d::Zero();
  Eigen::Vector3d imu_linear_acceleration = Eigen::Vector3d::Zero();
  // F/T readings, EogModel F/T order, in each sensor's frame and declared direction.
  std::vector<spatial::Wrench> ft;
  // Skin contacts this tick (any order; capacity EogModel::max_contacts() reserved).
  std::vector<ContactLocation> contacts;
  // For the staleness check (input_checks.h), optional: this update's instant and when each
  // channel's value was sampled [s, one clock]. NaN (the default): not known, not checked.
  double time = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> ft_sampled_at;  // per F/T sensor
  double imu_sampled_at = std::numeric_limits<double>::quiet_NaN();
  Eigen::VectorXd q_sampled_at;  // per joint encoder

  explicit EogMeasurements(const EogModel& model);
};

// One estimated contact force (multi-contact least squares).
struct ContactForceEstimate {
  int link = -1;
  Eigen::Vector3d point_in_link = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_in_link = Eigen::Vector3d::Zero();  // [N], on the link
};

// The unknown of one sub-graph (the white rhombus).
struct SubgraphEstimate {
  bool contact = false;  // the skin reported at least one contact here
  int num_contacts = 0;
  // Where the unknown sits: the first reported contact, or the sub-graph's default point.
  int link = -1;
  Eigen::Vector3d point_in_link = Eigen::Vector3d::Zero();
  // The external wrench on `link` about `point_in_link`, in the link frame: with one contact
  // the contact wrench; with none the residual of the sub-graph's equations (Sect. 4.2.2), zero
  // up to noise and model error; with several, the resultant of all of them about this point.
  spatial::Wrench wrench_at_point_in_link;
  // Several contacts: pure forces at their points by least squares (beyond the thesis).
  // `rank` of the 6 x 3k system; `determined` is true only when rank == 3k (never for k >= 2,
  // whose squeeze along the line between two points the six equations cannot see); otherwise
  // `forces` is the minimum-norm solution and must not be read as the contact forces.
  int rank = 0;
  bool determined = false;
  double residual_norm = 0;  // | A f - resultant | [N], moment rows / kMomentScale (contact_least_squares.h)
  std::vector<ContactForceEstimate> forces;
};

// What the input checks found in this tick's measurement, per channel (input_checks.h).
// The codes are input_flags.csv's (scenarios/OUTPUTS.md).
enum class InputFlag : unsigned char { kValid = 0, kNotFinite = 1, kSaturated = 2, kStale = 3 };
struct InputFlags {
  std::vector<InputFlag> ft;      // per F/T sensor
  std::vector<InputFlag> joints;  // per joint encoder
  InputFlag imu = InputFlag::kValid;
  bool all_flagged = false;  // the IMU gives the kinematics and is flagged: every estimate is NaN
};

struct EogData {
  explicit EogData(const EogModel& model);

  // This tick's input checks (input_checks.h).
  InputFlags input_flags;

  // Per joint: sin and cos of q (the kinematic pass's joint transforms).
  Eigen::VectorXd sin_q, cos_q;
  // Per edge, at the current q: orientation and origin of the child node in the parent node.
  std::vector<Eigen::Matrix3d> R_parent_child;
  std::vector<Eigen::Vector3d> p_parent_child;
  // Per node, in the node frame: omega, omega_dot, p_ddot of the frame origin (Algorithm 4.1).
  std::vector<Eigen::Vector3d> omega, omega_dot, p_ddot;
  // Per node: pose in the root node's frame (ComputeNodePoses; for contacts across links).
  std::vector<Eigen::Matrix3d> R_root_node;
  std::vector<Eigen::Vector3d> p_root_node;
  // Per node, node frame, about its origin: the rate of change of its momentum (the right-hand
  // sides of eq. 3.11), the known wrenches acting on it (F/T sensors, estimated contacts) and the
  // wrench its neighbour toward the unknown exerts on it during the post-order visit.
  std::vector<spatial::Wrench> inertial_wrench, known_wrench_on_node, wrench_from_rerooted_parent;

  // Post-order scratch: skin contacts beyond each node of the re-rooted tree.
  std::vector<int> contacts_beyond_node;

  // Outputs.
  // Internal wrench on every edge: parent node on child node, at the child origin (the joint),
  // in the child frame; for an F/T edge it is the measurement turned into that convention.
  // NaN on an edge between two contacts of one sub-graph: the six equations cannot split the
  // resultant between them, so the wrench there is not determined (never a silent guess).
  std::vector<spatial::Wrench> edge_wrench_parent_on_child;
  Eigen::VectorXd joint_torques;  // eq. 4.1, EogModel joint order [N m]; NaN where undetermined
  std::vector<SubgraphEstimate> subgraphs;
  // F/T readings predicted with nothing touching the robot (Sect. 4.3.2.1, eq. 6.1), in each
  // sensor's frame and convention, and the RNEA wrench of that prediction per node.
  std::vector<spatial::Wrench> predicted_ft;
  std::vector<spatial::Wrench> predicted_wrench_parent_on_node;
  // Per sub-graph, contact indices of this tick's measurement (scratch).
  std::vector<std::vector<int>> contacts_of_subgraph;
};

}  // namespace forcesim::estimator
