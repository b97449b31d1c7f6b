// What a run writes and grades of its estimates: the grader's arithmetic on crafted estimates
// (torque errors are averaged over the ticks in which each torque was determined; several contacts
// leave some undetermined, NaN), and the least squares of two contacts in the CSV files.
#include "scenarios/observers/grading/estimate_grading.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>

#include "scenarios/app/runner.h"
#include "scenarios/config/scenario.h"
#include "scenarios/observers/recording/csv_reader.h"
#include "scenarios/session/session.h"
#include "tests/support/files.h"

namespace forcesim::scenarios::grading {
namespace {

TEST(EstimateGrader, TorqueErrorsSkipUndeterminedTicksAndDivideByTheTicksUsed) {
  const config::Scenario s = config::LoadScenarioText("name: grading\nscene: icub_mjcf/icub.xml\nduration: 0.1\n",
                                                      "grading.yaml", std::string(FORCESIM_SOURCE_DIR) + "/scenarios");
  session::Session session(s);
  session.Reset();
  session.Step();
  const session::SimEstimatorMap& map = session.estimator_map();
  const sim::TruthFrame& truth = session.truth();
  EstimateGrader grader(session.estimator_model(), session.layout(), map);
  estimator::EogData estimate = session.estimator().data();
  const int n = session.estimator_model().num_joints();
  for (int j = 0; j < n; ++j) estimate.joint_torques(j) = truth.joint_torque(map.sim_joint_of_estimator_joint[j]);
  const double exact_joint0 = estimate.joint_torques(0);
  for (int tick = 0; tick < 10; ++tick) {
    // joint 0: 1 N m off on even ticks, undetermined on odd ones; the others exact
    estimate.joint_torques(0) = tick % 2 ? std::numeric_limits<double>::quiet_NaN() : exact_joint0 + 1.0;
    grader.Add(session.estimator().measurements(), estimate, truth, truth.link_rotation_world);
  }
  EXPECT_DOUBLE_EQ(grader.joint_torque_rms(0), 1.0);  // over its 5 graded ticks, not 10 (0.707)
  EXPECT_DOUBLE_EQ(grader.joint_torque_rms(1), 0.0);
  EXPECT_DOUBLE_EQ(grader.joint_torque_rms(), std::sqrt(5.0 / (5 + 10.0 * (n - 1))));
  EXPECT_DOUBLE_EQ(grader.joint_torque_max_abs_error(), 1.0);
}

// Two pushes on the left arm's sub-graph: estimates.csv gives its rank (5) and residual (0: pure
// forces explain the resultant), and estimates_contact_forces.csv one row per contact and tick.
TEST(EstimatesCsv, TwoContactsInOneSubgraphGiveTheirForcesAndTheResidual) {
  const std::string text = R"(
name: two_contacts
scene: icub_mjcf/icub.xml
duration: 0.2
estimator: {derivatives: exact}
pushes:
  - {link: l_forearm, point: [0.01, 0.08, 0.01], force: [2, -3, 4], start: 0.05, duration: 0.1}
  - {link: l_hand, point: [0.05, 0.0, -0.01], force: [-1, 5, 2], start: 0.05, duration: 0.1}
)";
  config::Scenario s =
      config::LoadScenarioText(text, "two_contacts.yaml", std::string(FORCESIM_SOURCE_DIR) + "/scenarios");
  s.output.video.enabled = false;
  app::RunOptions options;
  options.plots = false;
  options.output_root = test_support::TestTempDir();
  app::RunScenario(s, options);
  const std::string dir = options.output_root + "/two_contacts";
  std::map<std::string, size_t> column;
  int two_contact_rows = 0;
  recording::ReadCsvRows(dir + "/estimates.csv", [&](const std::vector<std::string>& f, long line) {
    if (line == 1) {
      for (size_t i = 0; i < f.size(); ++i) column[recording::ColumnQuantity(f[i])] = i;
      return;
    }
    if (std::stod(f[column.at("external_hat.l_hand_dh_frame.contacts")]) != 2) return;
    ++two_contact_rows;
    EXPECT_EQ(std::stod(f[column.at("external_hat.l_hand_dh_frame.rank")]), 5);
    EXPECT_LT(std::stod(f[column.at("external_hat.l_hand_dh_frame.residual")]), 1e-8);
  });
  EXPECT_GT(two_contact_rows, 90);
  std::map<double, int> rows_per_tick;
  recording::ReadCsvRows(dir + "/estimates_contact_forces.csv", [&](const std::vector<std::string>& f, long line) {
    if (line == 1) {
      EXPECT_EQ(f[1], "subgraph");
      return;
    }
    EXPECT_EQ(f[1], "l_hand_dh_frame");
    EXPECT_TRUE(f[2] == "l_forearm" || f[2] == "l_hand") << f[2];
    ++rows_per_tick[std::stod(f[0])];
  });
  EXPECT_EQ(static_cast<int>(rows_per_tick.size()), two_contact_rows);
  for (const auto& [time, rows] : rows_per_tick) EXPECT_EQ(rows, 2) << time;
}

// Statistics over too few samples are not defined (NaN), never a perfect 0: no RMS without a
// sample, no sample standard deviation below two; two samples a and b give |a - b| / sqrt(2).
TEST(SixAxisStatistics, TooFewSamplesGiveNoStatistic) {
  observer::SixAxisStatistics s;
  EXPECT_TRUE(s.rms().array().isNaN().all());
  EXPECT_TRUE(s.sigma().array().isNaN().all());
  Eigen::Matrix<double, 6, 1> a, b;
  a << 1, -2, 3, 0, 0.5, -0.25;
  b << 3, -2, -1, 4, 0.5, 0.75;
  s.Add(a);
  EXPECT_TRUE(s.sigma().array().isNaN().all());
  for (int k = 0; k < 6; ++k) EXPECT_DOUBLE_EQ(s.rms()(k), std::abs(a(k)));
  s.Add(b);
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(s.sigma()(k), std::abs(a(k) - b(k)) / std::sqrt(2.0), 1e-15) << k;
    EXPECT_NEAR(s.rms()(k), std::sqrt((a(k) * a(k) + b(k) * b(k)) / 2), 1e-15) << k;
  }
}

// The thesis' Table 4.1 rows appear beside the thesis robot's graded sensors only: another robot
// with the same limb labels (iCubGenova02's arms) gets its own rows alone.
TEST(PredictionErrorTable, TheThesisRowsOnlyForTheThesisRobot) {
  std::vector<observer::SixAxisStatistics> errors(2);
  Eigen::Matrix<double, 6, 1> a, b;
  a << 1, 2, 3, 0.1, 0.2, 0.3;
  b << 3, 2, 1, 0.3, 0.2, 0.1;
  for (auto& e : errors) e.Add(a), e.Add(b);
  robot::RobotConfig robot;
  robot.ft_sensors = {{"r_arm_ft", "right arm"}, {"l_arm_ft", "left arm"}};
  const std::vector<std::string> names = {"r_arm_ft", "l_arm_ft"};
  const std::string other = FormatPredictionErrorTable(robot, names, errors);
  EXPECT_NE(other.find("right arm mean             2.0000   2.0000   2.0000"), std::string::npos) << other;
  EXPECT_EQ(other.find("thesis", other.find("(thesis Table 4.1 layout)") + 2), std::string::npos)
      << other;  // only the title's
  robot.thesis_robot = true;
  const std::string thesis = FormatPredictionErrorTable(robot, names, errors);
  EXPECT_NE(thesis.find("  thesis sigma (5 of 6)    0.5845   0.7550"), std::string::npos) << thesis;  // right arm
  EXPECT_NE(thesis.find("  thesis mean (5 of 6)    -0.0908   0.8699"), std::string::npos) << thesis;  // left arm
}

}  // namespace
}  // namespace forcesim::scenarios::grading