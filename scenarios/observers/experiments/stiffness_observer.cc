#include "scenarios/observers/experiments/stiffness_observer.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>

#include "scenarios/observers/plots/run_plots.h"
#include "scenarios/observers/recording/csv_writer.h"

namespace forcesim::scenarios::experiments {
namespace {

constexpr double kDegrees = 180.0 / M_PI;

}  // namespace

StiffnessObserver::StiffnessObserver(const session::Session& session, const std::string& output_dir, bool plots,
                                     plots::GnuplotJobs* jobs)
    : output_dir_(output_dir), plots_(plots), jobs_(jobs) {
  const double duration = session.num_ticks() * session.timestep();
  for (const config::ControllerSettings& c : session.scenario().controllers) {
    if (c.law != "impedance") continue;
    // the gains of each phase: the initial ones, then each schedule entry on top
    std::vector<double> starts = {0.0};
    std::vector<std::map<std::string, Eigen::VectorXd>> gains = {c.setup.gains};
    for (const config::ControllerSettings::GainChange& change : c.schedule) {
      std::map<std::string, Eigen::VectorXd> next = gains.back();
      for (const auto& [name, values] : change.gains) next[name] = values;
      starts.push_back(change.time);
      gains.push_back(next);
    }
    for (size_t k = 0; k < c.setup.joints.size(); ++k)
      for (size_t p = 0; p < starts.size(); ++p) {
        Phase phase;
        phase.joint = c.setup.joints[k];
        phase.start = starts[p];
        phase.end = p + 1 < starts.size() ? starts[p + 1] : duration;
        phase.desired_stiffness = gains[p].at("stiffness")(k);
        phases_.push_back(phase);
        torque_offset_.push_back(gains[p].at("torque_offset")(k));
        gravity_scale_.push_back(gains[p].at("gravity_compensation")(k));
      }
  }
}

void StiffnessObserver::OnTick(const session::Session& session) {
  if (phases_.empty() || session.tick() - 1 < next_sample_tick_) return;
  next_sample_tick_ = session.tick() - 1 + std::max(1L, std::lround(kSamplePeriod / session.timestep()));
  const controllers::ControllerInput& in = session.controller_input();
  const sim::TruthFrame& truth = session.truth();
  const double t = in.time;
  for (size_t i = 0; i < phases_.size(); ++i) {
    Phase& p = phases_[i];
    const int j = p.joint;
    if (t < p.start + kSettleTime || t >= p.end) continue;
    if (std::abs(in.joint_velocity_reference(j)) > 1e-9 || std::abs(truth.dq(j)) > kQuasiStaticSpeed) continue;
    const double tau_hat_d = torque_offset_[i] + gravity_scale_[i] * in.gravity_torques(j);
    p.deflection.push_back(truth.q(j) - in.joint_position_reference(j));
    p.external_torque.push_back(tau_hat_d - truth.joint_torque(j));
    p.true_external_torque.push_back(truth.external_joint_torque(j));
  }
}

// The summary's table: per joint and phase K_d, the fit, its interval, r^2, n, and the truth's fit.
std::string StiffnessObserver::Table(const session::Session& session) const {
  const auto& names = session.layout().joint_names;
  std::ostringstream out;
  out << std::fixed
      << "\nimpedance stiffness (thesis Figs. 5.7, 5.8): tau_ext = tau_hat_d - tau against q - q_d, quasi-static "
         "samples every 20 ms, least squares with the 95 % interval; K truth: the true external torque J^T w "
         "against q - q_d on the same samples\n"
      << std::left << std::setw(20) << "joint" << std::right << std::setw(14) << "phase [s]" << std::setw(15)
      << "K_d [Nm/rad]" << std::setw(17) << "K fit [Nm/rad]" << std::setw(12) << "95 % +-" << std::setw(14)
      << "K_d [Nm/deg]" << std::setw(16) << "K fit [Nm/deg]" << std::setw(7) << "r^2" << std::setw(6) << "n"
      << std::setw(17) << "K truth [Nm/rad]" << std::setw(15) << "truth/K_d - 1" << std::setw(16) << "fit/truth - 1"
      << "\n";
  for (const Phase& p : phases_) {
    std::ostringstream phase;
    phase << std::fixed << std::setprecision(1) << p.start << "-" << p.end;
    out << std::left << std::setw(20) << names[p.joint] << std::right << std::setw(14) << phase.str()
        << std::setprecision(2) << std::setw(15) << p.desired_stiffness;
    if (p.fit.valid)
      out << std::setw(17) << p.fit.slope << std::setw(12) << p.fit.slope_half_interval << std::setprecision(3)
          << std::setw(14) << p.desired_stiffness / kDegrees << std::setw(16) << p.fit.slope / kDegrees
          << std::setprecision(2) << std::setw(7) << p.fit.r_squared;
    else
      out << std::setw(17) << "-" << std::setw(12) << "-" << std::setprecision(3) << std::setw(14)
          << p.desired_stiffness / kDegrees << std::setw(16) << "-" << std::setw(7) << "-";
    out << std::setw(6) << p.fit.n;
    if (p.truth_fit.valid && p.fit.valid)
      out << std::setprecision(2) << std::setw(17) << p.truth_fit.slope << std::setprecision(0) << std::setw(14)
          << 100 * (p.truth_fit.slope / p.desired_stiffness - 1) << "%" << std::setw(15)
          << 100 * (p.fit.slope / p.truth_fit.slope - 1) << "%";
    out << "\n";
  }
  return out.str();
}

void StiffnessObserver::WriteCsv(const session::Session& session) const {
  const auto& names = session.layout().joint_names;
  recording::CsvWriter csv(
      output_dir_ + "/stiffness.csv",
      {"joint", "phase_start [s]", "phase_end [s]", "desired_stiffness [N m/rad]", "deflection [rad] {q - q_d}",
       "external_torque [N m] {tau_hat_d - tau}", "true_external_torque [N m] {J^T w of the truth}"});
  for (const Phase& p : phases_)
    for (size_t k = 0; k < p.deflection.size(); ++k)
      csv.Add(names[p.joint])
          .Add(p.start)
          .Add(p.end)
          .Add(p.desired_stiffness)
          .Add(p.deflection[k])
          .Add(p.external_torque[k])
          .Add(p.true_external_torque[k])
          .EndRow();
  csv.Close();
}

void StiffnessObserver::Finish(const session::Session& session, observer::RunSummary& summary) {
  if (phases_.empty()) return;
  for (Phase& p : phases_) {
    p.fit = FitLine(p.deflection, p.external_torque);
    p.truth_fit = FitLine(p.deflection, p.true_external_torque);
  }
  const auto& names = session.layout().joint_names;
  summary.sections += Table(session);
  std::map<int, int> phase_number;  // per joint, counting its phases
  for (const Phase& p : phases_) {
    const std::string prefix = "stiffness." + names[p.joint] + ".phase" + std::to_string(phase_number[p.joint]++) + ".";
    summary.metrics.emplace_back(prefix + "desired", p.desired_stiffness);
    if (!p.fit.valid) continue;
    summary.metrics.emplace_back(prefix + "fit", p.fit.slope);
    summary.metrics.emplace_back(prefix + "half_interval", p.fit.slope_half_interval);
    if (p.truth_fit.valid) summary.metrics.emplace_back(prefix + "fit_truth", p.truth_fit.slope);
  }
  if (output_dir_.empty()) return;
  WriteCsv(session);
  summary.files.push_back(output_dir_ + "/stiffness.csv");
  if (!plots_) return;
  std::vector<plots::StiffnessPlotPhase> plot;
  for (const Phase& p : phases_)
    plot.push_back({names[p.joint], p.start, p.end, p.desired_stiffness, p.fit.valid, p.fit.slope, p.fit.intercept,
                    p.fit.slope_half_interval, p.deflection, p.external_torque});
  plots::WriteAndDraw(jobs_, "stiffness plots ", summary,
                      [&] { return plots::WriteStiffnessPlots(output_dir_, plot); });
}

}  // namespace forcesim::scenarios::experiments