#include "scenarios/observers/grading_observer.h"

#include <algorithm>
#include <sstream>

namespace forcesim::scenarios {

double GradingStart(const Session& session) {
  const EstimatorScenarioSettings& es = session.scenario().estimator;
  const int longest = std::max({es.velocity_window, es.acceleration_window, es.imu_window});
  return std::max(kGradingStart, longest * session.estimator_period_ticks() * session.timestep());
}

GradingObserver::GradingObserver(const Session& session)
    : grader_(session.estimator_model(), session.layout(), session.estimator_map()) {}

void GradingObserver::OnTick(const Session& session) {
  const sim::TruthFrame& truth = session.truth();
  if (!session.estimated_this_tick() || truth.time < GradingStart(session)) return;
  grader_.Add(session.estimator().measurements(), session.estimator().data(), truth, session.sensors(),
              truth.link_rotation_world);
}

void GradingObserver::Finish(const Session& session, RunSummary& summary) {
  const EstimatorScenarioSettings& es = session.scenario().estimator;
  std::ostringstream out;
  out << "\nestimator       EOG from " << es.urdf << "\n                kinematics from "
      << (es.fixed_base_kinematics ? "the fixed base" : "the head IMU") << ", joint derivatives "
      << (es.exact_derivatives ? "exact (oracle)" : "by adaptive-window least squares")
      << (es.mass_scale.empty() ? "" : ", with model mass errors") << "; every "
      << session.estimator_period_ticks() * session.timestep() * 1e3 << " ms; graded from t = " << GradingStart(session)
      << " s\n";
  out << grader_.EstimateErrorTable() << grader_.PredictionErrorTable(session.robot());
  summary.sections += out.str();

  const estimator::EogModel& model = session.estimator_model();
  EstimateReport& r = summary.estimates;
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
  summary.metrics.emplace_back("estimator.joint_torque_rms", r.joint_torque_rms);
  summary.metrics.emplace_back("estimator.joint_torque_max", r.joint_torque_max);
  for (size_t g = 0; g < r.subgraphs.size(); ++g) {
    const SixAxisStatistics& e = r.external_error[g];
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
        summary.metrics.emplace_back("estimator." + r.ft_sensors[i] + ".prediction_sigma_" + axes[a], r.prediction_error[i].sigma()(a));
}

}  // namespace forcesim::scenarios
