// A scenario file (YAML): what to simulate, how the robot moves, what pushes it, how noisy
// its sensors are and what to write. Loading validates everything against the scene so that
// a run never starts with a bad name, type or value (see scenarios/README.md for the schema).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "controllers/board/motor_decoupling.h"
#include "controllers/control_law.h"
#include "estimator/adaptive_window_differentiator.h"
#include "estimator/contact_detector.h"
#include "estimator/whole_body_estimator.h"
#include "models/robot_config/input_error.h"
#include "models/robot_config/robot_config.h"
#include "sim/external_ft_sensor.h"
#include "sim/joint_torque_sensor.h"
#include "sim/noise_model.h"
#include "sim/push.h"
#include "sim/sensor_faults.h"

namespace forcesim::scenarios::config {

// Reference of one joint: offset + amplitude sin(2 pi f t + phase), or min-jerk segments
// through waypoints (time [s], position [rad]); the offset defaults to the keyframe value.
struct JointReference {
  std::string joint;
  enum class Kind { kSine, kWaypoints } kind = Kind::kSine;
  std::optional<double> offset;  // [rad]
  double amplitude = 0;          // [rad]
  double frequency = 0;          // [Hz]
  double phase = 0;              // [rad]
  std::vector<std::pair<double, double>> waypoints;
};

// One control law on a set of joint groups, as the scenario gives it; `setup` is resolved against
// the scene (joint indices in the robot's joint order, one value of every gain per joint).
struct ControllerSettings {
  std::string law;                  // a registered control law (controllers/control_law.h)
  std::vector<std::string> groups;  // joint groups of the robot configuration ("all": every joint)
  controllers::ControlLawSetup setup;
  // Gains changed during the run: from `time` on, each named gain takes the given values (one
  // per joint of setup, resolved like the initial gains); in time order.
  struct GainChange {
    double time = 0;  // [s]
    std::map<std::string, Eigen::VectorXd> gains;
  };
  std::vector<GainChange> schedule;
};

struct VideoSettings {
  bool enabled = true;
  int width = 640, height = 480;
  double fps = 30;
  double newtons_per_meter = 100;  // arrow length: force / this [m]
  bool transparent_robot = false;  // see-through bodies: arrows inside limbs show
  bool shadows = false;            // cast shadows: about half the frame rate with software OpenGL
  bool scale_bar = true;           // a grey arrow of a round number of newtons with its label
  // Free camera; with camera_follow_base its lookat is camera_lookat plus the base's position at
  // each frame, else camera_lookat in the world.
  double camera_azimuth = 150, camera_elevation = -10, camera_distance = 1.8;
  bool camera_follow_base = true;
  // A robot link whose sub-graph's external force, estimated and true, a small plot in the
  // top-right corner shows against time (empty: none; needs the estimator).
  std::string inset_link;
  Eigen::Vector3d camera_lookat{0, 0, -0.05};
};

// The estimator running beside the simulation (it sees the SensorFrame only).
struct EstimatorScenarioSettings {
  bool enabled = true;
  bool exact_derivatives = false;  // oracle dq, ddq from the truth instead of differentiated encoders
  // The joint angles the estimator reads (and differentiates): the joint encoders; the motors' hall
  // encoders through the transmissions, q_j = G^-1 theta_m; or the mean of the two (two quantisers
  // of about the same step, 2 pi/4096 and 2 pi/(48 N) at the joint, whose errors partly cancel).
  enum class JointPositions { kJointEncoders, kMotorEncoders, kMean } joint_positions = JointPositions::kJointEncoders;
  bool fixed_base_kinematics = false;  // kinematics from the fixed base instead of the head IMU
  std::string urdf;                    // the estimator's model (default: the robot configuration's)
  double period = 1e-3;                // [s] between updates, a multiple of the scene's timestep
  // Model errors of the estimator's URDF (scenarios/session/model_errors.h): link -> factor on its mass
  // (and inertia), link -> shift of its COM in the link frame [m], link -> factor on its inertia.
  std::vector<std::pair<std::string, double>> mass_scale;
  std::vector<std::pair<std::string, Eigen::Vector3d>> com_shift;
  std::vector<std::pair<std::string, double>> inertia_scale;
  // Adaptive-window differentiators (Janabi-Sharifi et al. 2000): longest windows [samples] and
  // thresholds (largest accepted residual); unset thresholds follow the sensors' noise settings.
  int velocity_window = 16, acceleration_window = 25, imu_window = 16;
  // full: every window each sample (the paper's search); icub: iCub's ctrlLib search, +-1 sample
  // per sample from the last window.
  estimator::AdaptiveWindowSettings::Search window_search = estimator::AdaptiveWindowSettings::Search::kIcub;
  std::optional<double> encoder_threshold;  // [rad]
  std::optional<double> gyro_threshold;     // [rad/s]
  // A sensor channel sampled longer ago than this is stale, flagged and not used [s]
  // (estimator/input_checks.h; YARP multipleanalogsensorsclient's timeout).
  double max_sample_age = 0.01;
  // The thesis' adaptive windows alone, or today's wholeBodyDynamics front end on them
  // (estimator/low_pass_front_end.h) with its cut-offs [Hz].
  estimator::EstimatorSettings::FrontEnd front_end = estimator::EstimatorSettings::FrontEnd::kAdaptiveWindows;
  estimator::LowPassFrontEndSettings low_pass;
  // Windows [start, start + duration) [s] in which the virtual torques do not reach the
  // controllers (a lost link to the boards); the estimator itself runs on.
  std::vector<std::pair<double, double>> outages;  // (start, duration), in time order
  // F/T offsets estimated over this many first samples at start-up and subtracted from then on
  // (estimator/ft_offset_calibration.h); 0: none. Default: 10 (icub-main's calibrateOffset(10))
  // when the sensors have offsets (the noise settings give some), else 0. The estimates are
  // published from the end of the calibration on.
  int ft_offset_calibration_samples = 0;
  // From this time on [s] (default: when the longest differentiator window has filled).
  std::optional<double> ft_offset_calibration_start;
  // The calib service called again at these times [s, increasing]: as many samples, the old
  // offsets applied until the new ones are in (estimator/estimation_loop.h).
  std::vector<double> ft_offset_recalibration_times;
  // The calib service called whenever the contact detector has seen no contact on a sensor for
  // `window` [s], at most once every `interval` [s]; the sensors not quiet that long keep their
  // offsets. Window 0: never.
  struct QuietRecalibration {
    double window = 0, interval = 0;
  } recalibrate_when_quiet;
};

struct OutputSettings {
  bool csv = true;          // record the streams (in `format`)
  int csv_every_ticks = 1;  // 1: every 1 ms tick
  // csv: one file per stream; mat: one MATLAB v7.3 file, run.mat (recording/run_log.h); both.
  enum class Format { kCsv, kMat, kBoth } format = Format::kCsv;
  int mat_deflate = 0;  // run.mat's chunks: 0 as they are, 1-9 shuffled and deflated at that level
  // Per sub-graph external force against the truth by the skin's contact count
  // (scenarios/observers/experiments/limb_contact_observer.h: limb_contacts.csv, a table, a plot).
  bool limb_contacts = false;
  VideoSettings video;
};

// One field of a scenario replaced before it is parsed (the runner's --set; LoadScenarioText).
struct ScenarioOverride {
  std::string path;   // e.g. controllers[0].gains.stiffness
  std::string value;  // YAML, e.g. 30 or [0, 0, -5]
};

struct Scenario {
  std::string source;  // file it was read from, or "<built-in default>"
  std::string name;    // also the output folder name
  std::string description;
  std::string scene_file;  // resolved path
  double duration = 0;     // [s]
  std::string keyframe = "home";
  std::string noise_preset = "ideal";
  sim::SensorNoiseSettings noise;
  robot::RobotConfig robot;  // models/<robot>/robot.yaml (default: the project iCub)
  // motors: the brushless motors and transmissions of the robot configuration in the loop
  // (commands in duty); ideal_joint_torque: a perfect torque source at every joint.
  enum class Actuation { kMotors, kIdealJointTorque } actuation = Actuation::kMotors;
  std::vector<ControllerSettings> controllers;  // every joint in exactly one
  // The plant's motors: the robot configuration's, each parameter scaled by these factors (the
  // controllers keep the nominal values): model error on purpose, or an idealised plant.
  std::vector<std::pair<double actuation::BrushlessMotorParameters::*, double>> plant_scale;  // parameter, factor
  // Contact detection at the F/T sensors (thesis eq. 6.1), beside the estimator.
  bool contact_detection = false;
  estimator::ContactDetectorSettings contact_detector;
  // The gravity compensator (thesis Sect. 6.3): its period and kinematic source.
  struct GravityCompensation {
    bool enabled = false;
    double period = 0.01;     // [s] (icub-main's gravityCompensator: 10-20 ms)
    bool fixed_base = false;  // gravity from the fixed base instead of the head IMU
  } gravity_compensation;
  // How laws that command joint accelerations (eq. 5.24) become duty (eq. 5.25).
  board::DecouplingOptions decoupling;
  std::vector<JointReference> references;
  // The references hold their t = 0 values until this time [s] (a still start, e.g. for the
  // estimator's F/T offset calibration), then run from their own t = 0.
  double trajectory_start = 0;
  std::vector<sim::Push> pushes;
  // Faults of the robot's own sensors (sim/sensor_faults.h), channels checked against the robot.
  std::vector<sim::SensorFault> faults;
  // An F/T sensor outside the robot between the pushes and a link (thesis Sect. 4.3.2.2, Figs.
  // 4.11-4.12: on the left palm), graded against the estimate; none when unset.
  std::optional<sim::ExternalForceTorqueSensorSettings> external_ft;
  // Load-side joint torque sensors (the v2.0 arm of thesis Sect. 6.2.1, Figs. 6.8-6.9), compared
  // with the external F/T and the virtual torques; needs external_ft. virtual_joints: joints whose
  // "measured" torque is the estimator's virtual one, as the v2.0 shoulder yaw was read from the
  // proximal F/T.
  std::optional<sim::JointTorqueSensorSettings> joint_torque_sensors;
  std::vector<std::string> joint_torque_virtual_joints;
  EstimatorScenarioSettings estimator;
  OutputSettings output;
  std::vector<ScenarioOverride> overrides;  // the fields changed on the command line (listed in the summary)
};

// Parses and validates a scenario. Joint and link names are checked against the scene
// (which is loaded for that); relative scene paths resolve against the scenario's folder,
// then against the project's models folder. Throws InputError.
//
// Overrides replace one field each before the scenario is parsed, as the runner's `--set` does:
// a path of map keys and sequence indices (`controllers[0].gains.stiffness`, `noise.seed`,
// `name`) and a YAML value (`30`, `[0, 0, -5]`, `{kp: 3}`). A missing map key is created; an index
// past the end, a path through a scalar or a value that is not YAML is a InputError naming
// the override.
// "path=value" -> override; InputError when there is no '=' or the path is empty.
ScenarioOverride ParseScenarioOverride(const std::string& assignment);
Scenario LoadScenarioFile(const std::string& path, const std::vector<ScenarioOverride>& overrides = {});
Scenario LoadScenarioText(const std::string& yaml_text, const std::string& source, const std::string& base_dir,
                          const std::vector<ScenarioOverride>& overrides = {});

// The built-in default: the fixed-base iCub moves its left arm while its left hand is pushed.
Scenario DefaultScenario(const std::vector<ScenarioOverride>& overrides = {});

// Off by default: every load reads the robot configuration, the scene and the estimator's URDF
// again. On: each is read once per process (kept when it loaded, keyed by path, size and
// modification time), for a program that loads many scenarios of one robot, e.g. the scenario
// fuzzer. Turning it off empties the cache. Not thread-safe.
void CacheScenarioFiles(bool cache);
const std::string& DefaultScenarioText();

}  // namespace forcesim::scenarios::config