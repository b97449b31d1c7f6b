// The scenario schema table against the loader and the shipped documents: every field of the
// table is read by the loader (over the shipped scenarios and the snippets below), the shipped
// JSON Schema and the reference in scenarios/README.md are what the table generates now, and the
// reader's checks catch a table that disagrees with it (negative controls).
#include "scenarios/config/scenario_schema.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "models/robot_config/yaml_fields.h"
#include "scenarios/config/scenario.h"
#include "tests/support/files.h"

namespace forcesim::scenarios::config {
namespace {

namespace fs = std::filesystem;

const std::string kScenarios = std::string(FORCESIM_SOURCE_DIR) + "/scenarios";

// Fields the shipped scenarios leave out, each given once (loaded on the base of default.yaml).
const std::vector<std::string> kSnippets = {
    "noise: {preset: fine, seed: 7, ft: {force_sigma: 0.1, force_offset: [0, 0, 0], force_offset_sigma: 0, "
    "force_drift_rate_sigma: 0, torque_sigma: [0.01, 0.01, 0.01], torque_offset: [0, 0, 0], torque_offset_sigma: 0, "
    "torque_drift_rate_sigma: 0, bits: 16, force_full_scale: 1500, torque_full_scale: 50}, imu: {gyro_sigma: 0, "
    "gyro_offset: [0, 0, 0], gyro_offset_sigma: 0, gyro_drift_rate_sigma: 0, accelerometer_sigma: 0, "
    "accelerometer_offset: [0, 0, 0], accelerometer_offset_sigma: 0, accelerometer_drift_rate_sigma: 0, "
    "angular_acceleration_sigma: 0, angular_acceleration_offset: [0, 0, 0], angular_acceleration_offset_sigma: 0, "
    "angular_acceleration_drift_rate_sigma: 0, provides_angular_acceleration: true, gyro_bandwidth: 40, "
    "accelerometer_bandwidth: 30, output_rate: 100}, encoders: {sigma: 0, offset: 0, ticks_per_revolution: 4096}, "
    "motor_encoders: {sigma: 0, offset: 0, ticks_per_revolution: 48}, motor_current_sigma: 0}",
    "robot: icub/robot.yaml\nactuation: motors\nplant: {resistance: 1.1, inductance: 1, torque_constant: 1, "
    "back_emf_constant: 1, rotor_inertia: 1, viscous_friction: 1, static_friction: 1}",
    "contact_detection: {enabled: true, calibration_time: 1, k: 6, release_ratio: 0.7, residual: wrench}",
    "estimator: {front_end: whole_body_dynamics, low_pass: {ft_cutoff: 3, imu_cutoff: 3, joint_velocity_cutoff: 3, "
    "joint_acceleration_cutoff: 3, use_joint_acceleration: false}}",
    "contact_detection: {enabled: true}\n"
    "estimator: {ft_offset_calibration: {recalibrate_when_quiet: {window: 0.5, interval: 1}}}",
    "gravity_compensation: {enabled: true, period: 0.01, kinematics: fixed_base}\n"
    "controllers: [{law: impedance, groups: all, period: 0.001, gains: {stiffness: 5}, joint_gains: {l_: "
    "{damping: 1}}, schedule: [{time: 1, gains: {stiffness: 6}, joint_gains: {l_: {damping: 2}}}]}]\n"
    "decoupling: {back_emf_compensation: 1, reflected_link_inertia: false, load_torque: true, shaft_speed_samples: "
    "10, command_filter_cutoff: 0, coulomb_compensation: 0, coulomb_speed: 15, coulomb_at_rest: false}",
    "trajectory_start: 0.5\ntrajectory: [{joint: l_elbow, type: sine, offset: 0.5, amplitude: 0.1, frequency: 1, "
    "phase: 0}, {joint: r_elbow, type: waypoints, points: [[1, 0.5], [2, 0.2]]}]",
    "pushes: [{link: l_hand, point: [0, 0, 0], force: [1, 0, 0], torque: [0, 0, 0], start: 0, duration: 1, "
    "sensed_by_skin: true, ramp: 0.1}]\nexternal_ft: {link: l_hand, point: [0, 0, 0], force_sigma: 0, torque_sigma: "
    "0, seed: 2}\njoint_torque_sensors: {joints: [l_elbow], virtual_joints: [l_shoulder_yaw], sigma: 0, "
    "offset_sigma: 0, seed: 3}",
    "faults: [{channel: ft.l_arm_ft.force.x, kind: saturation, start: 0.5, duration: 0.2, magnitude: 20}, "
    "{channel: encoder.l_elbow, kind: burst_loss, lost: 1, of: 3}]",
    "estimator: {enabled: true, period: 0.001, derivatives: differentiate, joint_positions: joint_encoders, "
    "kinematics: fixed_base, urdf: ../models/icub_urdf/icub.urdf, outages: [{start: 1, duration: 0.1}], "
    "ft_offset_calibration: {samples: 10, start: 0.1, recalibrations: [{time: 0.5}]}, velocity_window: 16, "
    "acceleration_window: 25, imu_window: 16, "
    "window_search: full, encoder_threshold: 0.001, gyro_threshold: 0.01, max_sample_age: 0.02, mass_scale: {l_hand: "
    "1.1}, inertia_scale: "
    "{l_hand: 1.1}, com_shift: {l_hand: [0, 0, 0.01]}}",
    "output: {csv: true, csv_every_ticks: 1, limb_contacts: true, video: {enabled: true, width: 640, height: 480, fps: "
    "30, newtons_per_meter: 100, transparent_robot: false, shadows: false, scale_bar: true, camera_follow_base: true, "
    "camera_azimuth: 150, camera_elevation: -10, camera_distance: 1.8, camera_lookat: [0, 0, -0.05], inset: l_hand}}",
};

// default.yaml with some of its top-level fields replaced by the snippet's.
Scenario LoadDefaultWith(const std::string& snippet) {
  YAML::Node root = YAML::LoadFile(kScenarios + "/default.yaml");
  const YAML::Node extra = YAML::Load(snippet);
  for (const auto& kv : extra) root[kv.first.as<std::string>()] = kv.second;
  YAML::Emitter out;
  out << root;
  return LoadScenarioText(out.c_str(), "snippet", kScenarios);
}

TEST(ScenarioSchema, EveryFieldOfTheTableIsReadByTheLoader) {
  const robot::YamlSchema& schema = ScenarioSchema();
  schema.ClearReads();
  for (const auto& entry : fs::directory_iterator(kScenarios)) {
    if (entry.path().extension() != ".yaml") continue;
    ASSERT_NO_THROW(LoadScenarioFile(entry.path().string())) << entry.path();
  }
  for (const std::string& snippet : kSnippets) ASSERT_NO_THROW(LoadDefaultWith(snippet)) << snippet;
  for (const robot::YamlField& f : schema.fields())
    EXPECT_TRUE(schema.reads().count(f.path)) << f.path << " never read";
  EXPECT_GE(schema.fields().size(), 120u);
}

// Compared by value: a stale copy names its command.
TEST(ScenarioSchema, TheShippedJsonSchemaIsTheTables) {
  EXPECT_EQ(test_support::ReadFile(kScenarios + "/scenario.schema.json"), robot::JsonSchema(ScenarioSchema()))
      << "stale: build/scenarios/icub_forcesim_run schema > scenarios/scenario.schema.json";
}

TEST(ScenarioSchema, TheReadmesReferenceIsTheTables) {
  const std::string readme = test_support::ReadFile(kScenarios + "/README.md");
  const std::string begin = "<!-- BEGIN generated: icub_forcesim_run schema --markdown -->\n";
  const std::string end = "<!-- END generated -->";
  const size_t b = readme.find(begin), e = readme.find(end);
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(e, std::string::npos);
  EXPECT_EQ(readme.substr(b + begin.size(), e - b - begin.size()), ScenarioReference())
      << "stale: scripts/update_scenario_reference.sh";
}

robot::YamlField MakeField(const std::string& path, robot::YamlType type, const std::string& default_value) {
  robot::YamlField f;
  f.path = path;
  f.type = type;
  f.default_value = default_value;
  return f;
}

// The reader against a table that disagrees with it: every disagreement is a logic_error.
TEST(YamlSchemaChecks, AFieldTheTableLacksAnotherTypeOrAnotherDefaultIsAProgrammingError) {
  const robot::YamlSchema schema(
      "test", "", {MakeField("a", robot::YamlType::kNumber, "2"), MakeField("b", robot::YamlType::kString, "x")});
  const YAML::Node doc = YAML::Load("{a: 1, b: y}");
  robot::Fields f(doc, "test.yaml", "", &schema);
  EXPECT_EQ(f.Number("a", 2), 1);                        // the table's default: fine
  EXPECT_THROW(f.Number("a", 3), std::logic_error);      // another default
  EXPECT_THROW(f.Boolean("b", true), std::logic_error);  // another type
  EXPECT_THROW(f.String("c", ""), std::logic_error);     // not in the table
  EXPECT_EQ(f.String("b", "x"), "y");
  EXPECT_THROW(robot::YamlSchema("test", "", {MakeField("a.b", robot::YamlType::kNumber, "1")}),
               std::logic_error);  // no map a
}

TEST(YamlSchemaChecks, AnUnknownFieldsMessageListsTheFieldsOfItsLevel) {
  try {
    LoadDefaultWith("estimator: {velocity_windw: 16}");
    FAIL() << "a typo was accepted";
  } catch (const robot::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("estimator.velocity_windw: unknown field; check its spelling (fields here: enabled, period"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("velocity_window"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace forcesim::scenarios::config