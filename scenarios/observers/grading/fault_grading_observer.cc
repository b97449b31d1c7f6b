#include "scenarios/observers/grading/fault_grading_observer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <sstream>

namespace forcesim::scenarios::grading {
namespace {

constexpr double kEps = 1e-9;
constexpr double kRecoveryFactor = 3;  // error back under this times its rms before the fault

// "0.12 | 0.34", "-" for no samples, into a buffer of 40.
void BeforeAndDuring(const FaultGradingObserver::RmsSum& before, const FaultGradingObserver::RmsSum& during,
                     char* cell) {
  char b[16] = "-", d[16] = "-";
  if (before.count) std::snprintf(b, sizeof(b), "%.3g", before.Rms());
  if (during.count) std::snprintf(d, sizeof(d), "%.3g", during.Rms());
  std::snprintf(cell, 40, "%9s|%-9s", b, d);
}

std::vector<int> All(size_t n) {
  std::vector<int> all(n);
  std::iota(all.begin(), all.end(), 0);
  return all;
}

}  // namespace

double FaultGradingObserver::RmsSum::Rms() const {
  return count > 0 ? std::sqrt(sum_squares / count) : std::numeric_limits<double>::quiet_NaN();
}

FaultGradingObserver::FaultGradingObserver(const session::Session& session, const GradingObserver& grading)
    : grading_(grading) {
  const sim::SensorFaults& faults = session.simulator().sensor_faults();
  for (size_t f = 0; f < faults.faults().size(); ++f) grades_.push_back(MakeGrade(session, faults, f));
  for (const config::ControllerSettings& c : session.scenario().controllers) {
    controller_joints_.push_back(c.setup.joints);
    controller_laws_.push_back(c.law);
  }
  for (FaultGrade& g : grades_) g.fallback_seconds.assign(controller_laws_.size(), 0.0);
}

// Which estimator input a fault's channel is, and which estimates depend on it.
FaultGradingObserver::FaultGrade FaultGradingObserver::MakeGrade(const session::Session& session,
                                                                 const sim::SensorFaults& faults, size_t f) const {
  const sim::SensorFault& fault = faults.faults()[f];
  const sim::SensorFaults::Target target = faults.TargetOf(f);
  const session::SimEstimatorMap& map = session.estimator_map();
  auto estimator_index = [](const std::vector<int>& sim_of_estimator, int sim) {
    return static_cast<int>(std::find(sim_of_estimator.begin(), sim_of_estimator.end(), sim) -
                            sim_of_estimator.begin());
  };
  const estimator::EogModel& model = session.estimator_model();
  FaultGrade g;
  g.channel = fault.channel;
  g.kind = sim::SensorFaultKindNames()[static_cast<int>(fault.kind)];
  g.start = fault.start;
  g.end = fault.start + fault.duration;
  const std::vector<int> all_joints = All(model.num_joints()), all_subgraphs = All(model.subgraphs().size());
  g.unit = target.unit;
  using Unit = sim::SensorFaults::Target::Unit;
  if (target.unit == Unit::kForceTorque) {
    g.index = estimator_index(map.sim_ft_of_estimator_ft, target.index);
    const estimator::EogForceTorqueSensor& s = model.ft_sensors()[g.index];
    g.subgraphs = {s.parent_subgraph, s.child_subgraph};
    for (int j : all_joints) {
      const int subgraph = model.nodes()[model.edges()[model.joint_edges()[j]].child_node].subgraph;
      if (subgraph == s.parent_subgraph || subgraph == s.child_subgraph) g.joints.push_back(j);
    }
  } else if (target.unit == Unit::kImu) {
    if (!model.fixed_base()) g.joints = all_joints, g.subgraphs = all_subgraphs;
  } else if (target.unit == Unit::kJoint) {
    g.index = estimator_index(map.sim_joint_of_estimator_joint, target.index);
    g.joints = all_joints, g.subgraphs = all_subgraphs;
  } else {
    using JointPositions = config::EstimatorScenarioSettings::JointPositions;
    if (session.scenario().estimator.joint_positions != JointPositions::kJointEncoders)
      g.joints = all_joints, g.subgraphs = all_subgraphs;
  }
  g.affects_sim_joint.assign(session.layout().num_joints(), false);
  for (int j : g.joints) g.affects_sim_joint[session.estimator_map().sim_joint_of_estimator_joint[j]] = true;
  return g;
}

estimator::InputFlag FaultGradingObserver::FlagOf(const FaultGrade& g, const estimator::InputFlags& flags) const {
  using Unit = sim::SensorFaults::Target::Unit;
  switch (g.unit) {
    case Unit::kForceTorque:
      return flags.ft[g.index];
    case Unit::kJoint:
      return flags.joints[g.index];
    case Unit::kImu:
      return flags.imu;
    case Unit::kMotor:
      break;
  }
  return estimator::InputFlag::kValid;  // the estimator does not check the motors' encoders
}

// The rms over the affected joints estimated this update of their torque error [N m] (added to
// `sum` when given); NaN when none was estimated.
double FaultGradingObserver::TorqueError(const session::Session& session, const FaultGrade& g, RmsSum* sum) const {
  const Eigen::VectorXd& estimate = session.estimator().data().joint_torques;
  const sim::TruthFrame& truth = session.truth();
  RmsSum update;
  for (int j : g.joints) {
    if (!std::isfinite(estimate(j))) continue;
    const double e = estimate(j) - truth.joint_torque(session.estimator_map().sim_joint_of_estimator_joint[j]);
    update.Add(e);
    if (sum) sum->Add(e);
  }
  return update.Rms();
}

// The affected sub-graphs' external force error [N] where one contact is reported and estimated.
void FaultGradingObserver::ForceError(const session::Session& session, const FaultGrade& g, RmsSum& sum) const {
  const EstimateGrader& grader = grading_.grader();
  for (int s : g.subgraphs) {
    const Eigen::Vector3d& f = session.estimator().data().subgraphs[s].wrench_at_point_in_link.force;
    if (grader.last_truth_valid()[s] && f.allFinite())
      sum.Add((f - grader.last_truth_in_estimate_frame()[s].force).norm());
  }
}

bool FaultGradingObserver::AnyFaultActive(double t) const {
  for (const FaultGrade& g : grades_)
    if (t >= g.start - kEps && t < g.end - kEps) return true;
  return false;
}

void FaultGradingObserver::GradeUpdate(const session::Session& session, FaultGrade& g, double t) {
  const estimator::InputFlag flag = FlagOf(g, session.estimator().data().input_flags);
  const bool flagged =
      flag != estimator::InputFlag::kValid || (g.unit == sim::SensorFaults::Target::Unit::kImu && !g.joints.empty() &&
                                               session.estimator().data().input_flags.all_flagged);
  if (t < g.start - kEps) {
    if (AnyFaultActive(t)) return;  // the baseline is the fault-free run's
    TorqueError(session, g, &g.torque_before);
    ForceError(session, g, g.force_before);
  } else if (t < g.end - kEps) {
    ++g.updates;
    g.flagged += flagged;
    if (flagged && g.detected < 0) g.detected = t, g.flag = estimator::InputFlagName(flag);
    TorqueError(session, g, &g.torque_during);
    ForceError(session, g, g.force_during);
  } else if (g.recovered < 0 && !flagged) {
    const double e = TorqueError(session, g, nullptr);
    const double before = g.torque_before.Rms();
    if (!(e > kRecoveryFactor * before + kEps)) g.recovered = t;  // NaN baseline or no joints: on the flag alone
  }
}

void FaultGradingObserver::CountFallback(const session::Session& session, FaultGrade& g, double t) {
  if (t < g.start - kEps || (g.recovered >= 0 && t >= g.recovered - kEps)) return;
  const controllers::ActuatorCommand& command = session.command();
  for (size_t c = 0; c < controller_joints_.size(); ++c)
    for (int j : controller_joints_[c])
      if (g.affects_sim_joint[j] && command.joint_fallback(j)) {
        g.fallback_seconds[c] += session.timestep();
        break;
      }
}

void FaultGradingObserver::OnTick(const session::Session& session) {
  const double t = session.truth().time;
  const bool graded = session.estimated_this_tick() && t >= GradingStart(session);
  for (FaultGrade& g : grades_) {
    if (graded) GradeUpdate(session, g, t);
    CountFallback(session, g, t);
  }
}

void FaultGradingObserver::Finish(const session::Session&, observer::RunSummary& summary) {
  if (grades_.empty()) return;
  std::ostringstream out;
  out << "\nSensor faults against the truth (published updates; errors rms before | during the fault: the "
         "affected joint torques [N m], external forces [N])\n";
  char line[400];
  std::snprintf(line, sizeof(line), "%-26s %-10s %7s %7s %-22s %9s %19s %19s %10s  %s\n", "channel", "kind", "start",
                "end", "flagged after", "flagged", "torque", "force", "recovered", "fallback");
  out << line;
  for (size_t k = 0; k < grades_.size(); ++k) {
    const FaultGrade& g = grades_[k];
    char detected[64] = "not detected", recovered[32] = "-", end[16] = "end", torque[40], force[40];
    if (g.detected >= 0)
      std::snprintf(detected, sizeof(detected), "%.0f ms (%s)", 1e3 * (g.detected - g.start), g.flag);
    if (g.recovered >= 0)
      std::snprintf(recovered, sizeof(recovered), "+%.0f ms", std::max(0.0, 1e3 * (g.recovered - g.end)));
    if (std::isfinite(g.end)) std::snprintf(end, sizeof(end), "%.3f", g.end);
    std::string fallback;
    for (size_t c = 0; c < controller_laws_.size(); ++c)
      if (g.fallback_seconds[c] > 0) {
        char f[64];
        std::snprintf(f, sizeof(f), "%s%s %.3f s", fallback.empty() ? "" : ", ", controller_laws_[c].c_str(),
                      g.fallback_seconds[c]);
        fallback += f;
      }
    BeforeAndDuring(g.torque_before, g.torque_during, torque);
    BeforeAndDuring(g.force_before, g.force_during, force);
    std::snprintf(line, sizeof(line), "%-26s %-10s %7.3f %7s %-22s %4ld/%-4ld %19s %19s %10s  %s\n", g.channel.c_str(),
                  g.kind.c_str(), g.start, end, detected, g.flagged, g.updates, torque, force, recovered,
                  fallback.empty() ? "none" : fallback.c_str());
    out << line;
    const std::string name = "faults." + std::to_string(k + 1) + ".";
    const double nan = std::numeric_limits<double>::quiet_NaN();
    summary.metrics.emplace_back(name + "detection_delay", g.detected >= 0 ? g.detected - g.start : nan);
    summary.metrics.emplace_back(name + "flagged_updates", static_cast<double>(g.flagged));
    summary.metrics.emplace_back(name + "torque_rms_before", g.torque_before.Rms());
    summary.metrics.emplace_back(name + "torque_rms_during", g.torque_during.Rms());
    summary.metrics.emplace_back(name + "force_rms_before", g.force_before.Rms());
    summary.metrics.emplace_back(name + "force_rms_during", g.force_during.Rms());
    summary.metrics.emplace_back(name + "recovery_delay", g.recovered >= 0 ? g.recovered - g.end : nan);
    for (size_t c = 0; c < controller_laws_.size(); ++c)
      summary.metrics.emplace_back(name + "fallback_seconds." + std::to_string(c + 1), g.fallback_seconds[c]);
  }
  summary.sections += out.str();
}

}  // namespace forcesim::scenarios::grading
