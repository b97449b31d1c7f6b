#include "scenarios/session/trajectory.h"

#include <cmath>

namespace forcesim::scenarios::session {

JointTrajectory::JointTrajectory(const std::vector<config::JointReference>& references,
                                 const std::vector<std::string>& joint_names, const Eigen::VectorXd& home)
    : home_(home), ddq_scratch_(Eigen::VectorXd::Zero(home.size())) {
  for (const config::JointReference& r : references) {
    int joint = -1;
    for (size_t k = 0; k < joint_names.size(); ++k)
      if (joint_names[k] == r.joint) joint = static_cast<int>(k);
    if (joint < 0) throw robot::InputError("trajectory: unknown joint '" + r.joint + "'");
    entries_.push_back({joint, r, r.offset.value_or(home(joint))});
  }
}

void JointTrajectory::Evaluate(double t, Eigen::VectorXd& q_ref, Eigen::VectorXd& dq_ref) const {
  Evaluate(t, q_ref, dq_ref, ddq_scratch_);
}

void JointTrajectory::Evaluate(double t, Eigen::VectorXd& q_ref, Eigen::VectorXd& dq_ref,
                               Eigen::VectorXd& ddq_ref) const {
  q_ref = home_;
  dq_ref.setZero(home_.size());
  ddq_ref.setZero(home_.size());
  for (const Entry& e : entries_) {
    const config::JointReference& r = e.reference;
    if (r.kind == config::JointReference::Kind::kSine) {
      const double w = 2 * M_PI * r.frequency;
      q_ref(e.joint) = e.offset + r.amplitude * std::sin(w * t + r.phase);
      dq_ref(e.joint) = r.amplitude * w * std::cos(w * t + r.phase);
      ddq_ref(e.joint) = -r.amplitude * w * w * std::sin(w * t + r.phase);
      continue;
    }
    // Waypoints: hold the home value until the first point, min-jerk between points
    // (s = 10 u^3 - 15 u^4 + 6 u^5), hold the last.
    const auto& p = r.waypoints;
    double t0 = 0, q0 = home_(e.joint);
    if (t >= p.back().first) {
      q_ref(e.joint) = p.back().second;
      continue;
    }
    for (const auto& [t1, q1] : p) {
      if (t < t1) {
        const double u = (t - t0) / (t1 - t0);
        const double s = u * u * u * (10 - 15 * u + 6 * u * u);
        const double ds = 30 * u * u * (1 - u) * (1 - u) / (t1 - t0);
        const double dds = 60 * u * (1 - u) * (1 - 2 * u) / ((t1 - t0) * (t1 - t0));
        q_ref(e.joint) = q0 + (q1 - q0) * s;
        dq_ref(e.joint) = (q1 - q0) * ds;
        ddq_ref(e.joint) = (q1 - q0) * dds;
        break;
      }
      t0 = t1;
      q0 = q1;
    }
  }
}

}  // namespace forcesim::scenarios::session