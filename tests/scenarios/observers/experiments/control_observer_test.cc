// The control observer's outputs against the run's own file and a replay: its tracking grades
// (position, desired torque, the virtual torque as seen, all against the truth) equal the ones
// recomputed here from controllers.csv and the replayed truth, the virtual torque the laws saw is
// the estimator's output of the tick before (delivered at the next tick), and the columns carry
// what the laws saw and commanded: an impedance at rest has
// tau_d equal to the virtual torque it saw (y = (tau_d - tau_hat) / I_d = 0), a position law
// tracks no torque (NaN), and the contact flag xi is up while the hand is pushed.
#include "scenarios/observers/experiments/control_observer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "scenarios/app/runner.h"
#include "scenarios/config/scenario.h"
#include "scenarios/observers/recording/csv_reader.h"
#include "scenarios/session/session.h"

namespace forcesim::scenarios::experiments {
namespace {

const std::string kZeroGravity = std::string(FORCESIM_TEST_DATA_DIR) + "/icub_zero_gravity.xml";

// Columns by quantity name, one vector of values each.
std::map<std::string, std::vector<double>> ReadColumns(const std::string& path) {
  std::vector<std::string> names;
  std::map<std::string, std::vector<double>> columns;
  recording::ReadCsvRows(path, [&](const std::vector<std::string>& fields, long line) {
    for (size_t c = 0; c < fields.size(); ++c) {
      if (line == 1)
        names.push_back(recording::ColumnQuantity(fields[c]));
      else
        columns[names[c]].push_back(std::stod(fields[c]));
    }
  });
  return columns;
}

TEST(ControlObserver, ItsGradesEqualTheOnesComputedFromItsFiles) {
  const std::string dir = (std::filesystem::temp_directory_path() / "forcesim_control_observer_test").string();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  session::Session session(config::LoadScenarioText("name: observed\nscene: " + kZeroGravity + R"(
duration: 2.5
estimator: {derivatives: exact, kinematics: fixed_base}
plant: {static_friction: 0}
contact_detection: {calibration_time: 0.2}
decoupling: {load_torque: true}
controllers:
  - {law: impedance, groups: left_arm, gains: {stiffness: 20, damping: 4, inertia: 0.5}}
  - {law: position, groups: [torso, head, right_arm, left_leg, right_leg]}
trajectory:
  - {joint: torso_yaw, type: sine, amplitude: 0.2, frequency: 0.5}
pushes:
  - {link: l_hand, point: [0.06, 0.0, -0.01], force: [0.0, 4.0, -6.0], start: 0.5, duration: 10}
)",
                                                    "<test>", ""));
  ControlObserver observer(session, dir, 1, false);
  app::RunSession(session, {&observer});

  auto control = ReadColumns(dir + "/controllers.csv");
  ASSERT_FALSE(control.empty());
  const size_t rows = control["time"].size();
  EXPECT_EQ(rows, static_cast<size_t>(session.num_ticks()));
  const sim::RobotLayout& layout = session.layout();
  // The truth and the estimator's own outputs are not in controllers.csv: gather them tick by tick
  // from a second run (Reset() replays the first bit for bit).
  session.Reset();
  std::vector<Eigen::VectorXd> q_true, tau_true, tau_estimated;
  while (!session.finished()) {
    session.Step();
    q_true.push_back(session.truth().q);
    tau_true.push_back(session.truth().joint_torque);
    Eigen::VectorXd tau = Eigen::VectorXd::Zero(session.layout().num_joints());
    for (size_t j = 0; j < session.estimator_map().sim_joint_of_estimator_joint.size(); ++j)
      tau(session.estimator_map().sim_joint_of_estimator_joint[j]) = session.estimator().data().joint_torques(j);
    tau_estimated.push_back(tau);
  }
  ASSERT_EQ(q_true.size(), rows);
  int torque_graded = 0;
  for (const ControlObserver::JointGrade& g : observer.grades()) {
    const std::string& name = layout.joint_names[g.joint];
    const std::vector<double>& q_ref = control.at("q_ref." + name);
    const std::vector<double>& tau_d = control.at("tau_desired." + name);
    const std::vector<double>& seen = control.at("tau_hat_seen." + name);
    double sum = 0, torque_sum = 0, seen_sum = 0;
    long torque_n = 0, seen_n = 0;
    for (size_t r = 0; r < rows; ++r) {
      sum += std::pow(q_ref[r] - q_true[r](g.joint), 2);
      if (std::isfinite(tau_d[r])) {
        torque_sum += std::pow(tau_d[r] - tau_true[r](g.joint), 2);
        ++torque_n;
      }
      if (std::isfinite(seen[r])) {
        seen_sum += std::pow(seen[r] - tau_true[r](g.joint), 2);
        ++seen_n;
      }
      // the laws of tick r saw the estimator's torques of tick r - 1 (estimator every 1 ms)
      if (r > 0) {
        ASSERT_EQ(seen[r], tau_estimated[r - 1](g.joint)) << name << " row " << r;
      }
    }
    EXPECT_NEAR(g.PositionRms(), std::sqrt(sum / rows), 1e-12) << name;
    EXPECT_EQ(g.torque_ticks, torque_n) << name;
    if (torque_n > 0) {
      EXPECT_NEAR(g.TorqueRms(), std::sqrt(torque_sum / torque_n), 1e-12) << name;
    }
    EXPECT_NEAR(g.SeenRms(), std::sqrt(seen_sum / seen_n), 1e-12) << name;
    torque_graded += torque_n > 0;
  }
  EXPECT_EQ(torque_graded, 7);  // the impedance-controlled arm; the position law tracks no torque
  for (const ControlObserver::JointGrade& g : observer.grades()) {
    if (layout.joint_names[g.joint] == "torso_yaw") {
      EXPECT_GT(g.PositionRms(), 1e-4);  // a real tracking error
    }
  }
  // The impedance at rest: tau_d equals the virtual torque it saw; the position law tracks no torque.
  EXPECT_NEAR(control.at("tau_desired.l_shoulder_pitch").back(), control.at("tau_hat_seen.l_shoulder_pitch").back(),
              0.05);
  EXPECT_TRUE(std::isfinite(control.at("tau_desired.l_shoulder_pitch").back()));
  EXPECT_TRUE(std::isnan(control.at("tau_desired.torso_pitch").back()));
  EXPECT_EQ(control.at("fallback.l_elbow").back(), 0.0);
  EXPECT_EQ(control.at("y.l_elbow").back(), session.command().joint_acceleration(layout.FindJoint("l_elbow")));
  // xi on the left arm's sensor: down before the push, up at the end.
  const std::vector<double>& xi = control.at("xi.l_arm_ft");
  const std::vector<double>& t = control.at("time");
  for (size_t r = 0; r < rows; ++r)
    if (t[r] > 0.25 && t[r] < 0.49) {
      EXPECT_EQ(xi[r], 0.0) << t[r];
    }
  EXPECT_EQ(xi.back(), 1.0);
  // The duty per motor is what the session commanded last.
  EXPECT_EQ(control.at("duty." + session.simulator().motors().motor_names()[0]).back(),
            session.command().motor_duty(0));
}

}  // namespace
}  // namespace forcesim::scenarios::experiments