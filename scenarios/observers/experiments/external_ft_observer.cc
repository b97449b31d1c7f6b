#include "scenarios/observers/experiments/external_ft_observer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "estimator/jacobian_transpose.h"
#include "scenarios/observers/plots/run_plots.h"

namespace forcesim::scenarios::experiments {
namespace {
using Vector6d = Eigen::Matrix<double, 6, 1>;
}  // namespace

ExternalFtObserver::ExternalFtObserver(const session::Session& session, const std::string& output_dir, bool plots,
                                       plots::GnuplotJobs* jobs, recording::RunLog* log)
    : output_dir_(output_dir), plots_(plots), jobs_(jobs), sensor_(*session.scenario().external_ft, session.layout()) {
  const estimator::EogModel& model = session.estimator_model();
  link_ = model.FindLink(session.scenario().external_ft->link);
  if (link_ < 0)
    throw robot::InputError(session.scenario().source + ": external_ft.link: '" + session.scenario().external_ft->link +
                            "' is not a link of the estimator's URDF " + session.scenario().estimator.urdf);
  subgraph_ = model.nodes()[model.link_frames()[link_].node].subgraph;
  for (int node = model.link_frames()[link_].node; model.nodes()[node].parent_edge >= 0;) {
    const estimator::EogEdge& e = model.edges()[model.nodes()[node].parent_edge];
    if (e.joint >= 0) chain_.insert(chain_.begin(), e.joint);
    node = e.parent_node;
  }
  jt_w_ = internal_sum_ = internal_ = unit_jt_ = Eigen::VectorXd::Zero(model.num_joints());
  torque_sum_sq_.assign(chain_.size(), 0.0);
  torque_largest_.assign(chain_.size(), 0.0);
  if (session.scenario().joint_torque_sensors) {
    const auto& settings = *session.scenario().joint_torque_sensors;
    torque_sensors_ = std::make_unique<sim::JointTorqueSensors>(settings, session.layout());
    const auto& virtual_joints = session.scenario().joint_torque_virtual_joints;
    for (int j : chain_) {
      const std::string& name = model.joint_names()[j];
      const auto sensor = std::find(settings.joints.begin(), settings.joints.end(), name);
      const bool is_virtual = std::find(virtual_joints.begin(), virtual_joints.end(), name) != virtual_joints.end();
      if (sensor == settings.joints.end() && !is_virtual) continue;
      sensed_.push_back(j);
      sensor_of_.push_back(sensor == settings.joints.end() ? -1 : static_cast<int>(sensor - settings.joints.begin()));
    }
    for (const auto& names : {settings.joints, virtual_joints})
      for (const std::string& n : names)
        if (std::none_of(sensed_.begin(), sensed_.end(), [&](int j) { return model.joint_names()[j] == n; }))
          throw robot::InputError(session.scenario().source + ": joint_torque_sensors: '" + n +
                                  "' is not between the root and external_ft.link " + model.link_names()[link_]);
    const auto n = static_cast<Eigen::Index>(sensed_.size());
    tau_s_ = tau_s_sum_ = tau_s_internal_ = Eigen::VectorXd::Zero(n);
    jt_sensed_ = Eigen::MatrixXd::Zero(n, 6);
    tau_s_sum_sq_.assign(sensed_.size(), 0.0);
  }
  if (output_dir_.empty()) return;
  std::vector<std::string> c{"time [s]"};
  const std::string frame = " {" + model.link_names()[link_] + " frame at the sensor}";
  for (const char* who : {"w_external_sensor", "w_estimate", "w_true"})
    for (const char* q :
         {"force.x [N]", "force.y [N]", "force.z [N]", "torque.x [N m]", "torque.y [N m]", "torque.z [N m]"})
      c.push_back(std::string(who) + "." + q + frame);
  for (int j : chain_) {
    c.push_back("tau_E." + model.joint_names()[j] + " [N m] {-J^T w_external_sensor}");
    c.push_back("tau_E_hat." + model.joint_names()[j] + " [N m] {tau_hat - tau_hat_I}");
  }
  for (size_t k = 0; k < sensed_.size(); ++k) {
    const std::string& name = model.joint_names()[sensed_[k]];
    c.push_back("tau_s." + name + (sensor_of_[k] < 0 ? " [N m] {virtual: tau_hat}" : " [N m] {joint torque sensor}"));
    c.push_back("tau_v." + name + " [N m] {tau_hat}");
  }
  if (!sensed_.empty())
    for (const char* q :
         {"force.x [N]", "force.y [N]", "force.z [N]", "torque.x [N m]", "torque.y [N m]", "torque.z [N m]"})
      c.push_back(std::string("w_tau.") + q + frame + " {-(J_m^T)^+ (tau_s - tau_s_I)}");
  csv_ = log ? log->Table("external_ft", c, plots_)
             : std::make_unique<recording::CsvWriter>(output_dir_ + "/external_ft.csv", c);
  csv_file_ = !log || log->csv() || plots_;
}

void ExternalFtObserver::OnTick(const session::Session& session) {
  if (!session.estimated_this_tick()) return;
  const sim::TruthFrame& truth = session.truth();
  spatial::Wrench measured;
  const bool touched = sensor_.Read(truth, measured);
  const estimator::EogData& data = session.estimator().data();
  if (torque_sensors_) {
    torque_sensors_->Read(truth, sensor_reading_);
    for (size_t k = 0; k < sensed_.size(); ++k)
      tau_s_(k) = sensor_of_[k] >= 0 ? sensor_reading_(sensor_of_[k]) : data.joint_torques(sensed_[k]);
  }
  const estimator::SubgraphEstimate& estimate = data.subgraphs[subgraph_];
  if (!touched) {
    // the still robot between contacts: tau_hat^I, the mean estimate from kSettleTime after the
    // previous contact on
    if (in_contact_) {
      in_contact_ = false;
      last_contact_end_ = truth.time;
      internal_sum_.setZero();
      tau_s_sum_.setZero();
      internal_count_ = 0;
    }
    if (truth.time >= last_contact_end_ + kSettleTime) {
      internal_sum_ += data.joint_torques;
      if (torque_sensors_) tau_s_sum_ += tau_s_;
      ++internal_count_;
    }
    return;
  }
  if (!in_contact_) {
    in_contact_ = true;
    if (internal_count_ > 0) {
      internal_ = internal_sum_ / static_cast<double>(internal_count_);
      if (torque_sensors_) tau_s_internal_ = tau_s_sum_ / static_cast<double>(internal_count_);
    }
  }
  if (estimate.num_contacts != 1 || estimate.link != link_) return;
  const Eigen::Vector3d& sensor_point = sensor_.settings().point_in_link;
  const spatial::Wrench estimated =
      spatial::ShiftWrench(estimate.wrench_at_point_in_link, estimate.point_in_link, sensor_point);
  const spatial::Wrench truth_wrench = sensor_.TrueWrench(truth);
  wrench_vs_sensor_.Add(observer::Stack(estimated) - observer::Stack(measured));
  wrench_vs_truth_.Add(observer::Stack(estimated) - observer::Stack(truth_wrench));
  sensor_vs_truth_.Add(observer::Stack(measured) - observer::Stack(truth_wrench));
  estimator::JacobianTransposeWrench(session.estimator_model(), data, link_, sensor_point, measured, jt_w_);
  for (size_t k = 0; k < chain_.size(); ++k) {
    const int j = chain_[k];
    const double tau_e = -jt_w_(j), tau_e_hat = data.joint_torques(j) - internal_(j);
    torque_sum_sq_[k] += (tau_e_hat - tau_e) * (tau_e_hat - tau_e);
    torque_largest_[k] = std::max(torque_largest_[k], std::abs(tau_e));
  }
  Vector6d w_tau = Vector6d::Zero();
  if (torque_sensors_) {
    // J_m^T column by column: the sensed joints' torques of a unit wrench at the sensor
    for (int axis = 0; axis < 6; ++axis) {
      spatial::Wrench unit;
      (axis < 3 ? unit.force : unit.torque)(axis % 3) = 1;
      estimator::JacobianTransposeWrench(session.estimator_model(), data, link_, sensor_point, unit, unit_jt_);
      for (size_t k = 0; k < sensed_.size(); ++k) jt_sensed_(k, axis) = unit_jt_(sensed_[k]);
    }
    // eq. 6.3 with zeta = 0: the minimum-norm least-squares wrench; tau_s - tau_s^I = -J_m^T w
    svd_.compute(jt_sensed_, Eigen::ComputeThinU | Eigen::ComputeThinV);
    w_tau = -svd_.solve(tau_s_ - tau_s_internal_);
    rank_ = std::max(rank_, static_cast<int>(svd_.rank()));
    w_tau_vs_sensor_.Add(w_tau - observer::Stack(measured));
    for (size_t k = 0; k < sensed_.size(); ++k) {
      const double e = (tau_s_(k) - tau_s_internal_(k)) + jt_w_(sensed_[k]);
      tau_s_sum_sq_[k] += e * e;
    }
  }
  if (!csv_) return;
  csv_->Add(truth.time).Add(measured.force).Add(measured.torque).Add(estimated.force).Add(estimated.torque);
  csv_->Add(truth_wrench.force).Add(truth_wrench.torque);
  for (int j : chain_) csv_->Add(-jt_w_(j)).Add(data.joint_torques(j) - internal_(j));
  for (size_t k = 0; k < sensed_.size(); ++k) csv_->Add(tau_s_(k)).Add(data.joint_torques(sensed_[k]));
  if (torque_sensors_)
    for (int a = 0; a < 6; ++a) csv_->Add(w_tau(a));
  csv_->EndRow();
}

std::vector<double> ExternalFtObserver::torque_rms() const {
  std::vector<double> rms;
  for (double s : torque_sum_sq_) rms.push_back(samples() > 0 ? std::sqrt(s / static_cast<double>(samples())) : 0);
  return rms;
}

void ExternalFtObserver::Finish(const session::Session& session, observer::RunSummary& summary) {
  const estimator::EogModel& model = session.estimator_model();
  std::ostringstream out;
  char line[200];
  out << "\nexternal F/T     on " << model.link_names()[link_] << " (thesis Figs. 4.11, 4.12): " << samples()
      << " estimates in contact; wrench at the sensor, link frame\n";
  auto row = [&](const char* what, const observer::SixAxisStatistics& e) {
    const Vector6d rms = e.rms();
    std::snprintf(line, sizeof(line), "%-34s rms |f| %7.3f N   rms |mu| %7.4f N m\n", what, rms.head<3>().norm(),
                  rms.tail<3>().norm());
    out << line;
  };
  const bool graded = samples() > 0;  // statistics over no sample are not a perfect 0
  if (!graded) {
    out << "  not graded: no estimate in contact\n";
  } else {
    row("estimate - external sensor", wrench_vs_sensor_);
    row("estimate - truth", wrench_vs_truth_);
    row("external sensor - truth (its noise)", sensor_vs_truth_);
    out << "external joint torques: -J^T w^E of the sensor against tau_hat - tau_hat^I (before the contact)\n";
    const std::vector<double> rms = torque_rms();
    for (size_t k = 0; k < chain_.size(); ++k) {
      const std::string& joint = model.joint_names()[chain_[k]];
      std::snprintf(line, sizeof(line), "  %-20s rms error %7.4f N m   largest |tau^E| %7.4f N m\n", joint.c_str(),
                    rms[k], torque_largest_[k]);
      out << line;
      summary.metrics.emplace_back("external_ft." + joint + ".torque_rms", rms[k]);
    }
    if (torque_sensors_) {
      out << "joint torque sensors (the v2.0 arm, Figs. 6.8, 6.9): rank of J_m^T " << rank_ << " of 6 over "
          << sensed_.size() << " sensed joints; w_tau = -(J_m^T)^+ (tau_s - tau_s^I)\n";
      row("w_tau - external sensor", w_tau_vs_sensor_);
      for (size_t k = 0; k < sensed_.size(); ++k) {
        const std::string& joint = model.joint_names()[sensed_[k]];
        const double r = samples() > 0 ? std::sqrt(tau_s_sum_sq_[k] / static_cast<double>(samples())) : 0;
        std::snprintf(line, sizeof(line), "  %-20s %-7s (tau_s - tau_s^I) - tau^E rms %7.4f N m   offset %7.4f N m\n",
                      joint.c_str(), sensor_of_[k] < 0 ? "virtual" : "sensor", r,
                      sensor_of_[k] < 0 ? 0.0 : torque_sensors_->offsets()(sensor_of_[k]));
        out << line;
        summary.metrics.emplace_back("joint_torque_sensors." + joint + ".torque_rms", r);
      }
      summary.metrics.emplace_back("joint_torque_sensors.rank", rank_);
      summary.metrics.emplace_back("joint_torque_sensors.force_rms", w_tau_vs_sensor_.rms().head<3>().norm());
      summary.metrics.emplace_back("joint_torque_sensors.torque_rms", w_tau_vs_sensor_.rms().tail<3>().norm());
    }
  }
  summary.sections += out.str();
  if (graded) {
    summary.metrics.emplace_back("external_ft.force_rms", wrench_vs_sensor_.rms().head<3>().norm());
    summary.metrics.emplace_back("external_ft.torque_rms", wrench_vs_sensor_.rms().tail<3>().norm());
  }
  summary.metrics.emplace_back("external_ft.samples", static_cast<double>(samples()));
  if (!csv_) return;
  if (csv_file_) summary.files.push_back(output_dir_ + "/external_ft.csv");
  csv_->Close();
  csv_.reset();
  if (!plots_) return;
  std::vector<std::string> joints;
  for (int j : chain_) joints.push_back(model.joint_names()[j]);
  plots::WriteAndDraw(jobs_, "ext. F/T plots  ", summary,
                      [&] { return plots::WriteExternalFtPlots(output_dir_, joints); });
  if (!torque_sensors_) return;
  std::vector<std::string> sensed;
  for (int j : sensed_) sensed.push_back(model.joint_names()[j]);
  plots::WriteAndDraw(jobs_, "torque plots    ", summary,
                      [&] { return plots::WriteJointTorqueSensorPlots(output_dir_, joints, sensed); });
}

}  // namespace forcesim::scenarios::experiments