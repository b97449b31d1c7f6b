// Shortened runs of the shipped experiments, asserting their physical result (not their numbers):
// a push anywhere on the arm, located by the skin, is estimated from the proximal F/T sensor as
// well on the upper arm as on the hand (scenarios/arm_pushes.yaml); the gravity compensator removes
// most of an impedance-controlled arm's sag (scenarios/impedance_gravity.yaml, Fig. 6.12); tracking
// improves with the stiffness and the torque integral (Figs. 5.9, 5.10) and with the back-EMF
// compensation (Figs. 5.1, 5.2); the external palm sensor agrees with the estimate (Figs. 4.11, 4.12);
// the hand's touch on a table is detected at the arm's F/T sensor (Fig. 6.4); four joint torques
// cannot give the external wrench (Figs. 6.8, 6.9); crawling makes and breaks contacts on every
// limb, and the estimates follow them (Fig. 4.5); the impedance's measured stiffness follows the
// desired one, within the motors' friction (Figs. 5.7, 5.8).
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "scenarios/app/runner.h"
#include "scenarios/config/scenario.h"
#include "scenarios/observers/experiments/contact_detection_observer.h"
#include "scenarios/observers/experiments/control_observer.h"
#include "scenarios/observers/experiments/external_ft_observer.h"
#include "scenarios/observers/experiments/limb_contact_observer.h"
#include "scenarios/observers/experiments/stiffness_observer.h"
#include "scenarios/observers/grading/grading_observer.h"
#include "scenarios/session/session.h"

namespace forcesim::scenarios {
namespace {

const std::string kScenarios = std::string(FORCESIM_SOURCE_DIR) + "/scenarios/";

TEST(Experiments, APushOnTheUpperArmIsEstimatedAsWellAsOneOnTheHand) {
  for (const char* link : {"l_upper_arm", "l_forearm", "l_hand"}) {
    const config::Scenario s =
        config::LoadScenarioFile(kScenarios + "arm_pushes.yaml", {{"pushes[0].link", link}, {"duration", "2.0"}});
    session::Session session(s);
    grading::GradingObserver grading(session);
    app::RunSession(session, {&grading});
    const estimator::EogModel& model = session.estimator_model();
    const int arm = model.nodes()[model.link_frames()[model.FindLink(link)].node].subgraph;
    const observer::SixAxisStatistics& e = grading.grader().external_error(arm);
    EXPECT_GT(e.count(), 90) << link;  // 1 s of one-contact estimates, every 10 ms
    const double push = s.pushes[0].force_world.norm();
    // the thesis' sensors and observer (10 ms, offsets calibrated at start-up)
    EXPECT_LT(e.rms().head<3>().norm(), 0.2 * push) << link;
    EXPECT_LT(e.rms().tail<3>().norm(), 0.2) << link;  // [N m]
  }
}

TEST(Experiments, GravityCompensationRemovesMostOfTheImpedancesSag) {
  auto final_errors = [](const char* gravity_compensation) {
    const config::Scenario s =
        config::LoadScenarioFile(kScenarios + "impedance_gravity.yaml",
                                 {{"duration", "5.0"},
                                  {"controllers[0].gains.gravity_compensation", gravity_compensation},
                                  {"trajectory",
                                   "[{joint: r_shoulder_pitch, type: waypoints, points: [[1.5, -0.5236]]}, "
                                   "{joint: r_shoulder_roll, type: waypoints, points: [[1.5, 0.6458]]}, "
                                   "{joint: r_shoulder_yaw, type: waypoints, points: [[1.5, 0.1047]]}, "
                                   "{joint: r_elbow, type: waypoints, points: [[1.5, 1.2741]]}]"}});
    session::Session session(s);
    experiments::ControlObserver control(session, "", 1, false);
    app::RunSession(session, {&control});
    std::map<std::string, double> errors;
    for (const auto& g : control.grades()) errors[session.layout().joint_names[g.joint]] = std::abs(g.final_error);
    return errors;
  };
  const auto without = final_errors("0"), with = final_errors("1");
  for (const char* joint : {"r_shoulder_pitch", "r_elbow"}) {
    EXPECT_GT(without.at(joint), 0.02) << joint;                  // tau_g / K_d: degrees
    EXPECT_LT(with.at(joint), 0.3 * without.at(joint)) << joint;  // down to the friction band
  }
}

// RMS tracking error [deg] of the right arm's impedance-controlled joints over the movement of
// scenarios/impedance_gravity.yaml (shortened to its 8 s of motion), with `overrides`.
std::map<std::string, double> TrackingRms(const std::vector<config::ScenarioOverride>& overrides) {
  std::vector<config::ScenarioOverride> all = {{"duration", "8.0"}};
  all.insert(all.end(), overrides.begin(), overrides.end());
  const config::Scenario s = config::LoadScenarioFile(kScenarios + "impedance_gravity.yaml", all);
  session::Session session(s);
  experiments::ControlObserver control(session, "", 1, false);
  app::RunSession(session, {&control});
  std::map<std::string, double> rms;
  for (const auto& g : control.grades()) rms[session.layout().joint_names[g.joint]] = g.PositionRms() * 180 / M_PI;
  return rms;
}

// Figs. 5.9 and 5.10 (scenarios/sweeps/tracking_stiffness.yaml, tracking_integral.yaml): a stiffer
// impedance tracks better, and at the softest stiffness the torque integral makes up for it.
TEST(Experiments, TrackingImprovesWithTheStiffnessAndWithTheIntegral) {
  const auto soft = TrackingRms({{"controllers[0].gains.stiffness", "5.73"}, {"controllers[0].gains.ki", "0"}});
  const auto stiff = TrackingRms({{"controllers[0].gains.stiffness", "34.4"}, {"controllers[0].gains.ki", "0"}});
  const auto soft_integral =
      TrackingRms({{"controllers[0].gains.stiffness", "5.73"}, {"controllers[0].gains.ki", "5"}});
  for (const char* joint : {"r_shoulder_pitch", "r_elbow"}) {           // the two that move
    EXPECT_GT(soft.at(joint), 1.0) << joint;                            // degrees of lag at 0.1 N m/deg
    EXPECT_LT(stiff.at(joint), 0.4 * soft.at(joint)) << joint;          // six times stiffer
    EXPECT_LT(soft_integral.at(joint), 0.6 * soft.at(joint)) << joint;  // measured 0.23 (pitch), 0.50 (elbow)
  }
}

// Figs. 5.1 and 5.2 (scenarios/sweeps/back_emf_damping.yaml): compensating the motors' back-EMF
// in the decoupled input (eq. 5.25) lowers the tracking error.
TEST(Experiments, BackEmfCompensationLowersTheTrackingError) {
  const auto without = TrackingRms({{"decoupling.back_emf_compensation", "0"}});
  const auto with = TrackingRms({{"decoupling.back_emf_compensation", "1"}});
  for (const char* joint : {"r_shoulder_pitch", "r_elbow"}) {
    EXPECT_LT(with.at(joint), 0.7 * without.at(joint)) << joint;
    EXPECT_GT(with.at(joint), 0.05) << joint;  // still some lag: the law, not a replay
  }
}

// Figs. 6.8 and 6.9 (scenarios/v2_arm.yaml, its first two stimuli): the v2.0 arm's joint torque
// sensors follow -J^T w^E of the external forearm sensor as well as the virtual torques do, but
// the external wrench from four joint torques (eq. 6.3) cannot be right: J_m^T has rank 4, and
// its error is several times the EOG's from the proximal F/T.
TEST(Experiments, FourJointTorquesCannotGiveTheExternalWrench) {
  const config::Scenario s = config::LoadScenarioFile(kScenarios + "v2_arm.yaml", {{"duration", "3.8"}});
  session::Session session(s);
  experiments::ExternalFtObserver external(session, "", false);
  app::RunSession(session, {&external});
  EXPECT_GT(external.samples(), 150);
  EXPECT_EQ(external.joint_torque_rank(), 4);
  ASSERT_EQ(external.sensed_joints().size(), 4u);
  const double eog = external.estimate_minus_sensor().rms().head<3>().norm();
  const double from_joint_torques = external.joint_torque_wrench_minus_sensor().rms().head<3>().norm();
  EXPECT_LT(eog, 1.5);                     // [N], against pushes of about 5 N
  EXPECT_GT(from_joint_torques, 2 * eog);  // what lies in the null space of J_m^T is lost
}

// Fig. 6.4 (scenarios/table_contact.yaml): the left hand comes down onto a table, rests on it and
// lifts off; eq. 6.1 at the arm's proximal F/T sensor detects the touch and the lift-off within a
// few estimator updates and the other limbs see nothing.
TEST(Experiments, TheHandOnTheTableIsDetectedAtTheArmsSensorOnly) {
  const config::Scenario s = config::LoadScenarioFile(kScenarios + "table_contact.yaml");
  session::Session session(s);
  experiments::ContactDetectionObserver detection(session);
  app::RunSession(session, {&detection});
  const auto& sensors = session.estimator_model().ft_sensors();
  for (size_t i = 0; i < sensors.size(); ++i) {
    const auto& g = detection.grades()[i];
    if (sensors[i].name == "l_arm_ft") {
      EXPECT_GE(g.onsets, 1);
      EXPECT_EQ(g.detected_onsets, g.onsets);
      EXPECT_LE(g.worst_onset_latency, 0.05);  // [s]: five updates of the 10 ms observer
      EXPECT_LE(g.worst_offset_latency, 0.1);
      EXPECT_LT(g.missed_seconds, 0.1);          // of about 2.7 s of contact
      EXPECT_LT(g.false_positive_seconds, 0.5);  // the fast lift before the touch
    } else {
      EXPECT_EQ(g.onsets, 0) << sensors[i].name;
      EXPECT_LT(g.false_positive_seconds, 0.1) << sensors[i].name;
    }
  }
  // metrics: a latency only where there was an onset to time (no 0 for the other sensors)
  observer::RunSummary summary;
  detection.Finish(session, summary);
  auto has = [&](const std::string& name) {
    for (const auto& [n, v] : summary.metrics)
      if (n == name) return true;
    return false;
  };
  EXPECT_TRUE(has("contact.l_arm_ft.onset_latency"));
  EXPECT_TRUE(has("contact.l_arm_ft.offset_latency"));
  EXPECT_FALSE(has("contact.r_arm_ft.onset_latency"));
  EXPECT_FALSE(has("contact.r_leg_ft.offset_latency"));
  EXPECT_TRUE(has("contact.r_arm_ft.false_positive_seconds"));
}

// Today's front end (wholeBodyDynamics' 3 Hz low-pass filters) against the thesis' on the table
// contact (Fig. 6.4): the hand's landing is detected later, by about the filters' lag (measured
// 0.27 s against 0), and none is missed altogether.
TEST(Experiments, TodaysLowPassFrontEndDetectsTheTableLater) {
  auto latency = [](const std::string& front_end) {
    session::Session session(
        config::LoadScenarioFile(kScenarios + "table_contact.yaml", {{"estimator.front_end", front_end}}));
    experiments::ContactDetectionObserver detection(session);
    app::RunSession(session, {&detection});
    const auto& sensors = session.estimator_model().ft_sensors();
    for (size_t i = 0; i < sensors.size(); ++i)
      if (sensors[i].name == "l_arm_ft") {
        EXPECT_EQ(detection.grades()[i].detected_onsets, detection.grades()[i].onsets) << front_end;
        return detection.grades()[i].worst_onset_latency;
      }
    ADD_FAILURE() << "no l_arm_ft";
    return 0.0;
  };
  const double windows = latency("adaptive_windows"), low_pass = latency("whole_body_dynamics");
  EXPECT_LE(windows, 0.05);
  EXPECT_GT(low_pass, windows + 0.1);  // more than two of the filters' 53 ms time constants
  EXPECT_LT(low_pass, 0.5);
}

// Figs. 4.11 and 4.12 (scenarios/palm_push.yaml, its first two stimuli: 0.5 s to settle, so the
// calibration and tau_hat^I are those of the still arm): the estimate from the
// proximal F/T follows the external palm sensor, and tau_hat - tau_hat^I follows -J^T w^E on the
// arm's joints.
TEST(Experiments, TheExternalPalmSensorAndTheEstimateAgree) {
  const config::Scenario s = config::LoadScenarioFile(kScenarios + "palm_push.yaml", {{"duration", "3.8"}});
  session::Session session(s);
  experiments::ExternalFtObserver palm(session, "", false);
  app::RunSession(session, {&palm});
  EXPECT_GT(palm.samples(), 150);  // two 1 s stimuli every 10 ms
  // the stimuli reach 6.2 N: measured 0.80 N (estimate - sensor) and 0.65 N (estimate - truth)
  EXPECT_LT(palm.estimate_minus_sensor().rms().head<3>().norm(), 1.5);
  EXPECT_LT(palm.estimate_minus_truth().rms().head<3>().norm(), 1.5);
  const std::vector<double> rms = palm.torque_rms();
  const estimator::EogModel& model = session.estimator_model();
  int checked = 0;
  for (size_t k = 0; k < palm.chain_joints().size(); ++k) {
    const std::string& joint = model.joint_names()[palm.chain_joints()[k]];
    if (joint != "l_shoulder_pitch" && joint != "l_shoulder_roll" && joint != "l_elbow") continue;
    EXPECT_GT(palm.torque_largest()[k], 0.3) << joint;           // the stimuli load it
    EXPECT_LT(rms[k], 0.3 * palm.torque_largest()[k]) << joint;  // measured 7-9 %
    ++checked;
  }
  EXPECT_EQ(checked, 3);
}

// scenarios/crawl.yaml as shipped. With ideal sensors and exact derivatives the estimates follow
// every contact exactly, and where the left leg touches at two places (knee and toes) the
// resultant is exact while the split between the two is not determined; with the thesis' sensors
// the estimates stay close to the truth.
TEST(Experiments, CrawlingMakesAndBreaksContactsOnEveryLimbAndTheEstimatesFollow) {
  auto run = [](const std::vector<config::ScenarioOverride>& overrides) {
    session::Session session(config::LoadScenarioFile(kScenarios + "crawl.yaml", overrides));
    experiments::LimbContactObserver limbs(session);
    app::RunSession(session, {&limbs});
    const estimator::EogModel& model = session.estimator_model();
    std::map<std::string, experiments::LimbContactObserver::SubgraphGrade> grades;
    for (size_t g = 0; g < model.subgraphs().size(); ++g) grades[model.subgraphs()[g].default_link] = limbs.grades()[g];
    return grades;
  };
  const std::vector<std::string> limbs{"l_hand_dh_frame", "r_hand_dh_frame", "l_sole", "r_sole"};

  auto exact = run({{"noise", "ideal"}, {"estimator.derivatives", "exact"}});
  EXPECT_EQ(exact.at("root_link").updates_by_contacts[1] + exact.at("root_link").updates_by_contacts[2], 0);
  for (const std::string& limb : limbs) {
    const auto& g = exact.at(limb);
    EXPECT_GE(g.onsets, 2) << limb;                    // lifted and put down twice
    EXPECT_LE(g.onsets, 6) << limb;                    // and a few bounces of 10-30 ms, no chatter
    EXPECT_GE(g.updates_by_contacts[0], 20) << limb;   // at least 0.2 s off the floor
    EXPECT_GE(g.updates_by_contacts[1], 400) << limb;  // [10 ms updates]
    EXPECT_LT(g.skin_truth_mismatch, 10) << limb;
    EXPECT_GT(g.TrueForceRms(), 30.0) << limb;        // [N]: the limb carries weight
    EXPECT_LT(g.OneContactErrorRms(), 1e-6) << limb;  // [N]
  }
  const auto& leg = exact.at("l_sole");
  EXPECT_GE(leg.updates_by_contacts[2], 50);  // knee and toes together for 0.5 s or more
  EXPECT_LT(leg.ResultantErrorRms(), 1e-6);
  EXPECT_EQ(leg.graded_several, leg.updates_by_contacts[2]);
  EXPECT_NEAR(leg.rank_sum / static_cast<double>(leg.graded_several), 5.0, 1e-12);  // of 6 unknowns
  EXPECT_GT(leg.PerContactErrorRms(), 0.3);  // [N]: each force is not the true one
  for (const char* limb : {"r_sole", "l_hand_dh_frame", "r_hand_dh_frame"})
    EXPECT_EQ(exact.at(limb).updates_by_contacts[2], 0);

  auto realistic = run({});
  for (const std::string& limb : limbs) {
    const auto& g = realistic.at(limb);
    EXPECT_GE(g.onsets, 2) << limb;
    const double share = limb.find("hand") != std::string::npos ? 0.1 : 0.25;  // legs carry the impacts of the trot
    EXPECT_LT(g.SettledErrorRms(), share * g.TrueForceRms()) << limb;
  }
  EXPECT_LT(realistic.at("l_sole").ResultantErrorRms(), 0.05 * realistic.at("l_sole").TrueForceRms());
}

// scenarios/impedance_right_arm.yaml as shipped (Figs. 5.7, 5.8): the stiffness fitted from the
// pushes follows the scheduled K_d. On the thesis' plant the two stiff phases come within 30 %
// and keep their order on every joint, while the softest is blurred by the motors' static friction
// (measured on iCubGenova01: 0.3-0.9 N m per motor after its gears). Without that friction and with ideal sensors every
// phase comes within 2 % (r^2 0.93-0.98): the impedance law delivers K_d. With the thesis-era sensors again, the stiff
// phases come within 15 %, but the softest is noise-limited (r^2 0.2-0.7): its fit moved from 3.3 to 8.7 N m/rad (K_d
// = 5.73) over noise seeds and over changes of the floating-point order alone (another compiler, another summation),
// far outside its own 95 % interval (the samples are correlated), so only its order and its lower r^2 are asserted.
TEST(Experiments, TheImpedancesMeasuredStiffnessFollowsTheDesiredOne) {
  auto fit = [](const std::vector<config::ScenarioOverride>& overrides) {
    session::Session session(config::LoadScenarioFile(kScenarios + "impedance_right_arm.yaml", overrides));
    experiments::StiffnessObserver stiffness(session, "", false);
    app::RunSession(session, {&stiffness});
    std::map<std::string, std::vector<experiments::StiffnessObserver::Phase>> by_joint;  // phases in time order
    for (const auto& p : stiffness.phases()) by_joint[session.layout().joint_names[p.joint]].push_back(p);
    return by_joint;
  };
  const auto thesis_plant = fit({});
  ASSERT_EQ(thesis_plant.size(), 4u);
  for (const auto& [joint, phases] : thesis_plant) {
    ASSERT_EQ(phases.size(), 3u) << joint;
    for (int k = 0; k < 2; ++k) {
      ASSERT_TRUE(phases[k].fit.valid) << joint;
      EXPECT_NEAR(phases[k].fit.slope, phases[k].desired_stiffness, 0.3 * phases[k].desired_stiffness)
          << joint << " " << k;
    }
    EXPECT_GT(phases[0].fit.slope, phases[1].fit.slope) << joint;
  }
  const auto ideal = fit({{"plant", "{static_friction: 0}"}, {"noise", "ideal"}});
  ASSERT_EQ(ideal.size(), 4u);
  for (const auto& [joint, phases] : ideal) {
    ASSERT_EQ(phases.size(), 3u) << joint;
    for (const auto& p : phases) {
      ASSERT_TRUE(p.fit.valid) << joint;
      EXPECT_NEAR(p.fit.slope, p.desired_stiffness, 0.05 * p.desired_stiffness) << joint << " " << p.start;
      EXPECT_GT(p.fit.r_squared, 0.9) << joint << " " << p.start;
    }
  }
  const auto frictionless = fit({{"plant", "{static_friction: 0}"}});
  for (const auto& [joint, phases] : frictionless) {
    ASSERT_EQ(phases.size(), 3u) << joint;
    for (int k = 0; k < 2; ++k) {
      ASSERT_TRUE(phases[k].fit.valid) << joint;
      EXPECT_NEAR(phases[k].fit.slope, phases[k].desired_stiffness, 0.15 * phases[k].desired_stiffness)
          << joint << " " << k;
    }
    EXPECT_GT(phases[0].fit.slope, phases[1].fit.slope) << joint;
    EXPECT_GT(phases[1].fit.slope, phases[2].fit.slope) << joint;
    EXPECT_LT(phases[2].fit.r_squared, ideal.at(joint)[2].fit.r_squared) << joint;  // the noise, not the law
  }
}

}  // namespace
}  // namespace forcesim::scenarios
