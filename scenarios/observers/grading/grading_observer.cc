#include "scenarios/observers/grading/grading_observer.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace forcesim::scenarios::grading {

double GradingStart(const session::Session& session) {
  return std::max(kGradingStart, session.differentiators_filled_time());
}

GradingObserver::GradingObserver(const session::Session& session)
    : grader_(session.estimator_model(), session.layout(), session.estimator_map()) {}

void GradingObserver::OnTick(const session::Session& session) {
  const sim::TruthFrame& truth = session.truth();
  if (!session.estimated_this_tick() || truth.time < GradingStart(session)) return;
  grader_.Add(session.estimator().measurements(), session.estimator().data(), truth, truth.link_rotation_world);
}

namespace {

// The offset estimator F/T sensor i really had at `time`: the noise's and the faults'.
spatial::Wrench TrueOffset(const session::Session& session, size_t i, double time) {
  const int sim = session.estimator_map().sim_ft_of_estimator_ft[i];
  const spatial::Wrench noise = session.simulator().noise().ForceTorqueOffset(sim, time);
  const spatial::Wrench faults = session.simulator().sensor_faults().ForceTorqueOffset(sim, time);
  return {noise.force + faults.force, noise.torque + faults.torque};
}

}  // namespace

// Each recalibration's offsets, before and after, against the true ones at its middle, per sensor.
void GradingObserver::RecalibrationTables(const session::Session& session, std::ostream& out,
                                          observer::RunSummary& summary) {
  const estimator::EogModel& model = session.estimator_model();
  const auto& recalibrations = session.ft_offset_recalibrations();
  for (size_t k = 0; k < recalibrations.size(); ++k) {
    const estimator::FtOffsetRecalibration& r = recalibrations[k];
    if (r.end < 0) {
      out << "\nF/T offsets     recalibration " << k + 1 << " from t = " << r.start
          << " s: still under way at the end of the run\n";
      continue;
    }
    const double middle = (r.start + r.end) / 2;
    out << "\nF/T offsets     recalibrated from t = " << r.start << " to " << r.end << " s"
        << (r.requested ? ", the contact detector quiet" : "")
        << " (measured minus predicted; before, after, true at the middle), sensor frame [N | N m]\n";
    char line[256];
    for (size_t i = 0; i < model.ft_sensors().size(); ++i) {
      const spatial::Wrench truth = TrueOffset(session, i, middle);
      std::snprintf(line, sizeof(line), "%-16s %8.3f %8.3f %8.3f | %8.3f %8.3f %8.3f | %8.3f %8.3f %8.3f force\n",
                    model.ft_sensors()[i].name.c_str(), r.before[i].force.x(), r.before[i].force.y(),
                    r.before[i].force.z(), r.after[i].force.x(), r.after[i].force.y(), r.after[i].force.z(),
                    truth.force.x(), truth.force.y(), truth.force.z());
      out << line;
      const std::string name = "estimator." + model.ft_sensors()[i].name + ".recalibration" + std::to_string(k + 1);
      summary.metrics.emplace_back(name + ".offset_force_error_before", (r.before[i].force - truth.force).norm());
      summary.metrics.emplace_back(name + ".offset_force_error", (r.after[i].force - truth.force).norm());
      summary.metrics.emplace_back(name + ".offset_torque_error", (r.after[i].torque - truth.torque).norm());
    }
  }
  if (const size_t missed = session.ft_offset_recalibrations_not_reached())
    out << "\nF/T offsets     " << missed << " scheduled recalibration(s) not reached before the end of the run\n";
  if (!recalibrations.empty())
    summary.metrics.emplace_back("estimator.recalibrations", static_cast<double>(recalibrations.size()));
}

// The start-up F/T offsets the estimator found against those the sensors really had (the truth,
// at the middle of the calibration window), per sensor in its frame.
void GradingObserver::OffsetTable(const session::Session& session, const estimator::FtOffsetCalibration& calibration,
                                  std::ostream& out, observer::RunSummary& summary) {
  const estimator::EogModel& model = session.estimator_model();
  const double middle = session.ft_offset_calibration_start() +
                        (calibration.samples() - 1) * session.estimator_period_ticks() * session.timestep() / 2;
  out << "\nF/T offsets     estimated over " << calibration.samples()
      << " samples from t = " << session.ft_offset_calibration_start()
      << " s (measured minus predicted) against the truth, sensor frame [N | N m]\n";
  char line[256];
  std::snprintf(line, sizeof(line), "%-16s %26s %26s %22s %22s\n", "sensor", "estimated force", "true force",
                "estimated moment", "true moment");
  out << line;
  for (size_t i = 0; i < model.ft_sensors().size(); ++i) {
    if (calibration.samples_used(static_cast<int>(i)) == 0) {
      std::snprintf(line, sizeof(line), "%-16s not calibrated: the skin reported its distal side touched throughout\n",
                    model.ft_sensors()[i].name.c_str());
      out << line;
      continue;
    }
    const spatial::Wrench& estimated = calibration.offsets()[i];
    const spatial::Wrench truth = TrueOffset(session, i, middle);
    std::snprintf(line, sizeof(line),
                  "%-16s %8.3f %8.3f %8.3f  %8.3f %8.3f %8.3f  %6.3f %6.3f %6.3f  %6.3f %6.3f %6.3f\n",
                  model.ft_sensors()[i].name.c_str(), estimated.force.x(), estimated.force.y(), estimated.force.z(),
                  truth.force.x(), truth.force.y(), truth.force.z(), estimated.torque.x(), estimated.torque.y(),
                  estimated.torque.z(), truth.torque.x(), truth.torque.y(), truth.torque.z());
    out << line;
    const std::string name = "estimator." + model.ft_sensors()[i].name;
    summary.metrics.emplace_back(name + ".offset_force_error", (estimated.force - truth.force).norm());
    summary.metrics.emplace_back(name + ".offset_torque_error", (estimated.torque - truth.torque).norm());
    summary.metrics.emplace_back(name + ".true_offset_force", truth.force.norm());
  }
  if (!calibration.done()) out << "(the run ended before the calibration did)\n";
}

void GradingObserver::Finish(const session::Session& session, observer::RunSummary& summary) {
  const config::EstimatorScenarioSettings& es = session.scenario().estimator;
  std::ostringstream out;
  out << "\nestimator       EOG from " << es.urdf << "\n                kinematics from "
      << (es.fixed_base_kinematics ? "the fixed base" : "the head IMU") << ", joint derivatives "
      << (es.exact_derivatives ? "exact (oracle)" : "by adaptive-window least squares")
      << (es.mass_scale.empty() && es.com_shift.empty() && es.inertia_scale.empty() ? "" : ", with model errors")
      << "; every " << session.estimator_period_ticks() * session.timestep() * 1e3
      << " ms; graded from t = " << GradingStart(session) << " s\n";
  out << grader_.EstimateErrorTable() << grader_.PredictionErrorTable(session.robot());
  if (const estimator::FtOffsetCalibration* calibration = session.ft_offset_calibration())
    OffsetTable(session, *calibration, out, summary);
  RecalibrationTables(session, out, summary);
  summary.sections += out.str();

  const estimator::EogModel& model = session.estimator_model();
  observer::EstimateReport& r = summary.estimates;
  for (size_t i = 0; i < model.ft_sensors().size(); ++i) {
    r.ft_sensors.push_back(model.ft_sensors()[i].name);
    r.prediction_error.push_back(grader_.prediction_error(static_cast<int>(i)));
  }
  for (size_t g = 0; g < model.subgraphs().size(); ++g) {
    r.subgraphs.push_back(model.subgraphs()[g].default_link);
    r.external_error.push_back(grader_.external_error(static_cast<int>(g)));
  }
  r.joint_torque_rms = grader_.joint_torque_rms();
  r.joint_torque_max = grader_.joint_torque_max_abs_error();
  if (std::isfinite(r.joint_torque_rms)) {  // none over no graded tick: a sweep shows it as missing, not as 0
    summary.metrics.emplace_back("estimator.joint_torque_rms", r.joint_torque_rms);
    summary.metrics.emplace_back("estimator.joint_torque_max", r.joint_torque_max);
  }
  for (size_t g = 0; g < r.subgraphs.size(); ++g) {
    const observer::SixAxisStatistics& e = r.external_error[g];
    if (e.count() == 0) continue;
    const Eigen::Matrix<double, 6, 1> rms = e.rms();
    summary.metrics.emplace_back("estimator.external." + r.subgraphs[g] + ".force_rms", rms.head<3>().norm());
    summary.metrics.emplace_back("estimator.external." + r.subgraphs[g] + ".torque_rms", rms.tail<3>().norm());
    summary.metrics.emplace_back("estimator.external." + r.subgraphs[g] + ".ticks", static_cast<double>(e.count()));
  }
  const char* axes[] = {"fx", "fy", "fz", "mx", "my", "mz"};
  for (size_t i = 0; i < r.ft_sensors.size(); ++i)
    if (r.prediction_error[i].count() > 1)
      for (int a = 0; a < 6; ++a)
        summary.metrics.emplace_back("estimator." + r.ft_sensors[i] + ".prediction_sigma_" + axes[a],
                                     r.prediction_error[i].sigma()(a));
  for (size_t i = 0; i < r.ft_sensors.size(); ++i)
    if (r.prediction_error[i].count() > 0)
      for (int a = 0; a < 6; ++a)
        summary.metrics.emplace_back("estimator." + r.ft_sensors[i] + ".prediction_mean_" + axes[a],
                                     r.prediction_error[i].mean()(a));
}

}  // namespace forcesim::scenarios::grading