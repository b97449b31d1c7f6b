// The stiffness fit of the impedance experiment (thesis Figs. 5.7, 5.8). The least-squares line
// and its 95 % interval against a worked example; then the right arm at the thesis' pose, pushed at
// three scheduled stiffnesses: with the motors' friction off and ideal sensors the fitted stiffness
// of every joint is its K_d within 5 %; with the thesis-era plant and sensors it still rises with
// K_d (the physical result), only blurred.
#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/app/runner.h"
#include "scenarios/config/scenario.h"
#include "scenarios/observers/experiments/stiffness_observer.h"
#include "scenarios/session/session.h"

namespace forcesim::scenarios::experiments {
namespace {

TEST(LineFit, MatchesAWorkedExample) {
  // x = 1..4, y = 2.1, 3.9, 6.2, 7.8: Sxx = 5, Sxy = 9.7, Syy = 18.9, slope 1.94, intercept 0.15,
  // fitted 2.09, 4.03, 5.97, 7.91, residuals 0.01, -0.13, 0.23, -0.11 (sum of squares 0.082),
  // s^2 = 0.041, SE = sqrt(0.041 / 5), t(0.975, 2 dof) = 4.302653 (tables), r^2 = 1 - 0.082 / 18.9
  const LineFit fit = FitLine({1, 2, 3, 4}, {2.1, 3.9, 6.2, 7.8});
  ASSERT_TRUE(fit.valid);
  EXPECT_NEAR(fit.slope, 1.94, 1e-12);
  EXPECT_NEAR(fit.intercept, 0.15, 1e-12);
  EXPECT_NEAR(fit.slope_standard_error, std::sqrt(0.041 / 5), 1e-12);
  EXPECT_NEAR(fit.slope_half_interval, 4.302653 * std::sqrt(0.041 / 5), 1e-6);
  EXPECT_NEAR(fit.r_squared, 1 - 0.082 / 18.9, 1e-12);
  // an exact line: no spread
  const LineFit exact = FitLine({0, 1, 2, 5}, {1, 4, 7, 16});
  EXPECT_NEAR(exact.slope, 3, 1e-12);
  EXPECT_NEAR(exact.slope_half_interval, 0, 1e-9);
  EXPECT_FALSE(FitLine({1, 1, 1}, {1, 2, 3}).valid);  // no spread in x
  EXPECT_FALSE(FitLine({1, 2}, {1, 2}).valid);        // too few points
}

// The right arm at q_d = [-30, 37, 6, 73] deg, three phases at 34.4, 17.2 and 5.73 N m/rad, each
// with two push levels at the hand (3.5 s each in the soft phase, whose slow pole K_d / D_d = 2/s
// needs them); `extra` sets noise and plant.
config::Scenario ThreeStiffnesses(const std::string& extra) {
  return config::LoadScenarioText(R"(name: stiffness
scene: icub_mjcf/scene.xml
duration: 18.0
estimator: {period: 0.01}
gravity_compensation: {period: 0.01}
decoupling: {load_torque: true}
controllers:
  - law: impedance
    groups: [r_shoulder_pitch, r_shoulder_roll, r_shoulder_yaw, r_elbow]
    gains: {stiffness: 34.4, damping: 2.86, inertia: 0.05, gravity_compensation: 1}
    schedule:
      - {time: 6.0, gains: {stiffness: 17.2}}
      - {time: 10.0, gains: {stiffness: 5.73}}
  - law: position
    groups: [torso, head, left_arm, left_leg, right_leg, r_wrist_prosup, r_wrist_pitch, r_wrist_yaw]
    gains: {kp: 400, kd: 40, ki: 2000, integral_limit: 1}
trajectory:
  - {joint: r_shoulder_pitch, type: waypoints, points: [[1.5, -0.5236]]}
  - {joint: r_shoulder_roll, type: waypoints, points: [[1.5, 0.6458]]}
  - {joint: r_shoulder_yaw, type: waypoints, points: [[1.5, 0.1047]]}
  - {joint: r_elbow, type: waypoints, points: [[1.5, 1.2741]]}
pushes:
  - {link: r_hand, force: [0, 0, -8], start: 3.0, duration: 1.5}
  - {link: r_hand, force: [0, 0, -16], start: 4.5, duration: 1.5}
  - {link: r_hand, force: [0, 0, -4], start: 7.0, duration: 1.5}
  - {link: r_hand, force: [0, 0, -8], start: 8.5, duration: 1.5}
  - {link: r_hand, force: [0, 0, -1.5], start: 11.0, duration: 3.5}
  - {link: r_hand, force: [0, 0, -3], start: 14.5, duration: 3.5}
)" + extra,
                                  "<test>", "");
}

std::vector<StiffnessObserver::Phase> FitStiffness(const config::Scenario& scenario) {
  session::Session session(scenario);
  StiffnessObserver observer(session, "", false);
  app::RunSession(session, {&observer});
  return observer.phases();
}

// Ideal sensors, no friction: the fit, and the one from the true external torques, give K_d.
TEST(StiffnessObserver, WithoutFrictionTheFittedStiffnessIsTheDesiredOne) {
  const auto phases = FitStiffness(ThreeStiffnesses("noise: ideal\nplant: {static_friction: 0}\n"));
  ASSERT_EQ(phases.size(), 12u);  // 4 joints x 3 phases
  for (const auto& p : phases) {
    ASSERT_TRUE(p.fit.valid) << p.joint << " " << p.start;
    EXPECT_GT(p.fit.n, 50) << p.joint << " " << p.start;
    EXPECT_NEAR(p.fit.slope, p.desired_stiffness, 0.05 * p.desired_stiffness) << p.joint << " " << p.start;
    // from the truth alone (MuJoCo's external wrenches through J^T): the same, and the fit's
    ASSERT_TRUE(p.truth_fit.valid) << p.joint << " " << p.start;
    EXPECT_NEAR(p.truth_fit.slope, p.desired_stiffness, 0.05 * p.desired_stiffness) << p.joint << " " << p.start;
    EXPECT_NEAR(p.truth_fit.slope, p.fit.slope, 0.02 * p.desired_stiffness) << p.joint << " " << p.start;
  }
}

TEST(StiffnessObserver, OnTheThesisHardwareTheStiffnessStillRisesWithTheDesiredOne) {
  const auto phases = FitStiffness(ThreeStiffnesses("noise: icub_2010\n"));
  ASSERT_EQ(phases.size(), 12u);
  double worst_stiff = 0;
  for (size_t k = 0; k < phases.size(); k += 3) {  // per joint: phases at 34.4, 17.2, 5.73
    ASSERT_TRUE(phases[k].fit.valid && phases[k + 1].fit.valid);
    EXPECT_GT(phases[k].fit.slope, phases[k + 1].fit.slope) << phases[k].joint;
    worst_stiff = std::max(worst_stiff, std::abs(phases[k].fit.slope - 34.4) / 34.4);
  }
  EXPECT_LT(worst_stiff, 0.5);  // the stiffest phase within 50 % on every joint (friction blurs the rest)
}

}  // namespace
}  // namespace forcesim::scenarios::experiments