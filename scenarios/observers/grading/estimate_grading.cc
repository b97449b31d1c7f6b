#include "scenarios/observers/grading/estimate_grading.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace forcesim::scenarios::grading {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;

}  // namespace

const std::vector<ThesisTable41Row>& ThesisTable41() {
  // Fumagalli's thesis, Table 4.1 (real iCub, "yoga" free motion, prediction minus measurement).
  static const std::vector<ThesisTable41Row> rows = {
      {"right arm", {-0.3157, 0.7723, -0.0252, 0.0582, 0.0197}, {0.5845, 0.7550, 0.0882, 0.0688, 0.0364}},
      {"left arm", {-0.0908, 0.8699, 0.0436, 0.0382, 0.0030}, {0.5742, 0.7920, 0.1048, 0.0702, 0.0332}},
      {"right leg", {-1.6678, 3.4476, -1.5505, -0.7340, 0.0171}, {3.3146, 2.7039, 1.7996, 0.3423, 0.0771}},
      {"left leg", {0.2941, -5.1476, -1.9459, -0.3084, 0.0270}, {1.8031, 1.8327, 2.3490, 0.3365, 0.0498}},
  };
  return rows;
}

EstimateGrader::EstimateGrader(const estimator::EogModel& model, const sim::RobotLayout& layout,
                               const session::SimEstimatorMap& map)
    : model_(model),
      layout_(layout),
      map_(map),
      prediction_error_(model.ft_sensors().size()),
      external_error_(model.subgraphs().size()),
      torque_sum_sq_(model.num_joints(), 0.0),
      torque_count_(model.num_joints(), 0),
      torque_truth_min_(model.num_joints(), 1e300),
      torque_truth_max_(model.num_joints(), -1e300),
      last_truth_valid_(model.subgraphs().size(), false),
      last_truth_(model.subgraphs().size()),
      touched_links_(model.subgraphs().size(), 0),
      touched_link_(model.subgraphs().size(), -1) {}

void EstimateGrader::Add(const estimator::EogMeasurements& in, const estimator::EogData& est,
                         const sim::TruthFrame& truth, const std::vector<Eigen::Matrix3d>& R_world_link) {
  ++ticks_;
  // Joint velocities and accelerations as the estimator had them; internal wrenches per joint.
  for (int j = 0; j < model_.num_joints(); ++j) {
    const int k = map_.sim_joint_of_estimator_joint[j];
    dq_sum_sq_ += std::pow(in.dq(j) - truth.dq(k), 2);
    ddq_sum_sq_ += std::pow(in.ddq(j) - truth.ddq(k), 2);
    const spatial::Wrench& e = est.edge_wrench_parent_on_child[model_.joint_edges()[j]];
    if (!e.force.allFinite()) continue;
    const spatial::Wrench& t = truth.joint_wrench_parent_on_child_at_joint_in_child[k];
    internal_force_sum_sq_ += (e.force - t.force).squaredNorm();
    internal_torque_sum_sq_ += (e.torque - t.torque).squaredNorm();
    ++internal_count_;
  }
  for (int j = 0; j < model_.num_joints(); ++j) {
    const double tau = truth.joint_torque(map_.sim_joint_of_estimator_joint[j]);
    torque_truth_min_[j] = std::min(torque_truth_min_[j], tau);
    torque_truth_max_[j] = std::max(torque_truth_max_[j], tau);
    if (!std::isfinite(est.joint_torques(j))) {
      ++undetermined_torques_;  // several contacts leave it open: not an error, not graded
      continue;
    }
    const double e = est.joint_torques(j) - tau;
    torque_sum_sq_[j] += e * e;
    ++torque_count_[j];
    torque_max_abs_ = std::max(torque_max_abs_, std::abs(e));
  }

  // Which sub-graphs are touched in truth, and by how many links.
  std::vector<int>& touched_links = touched_links_;
  std::vector<int>& touched = touched_link_;
  std::fill(touched_links.begin(), touched_links.end(), 0);
  std::fill(touched.begin(), touched.end(), -1);
  for (int l = 0; l < layout_.num_links(); ++l) {
    if (!truth.external[l].active) continue;
    const int g = map_.subgraph_of_sim_link[l];
    ++touched_links[g];
    touched[g] = l;
  }

  // Table 4.1: predicted minus measured, for sensors whose distal side nothing touches; measured
  // as the estimator has it (with its start-up offsets removed, when it calibrates them).
  for (size_t i = 0; i < model_.ft_sensors().size(); ++i) {
    const std::vector<int>& beyond = model_.ft_sensors()[i].subgraphs_beyond;
    if (std::any_of(beyond.begin(), beyond.end(), [&](int g) { return touched_links[g] > 0; })) continue;
    if (est.input_flags.ft[i] != estimator::InputFlag::kValid || est.input_flags.all_flagged) continue;  // not read
    prediction_error_[i].Add(observer::Stack(est.predicted_ft[i]) - observer::Stack(in.ft[i]));
  }

  // External wrench where exactly one link of a sub-graph is touched and the skin said so.
  for (size_t g = 0; g < model_.subgraphs().size(); ++g) {
    const estimator::SubgraphEstimate& e = est.subgraphs[g];
    last_truth_valid_[g] = false;
    if (touched_links[g] != 1 || !e.contact || e.num_contacts != 1) continue;
    if (!e.wrench_at_point_in_link.force.allFinite()) continue;  // a flagged sensor bounds it
    const int sim_link = touched[g];
    if (map_.estimator_link_of_sim_link[sim_link] != e.link) continue;
    const sim::ExternalWrenchTruth& t = truth.external[sim_link];
    const spatial::Wrench in_link = spatial::ShiftWrench(
        spatial::ExpressIn(R_world_link[sim_link], t.wrench_at_point_in_world), t.point_in_link, e.point_in_link);
    external_error_[g].Add(observer::Stack(e.wrench_at_point_in_link) - observer::Stack(in_link));
    last_truth_valid_[g] = true;
    last_truth_[g] = in_link;
  }
}

// Over the ticks each torque was determined (undetermined ones are not graded, nor counted).
double EstimateGrader::joint_torque_rms(int joint) const {
  return torque_count_[joint] > 0 ? std::sqrt(torque_sum_sq_[joint] / static_cast<double>(torque_count_[joint]))
                                  : std::numeric_limits<double>::quiet_NaN();  // not a perfect 0
}

std::vector<double> EstimateGrader::joint_torque_range() const {
  std::vector<double> range(torque_truth_max_.size(), 0.0);
  for (size_t j = 0; j < range.size(); ++j)
    if (ticks_ > 0) range[j] = torque_truth_max_[j] - torque_truth_min_[j];
  return range;
}

double EstimateGrader::joint_torque_rms() const {
  double sum_sq = 0;
  long count = 0;
  for (size_t j = 0; j < torque_sum_sq_.size(); ++j) {
    sum_sq += torque_sum_sq_[j];
    count += torque_count_[j];
  }
  return count > 0 ? std::sqrt(sum_sq / static_cast<double>(count)) : std::numeric_limits<double>::quiet_NaN();
}

const ThesisTable41Row* FindThesisTable41Row(const std::string& limb) {
  for (const ThesisTable41Row& r : ThesisTable41())
    if (limb == r.limb) return &r;
  return nullptr;
}

std::string FormatPredictionErrorTable(const robot::RobotConfig& robot, const std::vector<std::string>& ft_names,
                                       const std::vector<observer::SixAxisStatistics>& errors) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(4);
  out << "F/T prediction error, predicted minus measured (thesis Table 4.1 layout), f [N], mu [N m]\n";
  out << std::setw(24) << "" << std::setw(9) << "e_f0" << std::setw(9) << "e_f1" << std::setw(9) << "e_f2"
      << std::setw(9) << "e_mu0" << std::setw(9) << "e_mu1" << std::setw(9) << "e_mu2"
      << "   ticks\n";
  auto row = [&](const std::string& label, const double* v, int n) {
    out << std::setw(24) << std::left << label << std::right;
    for (int k = 0; k < n; ++k) out << std::setw(9) << v[k];
  };
  for (const robot::RobotConfig::ForceTorqueSensorLabel& label : robot.ft_sensors) {
    const auto it = std::find(ft_names.begin(), ft_names.end(), label.sensor);
    if (it == ft_names.end()) continue;
    const observer::SixAxisStatistics& s = errors[it - ft_names.begin()];
    if (s.count() == 0) {  // statistics over no sample are not a perfect 0
      out << std::setw(24) << std::left << (label.limb + " mean") << std::right << std::setw(54)
          << "not graded (touched at every graded tick, or none)"
          << "   0\n";
    } else {
      const Vector6d mean = s.mean(), sigma = s.sigma();
      row(label.limb + " mean", mean.data(), 6);
      out << "   " << s.count() << "\n";
      row(label.limb + " sigma", sigma.data(), 6);
      out << "\n";
    }
    const ThesisTable41Row* t = robot.thesis_robot ? FindThesisTable41Row(label.limb) : nullptr;
    if (!t) continue;
    row("  thesis mean (5 of 6)", t->mean, 5);
    out << "\n";
    row("  thesis sigma (5 of 6)", t->sigma, 5);
    out << "\n";
  }
  if (robot.thesis_robot)
    out << "(the thesis text keeps five of the six columns of Table 4.1; which one is missing is not known)\n";
  return out.str();
}

std::string EstimateGrader::PredictionErrorTable(const robot::RobotConfig& robot) const {
  std::vector<std::string> names;
  for (const auto& s : model_.ft_sensors()) names.push_back(s.name);
  return FormatPredictionErrorTable(robot, names, prediction_error_);
}

std::string EstimateGrader::EstimateErrorTable() const {
  std::ostringstream out;
  out << std::fixed << std::setprecision(4);
  int worst = -1;  // of the joints with graded ticks
  for (int j = 0; j < model_.num_joints(); ++j)
    if (torque_count_[j] > 0 && (worst < 0 || joint_torque_rms(j) > joint_torque_rms(worst))) worst = j;
  if (worst < 0) {  // statistics over no sample are not a perfect 0
    out << "joint torque error [N m]   not graded: no estimate was determined after the grading start\n";
  } else {
    out << "joint torque error [N m]   rms over joints " << joint_torque_rms() << ", max " << torque_max_abs_
        << ", worst joint " << model_.joint_names()[worst] << " (rms " << joint_torque_rms(worst) << ")";
    if (undetermined_torques_ > 0)
      out << "; " << undetermined_torques_ << " joint-ticks undetermined (several contacts)";
    out << "\n";
  }
  if (ticks_ > 0 && internal_count_ > 0) {
    const double n_joint_ticks = static_cast<double>(ticks_) * model_.num_joints();
    out << "internal wrench error      rms |f| " << std::sqrt(internal_force_sum_sq_ / internal_count_)
        << " N, rms |mu| " << std::sqrt(internal_torque_sum_sq_ / internal_count_)
        << " N m (every joint, child frame)\n";
    out << "joint derivative error     rms dq " << std::sqrt(dq_sum_sq_ / n_joint_ticks) << " rad/s, rms ddq "
        << std::sqrt(ddq_sum_sq_ / n_joint_ticks) << " rad/s^2\n";
  }
  out << "external wrench error, estimate minus truth, contact link frame, f [N], mu [N m]\n";
  out << std::setw(24) << std::left << "sub-graph" << std::right << std::setw(9) << "e_f0" << std::setw(9) << "e_f1"
      << std::setw(9) << "e_f2" << std::setw(9) << "e_mu0" << std::setw(9) << "e_mu1" << std::setw(9) << "e_mu2"
      << "   ticks\n";
  for (size_t g = 0; g < model_.subgraphs().size(); ++g) {
    const observer::SixAxisStatistics& s = external_error_[g];
    if (s.count() == 0) continue;
    const Vector6d mean = s.mean(), sigma = s.sigma();
    out << std::setw(24) << std::left << (model_.subgraphs()[g].default_link + " mean") << std::right;
    for (int k = 0; k < 6; ++k) out << std::setw(9) << mean(k);
    out << "   " << s.count() << "\n"
        << std::setw(24) << std::left << (model_.subgraphs()[g].default_link + " sigma") << std::right;
    for (int k = 0; k < 6; ++k) out << std::setw(9) << sigma(k);
    out << "\n";
  }
  return out.str();
}

}  // namespace forcesim::scenarios::grading