#include "scenarios/observers/experiments/control_observer.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "scenarios/observers/plots/run_plots.h"

namespace forcesim::scenarios::experiments {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDegrees = 180.0 / M_PI;

}  // namespace

double ControlObserver::JointGrade::PositionRms() const {
  return ticks ? std::sqrt(position_sum_squares / ticks) : kNaN;
}
double ControlObserver::JointGrade::TorqueRms() const {
  return torque_ticks ? std::sqrt(torque_sum_squares / torque_ticks) : kNaN;
}
double ControlObserver::JointGrade::SeenRms() const {
  return seen_ticks ? std::sqrt(seen_sum_squares / seen_ticks) : kNaN;
}

std::vector<std::string> ControlObserver::Columns(const session::Session& session) {
  std::vector<std::string> c = {"time [s]"};
  const auto& names = session.layout().joint_names;
  for (const config::ControllerSettings& s : session.scenario().controllers) {
    const controllers::ControlLawInfo* info = controllers::FindControlLaw(s.law);
    const bool y = info && info->output == controllers::ActuatorCommand::Kind::kJointAcceleration;
    for (int j : s.setup.joints) {
      const std::string& n = names[j];
      c.push_back("q_ref." + n + " [rad]");
      c.push_back("q_encoder." + n + " [rad]");
      c.push_back("tau_desired." + n + " [N m] {NaN: no torque tracked}");
      c.push_back("tau_hat_seen." + n + " [N m] {virtual torque as the law saw it; NaN: none}");
      c.push_back("tau_gravity." + n + " [N m] {gravity compensator; eq. 6.5}");
      c.push_back(y ? "y." + n + " [rad/s^2] {decoupled input; eq. 5.24}" : "tau_command." + n + " [N m]");
      c.push_back("fallback." + n + " {1: holding position}");
    }
  }
  if (session.simulator().has_motors())
    for (const std::string& m : session.simulator().motors().motor_names())
      c.push_back("duty." + m + " {boards' PWM units}");
  if (session.contact_detector())
    for (const auto& s : session.estimator_model().ft_sensors()) {
      c.push_back("xi." + s.name + " {1: contact detected; eq. 6.1}");
      c.push_back("contact_residual." + s.name + " {[N] force residual or [-] wrench residual; eq. 6.1}");
    }
  return c;
}

ControlObserver::ControlObserver(const session::Session& session, const std::string& output_dir, int every_ticks,
                                 bool plots, plots::GnuplotJobs* jobs, recording::RunLog* log)
    : output_dir_(output_dir), every_ticks_(every_ticks), plots_(plots), jobs_(jobs) {
  for (const config::ControllerSettings& s : session.scenario().controllers) {
    const controllers::ControlLawInfo* info = controllers::FindControlLaw(s.law);
    for (int j : s.setup.joints) {
      JointGrade g;
      g.joint = j;
      g.law = s.law;
      g.q_min = std::numeric_limits<double>::infinity();
      g.q_max = -g.q_min;
      grades_.push_back(g);
      acceleration_output_.push_back(info && info->output == controllers::ActuatorCommand::Kind::kJointAcceleration);
    }
  }
  if (!output_dir_.empty() && !grades_.empty())
    csv_ = log ? log->Table("controllers", Columns(session))
               : std::make_unique<recording::CsvWriter>(output_dir_ + "/controllers.csv", Columns(session));
  csv_file_ = !log || log->csv();
  if (plots_ && csv_)  // the whole run's plot extract, allocated once
    plot_rows_.reserve(static_cast<size_t>(session.num_ticks() / kPlotStrideTicks + 1) * (1 + 5 * grades_.size()));
}

void ControlObserver::OnTick(const session::Session& session) {
  const controllers::ControllerInput& in = session.controller_input();
  const controllers::ActuatorCommand& cmd = session.command();
  const sim::TruthFrame& truth = session.truth();
  const double dt = session.timestep();
  for (JointGrade& g : grades_) {
    const int j = g.joint;
    // the reference and command of tick k act over [t_k, t_k+1); the truth frame is of t_k
    const double e_q = in.joint_position_reference(j) - truth.q(j);
    ++g.ticks;
    g.position_sum_squares += e_q * e_q;
    g.position_max = std::max(g.position_max, std::abs(e_q));
    g.q_min = std::min(g.q_min, truth.q(j));
    g.q_max = std::max(g.q_max, truth.q(j));
    g.final_error = e_q;
    if (cmd.joint_fallback(j)) g.fallback_seconds += dt;
    const double tau_d = cmd.desired_torque(j);
    if (std::isfinite(tau_d)) {
      const double e = tau_d - truth.joint_torque(j);
      ++g.torque_ticks;
      g.torque_sum_squares += e * e;
      g.torque_max = std::max(g.torque_max, std::abs(e));
    }
    const double seen = in.virtual_joint_torques(j);
    if (std::isfinite(seen)) {
      const double e = seen - truth.joint_torque(j);
      ++g.seen_ticks;
      g.seen_sum_squares += e * e;
    }
  }
  if (plots_ && csv_ && (session.tick() - 1) % kPlotStrideTicks == 0) {
    plot_rows_.push_back(truth.time);
    for (const JointGrade& g : grades_) {
      const int j = g.joint;
      for (double v : {in.joint_position_reference(j), truth.q(j), cmd.desired_torque(j), in.virtual_joint_torques(j),
                       truth.joint_torque(j)})
        plot_rows_.push_back(v);
    }
  }
  if (!csv_ || (session.tick() - 1) % every_ticks_ != 0) return;
  csv_->Add(truth.time);
  for (size_t k = 0; k < grades_.size(); ++k) {
    const int j = grades_[k].joint;
    csv_->Add(in.joint_position_reference(j))
        .Add(session.law_joint_positions()(j))
        .Add(cmd.desired_torque(j))
        .Add(in.virtual_joint_torques(j))
        .Add(in.gravity_torques(j))
        .Add(acceleration_output_[k] ? cmd.joint_acceleration(j) : cmd.joint_torque(j))
        .Add(static_cast<double>(cmd.joint_fallback(j)));
  }
  if (session.simulator().has_motors())
    for (Eigen::Index m = 0; m < cmd.motor_duty.size(); ++m) csv_->Add(cmd.motor_duty(m));
  if (const estimator::ContactDetector* d = session.contact_detector())
    for (size_t i = 0; i < d->contact().size(); ++i) csv_->Add(d->contact()[i] ? 1.0 : 0.0).Add(d->residual()[i]);
  csv_->EndRow();
}

void ControlObserver::Finish(const session::Session& session, observer::RunSummary& summary) {
  if (grades_.empty()) return;
  const auto& names = session.layout().joint_names;
  std::ostringstream out;
  out << std::fixed
      << "\ncontrol: tracking against the truth over the whole run (q_ref - q; tau_d - tau; tau^ as the law saw it - "
         "tau)\n"
      << std::left << std::setw(24) << "joint" << std::setw(11) << "law" << std::right << std::setw(11) << "q RMS[deg]"
      << std::setw(11) << "q max[deg]" << std::setw(12) << "tau RMS[Nm]" << std::setw(12) << "tau max[Nm]"
      << std::setw(14) << "tau^ err [Nm]" << std::setw(14) << "fallback [s]"
      << "\n";
  auto cell = [&](double v, int width, int precision) {
    if (std::isfinite(v))
      out << std::setw(width) << std::setprecision(precision) << v;
    else
      out << std::setw(width) << "-";
  };
  for (const JointGrade& g : grades_) {
    out << std::left << std::setw(24) << names[g.joint] << std::setw(11) << g.law << std::right;
    cell(g.PositionRms() * kDegrees, 11, 3);
    cell(g.position_max * kDegrees, 11, 3);
    cell(g.TorqueRms(), 12, 4);
    cell(g.torque_ticks ? g.torque_max : kNaN, 12, 4);
    cell(g.SeenRms(), 14, 4);
    cell(g.fallback_seconds, 14, 3);
    out << "\n";
  }
  summary.sections += out.str();
  for (const JointGrade& g : grades_) {
    const std::string prefix = "control." + names[g.joint] + ".";
    summary.metrics.emplace_back(prefix + "q_rms_deg", g.PositionRms() * kDegrees);
    summary.metrics.emplace_back(prefix + "q_max_deg", g.position_max * kDegrees);
    summary.metrics.emplace_back(prefix + "q_final_error_deg", g.final_error * kDegrees);
    if (g.torque_ticks > 0) summary.metrics.emplace_back(prefix + "tau_rms", g.TorqueRms());
    if (g.seen_ticks > 0) summary.metrics.emplace_back(prefix + "tau_hat_seen_rms", g.SeenRms());
    summary.metrics.emplace_back(prefix + "fallback_seconds", g.fallback_seconds);
  }
  if (!csv_) return;
  csv_->Close();  // complete before the plots read it; a failed write is the run's error
  csv_.reset();
  if (csv_file_) summary.files.push_back(output_dir_ + "/controllers.csv");
  if (!plots_) return;
  // At most six joints, in the scenario's order: those whose law tracks a torque first, then
  // those that moved most; a joint that moved less than 0.2 deg and tracks no torque is left out.
  auto score = [&](size_t k) {
    const JointGrade& g = grades_[k];
    return (g.torque_ticks > 0 ? 1e3 : 0.0) + (g.q_max - g.q_min);
  };
  std::vector<size_t> order;
  for (size_t k = 0; k < grades_.size(); ++k)
    if (grades_[k].torque_ticks > 0 || grades_[k].q_max - grades_[k].q_min > 0.2 / kDegrees) order.push_back(k);
  if (order.empty())
    for (size_t k = 0; k < grades_.size(); ++k) order.push_back(k);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return score(a) > score(b); });
  order.resize(std::min<size_t>(6, order.size()));
  std::sort(order.begin(), order.end());
  std::vector<std::string> joints;
  for (size_t k : order) joints.push_back(names[grades_[k].joint]);
  plots::WriteAndDraw(jobs_, "control plots   ", summary, [&] {
    std::filesystem::create_directories(output_dir_ + "/plots");
    // one file per joint, positions in degrees: gnuplot reads a file once per curve and
    // parses every field of it, and an expression in `using` costs it a signal mask per point
    const size_t width = 1 + 5 * grades_.size();
    for (size_t k : order) {
      const std::string& joint = names[grades_[k].joint];
      recording::CsvWriter data(
          output_dir_ + "/" + plots::ControlPlotDataFile(joint),
          {"time [s]", "q_ref [deg]", "q_true [deg]", "tau_desired [N m]", "tau_hat_seen [N m]", "tau_true [N m]"},
          recording::kPlotSignificantDigits);
      for (size_t row = 0; row + width <= plot_rows_.size(); row += width) {
        const double* joint_row = &plot_rows_[row + 1 + 5 * k];
        data.Add(plot_rows_[row]).Add(joint_row[0] * kDegrees).Add(joint_row[1] * kDegrees);
        for (size_t c = 2; c < 5; ++c) data.Add(joint_row[c]);
        data.EndRow();
      }
      data.Close();
    }
    return plots::WriteControlPlots(output_dir_, joints);
  });
}

}  // namespace forcesim::scenarios::experiments