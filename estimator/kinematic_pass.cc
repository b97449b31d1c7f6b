#include "estimator/kinematic_pass.h"

#include <Eigen/Geometry>
#include <cmath>

#include "estimator/joint_trigonometry.h"
#include "estimator/tick_clones.h"

namespace forcesim::estimator {

namespace {

// z_e scaled by a joint rate: along the coordinate axis A (0, 1, 2) of the child frame when
// A >= 0 (the sign folded into the rate), else the edge's own axis; zero for an F/T cut.
template <int A>
inline Eigen::Vector3d AlongAxis(const EogEdge& edge, double rate) {
  if constexpr (A >= 0) {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    v[A] = edge.axis_sign * rate;
    return v;
  } else {
    return rate * edge.axis_in_child;
  }
}
// v x (rate z_e), with the zeros of a coordinate axis left out when A >= 0.
template <int A>
inline Eigen::Vector3d CrossAxis(const EogEdge& edge, const Eigen::Vector3d& v, double rate) {
  if constexpr (A >= 0) {
    constexpr int B = (A + 1) % 3, C = (A + 2) % 3;
    const double k = edge.axis_sign * rate;
    Eigen::Vector3d out;
    out[A] = 0;
    out[B] = k * v[C];   // (v x e_A)_B = v_C
    out[C] = -k * v[B];  // (v x e_A)_C = -v_B
    return out;
  } else {
    return rate * v.cross(edge.axis_in_child);
  }
}

// One step of the pre-order visit, with the axis of its edge known at compile time (A >= 0).
template <int A>
inline void VisitNode(const EogModel& model, const EogMeasurements& m, const EogModel::KinematicStep& step,
                      EogData& data) {
  const EogEdge& edge = model.edges()[step.edge];
  const Eigen::Matrix3d& R = data.R_parent_child[step.edge];
  const Eigen::Vector3d& r = data.p_parent_child[step.edge];
  const bool moves = A >= 0 || edge.joint >= 0;
  const double dq = moves ? m.dq(edge.joint) : 0.0;
  const double ddq = moves ? m.ddq(edge.joint) : 0.0;
  if (step.along_edge) {
    const int p = edge.parent_node, c = step.node;
    // eq. 3.8: from the parent (edge enters c) to the child
    const Eigen::Vector3d omega_p_in_c = R.transpose() * data.omega[p];
    data.omega[c] = omega_p_in_c + AlongAxis<A>(edge, dq);
    data.omega_dot[c] =
        R.transpose() * data.omega_dot[p] + AlongAxis<A>(edge, ddq) + CrossAxis<A>(edge, omega_p_in_c, dq);
    data.p_ddot[c] =
        R.transpose() * (data.p_ddot[p] + data.omega_dot[p].cross(r) + data.omega[p].cross(data.omega[p].cross(r)));
  } else {
    const int c = edge.child_node, p = step.node;
    // eq. 3.9: from the child back to the parent (edge leaves p)
    data.omega[p] = R * (data.omega[c] - AlongAxis<A>(edge, dq));
    data.omega_dot[p] = R * (data.omega_dot[c] - AlongAxis<A>(edge, ddq) - CrossAxis<A>(edge, data.omega[c], dq));
    data.p_ddot[p] = R * data.p_ddot[c] - data.omega_dot[p].cross(r) - data.omega[p].cross(data.omega[p].cross(r));
  }
}

}  // namespace

FORCESIM_TICK_CLONES void ComputeKinematics(const EogModel& model, const EogMeasurements& m, EogData& data) {
  // Joint transforms: the child frame turns by q about z_e (the URDF joint is at the child origin).
  SinCosOfJointAngles(m.q, data.sin_q, data.cos_q);
  for (size_t e = 0; e < model.edges().size(); ++e) {
    const EogEdge& edge = model.edges()[e];
    const Eigen::Matrix3d& R0 = edge.X_parent_child_zero.linear();
    Eigen::Matrix3d& R = data.R_parent_child[e];
    if (edge.joint < 0) {
      R = R0;
    } else if (edge.axis_index >= 0) {
      // rotation about a coordinate axis a: columns b, c = a+1, a+2 turn, column a stays
      const int a = edge.axis_index, b = (a + 1) % 3, c = (a + 2) % 3;
      const double cs = data.cos_q(edge.joint), sn = edge.axis_sign * data.sin_q(edge.joint);
      R.col(a) = R0.col(a);
      R.col(b) = cs * R0.col(b) + sn * R0.col(c);
      R.col(c) = cs * R0.col(c) - sn * R0.col(b);
    } else {
      R = R0 * Eigen::AngleAxisd(m.q(edge.joint), edge.axis_in_child);
    }
    data.p_parent_child[e] = edge.X_parent_child_zero.translation();
  }

  // The kinematic source (black triangle).
  const int s = model.source_node();
  if (model.fixed_base()) {
    data.omega[s].setZero();
    data.omega_dot[s].setZero();
    data.p_ddot[s] = -model.gravity_in_base();  // p_ddot_0 = -g (Sect. 3.2.3)
  } else {
    // eq. 3.10 from the IMU frame to the node origin, both fixed in the node.
    const Eigen::Matrix3d& R = model.X_node_source().linear();
    const Eigen::Vector3d r_imu_to_origin = -model.X_node_source().translation();
    data.omega[s] = R * m.imu_angular_velocity;
    data.omega_dot[s] = R * m.imu_angular_acceleration;
    data.p_ddot[s] = R * m.imu_linear_acceleration + data.omega_dot[s].cross(r_imu_to_origin) +
                     data.omega[s].cross(data.omega[s].cross(r_imu_to_origin));
  }

  // KinVisit: every other node from the one it is reached through.
  const auto& order = model.kinematic_order();
  for (size_t i = 1; i < order.size(); ++i) {
    const EogModel::KinematicStep& step = order[i];
    const EogEdge& edge = model.edges()[step.edge];
    switch (edge.joint < 0 ? -1 : edge.axis_index) {
      case 0:
        VisitNode<0>(model, m, step, data);
        break;
      case 1:
        VisitNode<1>(model, m, step, data);
        break;
      case 2:
        VisitNode<2>(model, m, step, data);
        break;
      default:
        VisitNode<-1>(model, m, step, data);
        break;
    }
  }
}

void ComputeNodePoses(const EogModel& model, EogData& data) {
  data.R_root_node[model.root_node()].setIdentity();
  data.p_root_node[model.root_node()].setZero();
  for (int v = 1; v < model.num_nodes(); ++v) {  // parents have lower indices
    const int e = model.nodes()[v].parent_edge;
    const int p = model.edges()[e].parent_node;
    data.R_root_node[v] = data.R_root_node[p] * data.R_parent_child[e];
    data.p_root_node[v] = data.p_root_node[p] + data.R_root_node[p] * data.p_parent_child[e];
  }
}

}  // namespace forcesim::estimator
