// The EOG estimator against the truth where constraint forces act: ideal sensors, exact joint
// derivatives and the skin's contact locations; every sub-graph has one contact link, so its
// unknown wrench is determined and the estimates must equal the truth to 1e-8.
//  - the free-floating robot standing on both feet (several contact points per sole, which the
//    skin reports as one contact at their centroid: any set of contact forces on one link is one
//    wrench there), with an elbow pressed into its limit (a joint-space constraint force the
//    transmitted torque carries);
//  - the robot on its pole with its left leg swung across into the right one: a contact between
//    two sub-graphs (the lower legs), felt by the skin on both links.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "scenarios/app/runner.h"
#include "scenarios/config/scenario.h"
#include "scenarios/observers/grading/grading_observer.h"
#include "scenarios/session/session.h"

namespace forcesim::scenarios {
namespace {

const std::string kScenarios = std::string(FORCESIM_SOURCE_DIR) + "/scenarios/";
constexpr double kExact = 1e-8;

// Runs the session; counts ticks with a self-contact and with the given joint at its limit.
struct ConstraintCounts {
  int self_contact_ticks = 0, limit_ticks = 0, floor_contact_points = 0;
};
ConstraintCounts RunCounting(session::Session& session, grading::GradingObserver& grading,
                             const std::string& limited_joint) {
  ConstraintCounts counts;
  const mjModel* m = session.simulator().model();
  const int joint = limited_joint.empty() ? -1 : mj_name2id(m, mjOBJ_JOINT, limited_joint.c_str());
  session.Reset();
  while (!session.finished()) {
    session.Step();
    grading.OnTick(session);
    const mjData* d = session.simulator().data();
    for (int c = 0; c < d->nefc; ++c)
      if (d->efc_type[c] == mjCNSTR_LIMIT_JOINT && d->efc_id[c] == joint) {
        ++counts.limit_ticks;
        break;
      }
    const sim::TruthFrame& truth = session.truth();
    bool self = false;
    int floor = 0;
    for (const sim::ContactTruth& contact : truth.contacts) {
      self |= contact.other_link >= 0;
      floor += contact.other_link < 0;
    }
    counts.self_contact_ticks += self;
    counts.floor_contact_points = std::max(counts.floor_contact_points, floor);
  }
  return counts;
}

void ExpectExact(const session::Session& session, const grading::GradingObserver& grading,
                 const std::vector<std::string>& contact_subgraphs) {
  const grading::EstimateGrader& grader = grading.grader();
  EXPECT_LT(grader.joint_torque_max_abs_error(), kExact) << "N m";
  std::cout << "worst joint-torque error " << grader.joint_torque_max_abs_error() << " N m\n";
  const estimator::EogModel& model = session.estimator_model();
  for (const std::string& name : contact_subgraphs) {
    int g = -1;
    for (size_t k = 0; k < model.subgraphs().size(); ++k)
      if (model.subgraphs()[k].default_link == name) g = static_cast<int>(k);
    ASSERT_GE(g, 0) << name;
    const observer::SixAxisStatistics& e = grader.external_error(g);
    EXPECT_GT(e.count(), 100) << name << ": too few ticks with exactly one contact";
    EXPECT_LT(e.max_abs().maxCoeff(), kExact) << name;
    std::cout << name << ": worst external-wrench error " << e.max_abs().maxCoeff() << " over " << e.count()
              << " ticks\n";
  }
}

TEST(EogConstraintExactness, StandingOnBothFeetWithAnElbowAtItsLimit) {
  // l_elbow's range ends at 106 deg (1.85 rad): its reference 2.2 rad presses it into the limit
  const config::Scenario s = config::LoadScenarioFile(
      kScenarios + "stand_push.yaml", {{"noise", "ideal"},
                                       {"estimator.derivatives", "exact"},
                                       {"pushes", "[]"},
                                       {"duration", "1.5"},
                                       {"trajectory", "[{joint: l_elbow, type: waypoints, points: [[0.3, 2.2]]}]"}});
  session::Session session(s);
  grading::GradingObserver grading(session);
  const ConstraintCounts counts = RunCounting(session, grading, "l_elbow");
  EXPECT_GT(counts.limit_ticks, 500);
  EXPECT_GE(counts.floor_contact_points, 6);  // several points per sole
  ExpectExact(session, grading, {"l_sole", "r_sole"});
}

TEST(EogConstraintExactness, ASelfContactBetweenTheLegs) {
  // l_hip_roll toward -0.8 rad swings the left leg across: the lower legs press on each other
  const config::Scenario s =
      config::LoadScenarioFile(kScenarios + "yoga_realistic.yaml",
                               {{"noise", "ideal"},
                                {"estimator.derivatives", "exact"},
                                {"estimator.ft_offset_calibration", "false"},
                                {"duration", "2.0"},
                                {"trajectory_start", "0"},
                                {"trajectory", "[{joint: l_hip_roll, type: waypoints, points: [[1.0, -0.8]]}]"}});
  session::Session session(s);
  grading::GradingObserver grading(session);
  const ConstraintCounts counts = RunCounting(session, grading, "");
  EXPECT_GT(counts.self_contact_ticks, 800);
  EXPECT_EQ(counts.floor_contact_points, 0);
  const sim::TruthFrame& truth = session.truth();
  const int l = session.layout().FindLink("l_lower_leg"), r = session.layout().FindLink("r_lower_leg");
  EXPECT_TRUE(truth.external[l].active && truth.external[r].active);
  EXPECT_GT(truth.external[l].wrench_at_point_in_world.force.norm(), 1.0);  // they press [N]
  ExpectExact(session, grading, {"l_sole", "r_sole"});                      // the legs' sub-graphs
}

}  // namespace
}  // namespace forcesim::scenarios
