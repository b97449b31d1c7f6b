#include "scenarios/config/scenario_schema.h"

#include <cmath>
#include <sstream>

#include "controllers/control_law.h"
#include "sim/sensor_faults.h"

namespace forcesim::scenarios::config {
namespace {

// One row of the table, with its value constraints added in a chain.
struct Field : robot::YamlField {
  Field(std::string path_, robot::YamlType type_, std::string default_, std::string unit_, std::string doc_) {
    path = std::move(path_);
    type = type_;
    default_value = std::move(default_);
    unit = std::move(unit_);
    doc = std::move(doc_);
  }
  Field& AtLeast(double v) { return minimum = v, exclusive_minimum = false, *this; }
  Field& Above(double v) { return minimum = v, exclusive_minimum = true, *this; }
  Field& AtMost(double v) { return maximum = v, *this; }
  Field& OneOf(std::vector<std::string> values) { return choices = std::move(values), *this; }
  Field& Where(std::string words) { return constraint = std::move(words), *this; }
};

using T = robot::YamlType;
constexpr const char* kPresets = "(the preset's)";

void AddTopLevel(std::vector<robot::YamlField>& t) {
  t.push_back(Field("name", T::kString, "", "", "names the output folder <output>/<name>/")
                  .Where("no spaces or slashes, not . or .."));
  t.push_back(Field("description", T::kString, "\"\"", "", "free text"));
  t.push_back(Field("scene", T::kString, "", "",
                    "the MJCF scene; a relative path resolves next to the scenario, then in models/ (e.g. "
                    "icub_mjcf/scene.xml, icub_mjcf/scene_floating.xml)"));
  t.push_back(Field("duration", T::kNumber, "", "s", "simulated time, in the scene's timesteps (1 ms)")
                  .Above(0)
                  .AtMost(1e6)
                  .Where("at least one timestep"));
  t.push_back(Field("keyframe", T::kString, "home", "", "the initial state").Where("a <key> of the scene"));
  t.push_back(Field("robot", T::kString, "icub/robot.yaml", "",
                    "the robot's configuration (joint groups, F/T labels, kinematic sources, default contacts, "
                    "motors, estimator URDF); resolved like scene"));
  t.push_back(Field("actuation", T::kString, "motors", "",
                    "the robot configuration's brushless motors and transmissions in the loop (a law's joint "
                    "torques become duty through the nominal motor model), or a perfect torque source at every joint")
                  .OneOf({"motors", "ideal_joint_torque"}));
}

// One noisy 3-axis channel: white noise, a fixed offset, an offset drawn per run, a drift.
void AddVectorNoise(std::vector<robot::YamlField>& t, const std::string& prefix, const std::string& what,
                    const std::string& unit) {
  t.push_back(Field(prefix + "_sigma", T::kNumberOrVector3, kPresets, unit, what + ": white noise per sample, per axis")
                  .AtLeast(0));
  t.push_back(Field(prefix + "_offset", T::kVector3, kPresets, unit, what + ": a fixed offset"));
  t.push_back(Field(prefix + "_offset_sigma", T::kNumberOrVector3, kPresets, unit,
                    what + ": spread of an offset drawn per run (seeded)")
                  .AtLeast(0));
  t.push_back(Field(prefix + "_drift_rate_sigma", T::kNumberOrVector3, kPresets, unit + "/s",
                    what + ": spread of a drift rate drawn per run (seeded)")
                  .AtLeast(0));
}

void AddNoise(std::vector<robot::YamlField>& t) {
  t.push_back(Field("noise", T::kStringOrMap, "ideal", "",
                    "the sensors' imperfections: a preset (realistic: the thesis-era iCub's sensors, every figure "
                    "sourced below), or a map that starts from a preset and changes some of its figures")
                  .OneOf({"ideal", "realistic", "icub_2010", "fine"}));
  t.push_back(Field("noise.preset", T::kString, "ideal", "", "the preset the map starts from")
                  .OneOf({"ideal", "realistic", "icub_2010", "fine"}));
  t.push_back(Field("noise.seed", T::kUnsigned64, "1", "", "the seed of every random draw of the run"));
  t.push_back(Field("noise.ft", T::kMap, kPresets, "", "the F/T sensors"));
  AddVectorNoise(t, "noise.ft.force", "force", "N");
  AddVectorNoise(t, "noise.ft.torque", "moment", "N m");
  t.push_back(Field("noise.ft.bits", T::kInteger, kPresets, "", "the converter's resolution (0: no quantisation)")
                  .AtLeast(0)
                  .AtMost(32));
  t.push_back(
      Field("noise.ft.force_full_scale", T::kNumberOrVector3, kPresets, "N", "the force range the bits span, per axis")
          .AtLeast(0)
          .Where("> 0 when bits > 0"));
  t.push_back(Field("noise.ft.torque_full_scale", T::kNumberOrVector3, kPresets, "N m",
                    "the moment range the bits span, per axis")
                  .AtLeast(0)
                  .Where("> 0 when bits > 0"));
  t.push_back(Field("noise.imu", T::kMap, kPresets, "", "the head IMU"));
  AddVectorNoise(t, "noise.imu.gyro", "gyro", "rad/s");
  AddVectorNoise(t, "noise.imu.accelerometer", "accelerometer", "m/s^2");
  AddVectorNoise(t, "noise.imu.angular_acceleration", "angular acceleration output", "rad/s^2");
  t.push_back(Field("noise.imu.provides_angular_acceleration", T::kBoolean, kPresets, "",
                    "the IMU measures its angular acceleration (else the estimator differentiates the gyro)"));
  t.push_back(Field("noise.imu.gyro_bandwidth", T::kNumber, kPresets, "Hz",
                    "first-order low-pass on the gyro's signal and noise (0: none)")
                  .AtLeast(0));
  t.push_back(Field("noise.imu.accelerometer_bandwidth", T::kNumber, kPresets, "Hz",
                    "first-order low-pass on the accelerometer's signal and noise (0: none)")
                  .AtLeast(0));
  t.push_back(Field("noise.imu.output_rate", T::kNumber, kPresets, "Hz",
                    "a new output this often, held between (0: every tick)")
                  .AtLeast(0));
  for (const char* encoders : {"encoders", "motor_encoders"}) {
    const std::string p = std::string("noise.") + encoders;
    const std::string what = p == "noise.encoders" ? "the joint encoders" : "the motors' hall encoders";
    t.push_back(Field(p, T::kMap, kPresets, "", what));
    t.push_back(Field(p + ".sigma", T::kNumber, kPresets, "rad", "white noise per sample").AtLeast(0));
    t.push_back(Field(p + ".offset", T::kNumber, kPresets, "rad", "a fixed offset"));
    t.push_back(Field(p + ".ticks_per_revolution", T::kInteger, kPresets, "",
                      "quantisation per revolution of the encoder's shaft (0: none)")
                    .AtLeast(0));
  }
  t.push_back(
      Field("noise.motor_current_sigma", T::kNumber, kPresets, "A", "white noise of the motor currents").AtLeast(0));
}

void AddControllers(std::vector<robot::YamlField>& t) {
  t.push_back(Field("controllers", T::kList, "(one joint_pd on all joints, with its default gains)", "",
                    "the control laws; every joint in exactly one"));
  t.push_back(Field("controllers[].law", T::kString, "", "",
                    "a registered control law (its gains: the table after this one); joints that share motors "
                    "through a coupling need laws of one kind")
                  .OneOf(controllers::ControlLawNames()));
  t.push_back(Field("controllers[].groups", T::kStringOrList, "", "",
                    "joint groups of the robot configuration (iCub: torso, head, left_arm, right_arm, left_leg, "
                    "right_leg), single joint names, or all"));
  t.push_back(Field("controllers[].period", T::kNumber, "(the scene's timestep)", "s",
                    "the law's rate; its command is held between updates")
                  .Above(0)
                  .Where("a multiple of the scene's timestep"));
  t.push_back(Field("controllers[].gains", T::kMapOfNumbers, "(the law's defaults)", "",
                    "gain -> value for all the law's joints (the law's gains: the table after this one)"));
  t.push_back(Field("controllers[].joint_gains", T::kMapOfMaps, "{}", "",
                    "joint name prefix -> {gain: value}, on top of gains; the longest matching prefix wins"));
  t.push_back(Field("controllers[].schedule", T::kList, "[]", "",
                    "gains changed during the run, on top of the values before; only gains a law can change at "
                    "run time"));
  t.push_back(Field("controllers[].schedule[].time", T::kNumber, "", "s", "from when the change acts")
                  .AtLeast(0)
                  .Where("increasing, before the end of the run"));
  t.push_back(Field("controllers[].schedule[].gains", T::kMapOfNumbers, "{}", "", "as controllers[].gains"));
  t.push_back(Field("controllers[].schedule[].joint_gains", T::kMapOfMaps, "{}", "", "as controllers[].joint_gains"));
}

void AddActuationOptions(std::vector<robot::YamlField>& t) {
  t.push_back(Field("plant", T::kMap, "{}", "",
                    "the plant's motors scaled against the controllers' nominal model (model error on purpose), "
                    "parameter -> factor"));
  for (const char* p : {"resistance", "inductance", "torque_constant", "back_emf_constant", "rotor_inertia",
                        "viscous_friction", "static_friction"}) {
    const std::string name = p;
    const bool may_vanish = name == "inductance" || name == "viscous_friction" || name == "static_friction";
    Field f("plant." + name, T::kNumber, "1", "", "factor on every motor's " + name);
    if (may_vanish)
      f.AtLeast(0);
    else
      f.Above(0);
    t.push_back(f);
  }
  t.push_back(Field("decoupling", T::kMap, "{}", "",
                    "how laws that command joint accelerations (eq. 5.24) become duty (eq. 5.25); needs such a law"));
  t.push_back(Field("decoupling.back_emf_compensation", T::kNumber, "1", "",
                    "scale of the k_w theta_m' term (0: off), with shaft speeds from the hall encoders")
                  .AtLeast(0));
  t.push_back(Field("decoupling.reflected_link_inertia", T::kBoolean, "false", "",
                    "include the links' inertia I_j(q) (the real robot neglected it, Sect. 5.2.5)"));
  t.push_back(Field("decoupling.load_torque", T::kBoolean, "false", "",
                    "include T_tau tau_j with the estimator's held virtual torques (0 where unknown)"));
  t.push_back(Field("decoupling.shaft_speed_samples", T::kInteger, "10", "",
                    "the hall encoders' speed as the boards' derivative over this many samples")
                  .AtLeast(1)
                  .AtMost(1000));
  t.push_back(Field("decoupling.command_filter_cutoff", T::kNumber, "0", "Hz",
                    "first-order low-pass on the commanded shaft torque (the boards' filterType: 3 Hz; 0: off)")
                  .AtLeast(0));
  t.push_back(Field("decoupling.coulomb_compensation", T::kNumber, "0", "",
                    "adds this x the nominal static friction in the direction of the shaft speed (0: off)")
                  .AtLeast(0));
  t.push_back(Field("decoupling.coulomb_speed", T::kNumber, "15", "rad/s",
                    "shaft speed below which the speed's sign is not trusted (the firmware's velocityThres)")
                  .Above(0));
  t.push_back(Field("decoupling.coulomb_at_rest", T::kBoolean, "false", "",
                    "below coulomb_speed, compensate in the direction of the commanded shaft torque"));
  t.push_back(Field("gravity_compensation", T::kMap, "(off)", "",
                    "the gravity compensator (Sect. 6.3, eq. 6.5): tau_g from the robot's URDF for the impedance "
                    "and torque laws"));
  t.push_back(Field("gravity_compensation.enabled", T::kBoolean, "true", "", "on when the map is given"));
  t.push_back(Field("gravity_compensation.period", T::kNumber, "0.01", "s",
                    "its rate (icub-main's gravityCompensator: 10-20 ms); tau_g is held between")
                  .Above(0)
                  .Where("a multiple of the scene's timestep"));
  t.push_back(Field("gravity_compensation.kinematics", T::kString, "imu", "",
                    "gravity along the head IMU's accelerometer, or the welded root's known gravity")
                  .OneOf({"imu", "fixed_base"}));
}

void AddMotion(std::vector<robot::YamlField>& t) {
  t.push_back(Field("trajectory_start", T::kNumber, "0", "s",
                    "the references hold their t = 0 values until then (a still start)")
                  .AtLeast(0)
                  .Where("before the end of the run"));
  t.push_back(Field("trajectory", T::kList, "[]", "", "joint references; joints not listed hold their keyframe value"));
  t.push_back(Field("trajectory[].joint", T::kString, "", "", "the joint").Where("one reference per joint"));
  t.push_back(Field("trajectory[].type", T::kString, "", "",
                    "sine: q = offset + amplitude sin(2 pi frequency t + phase); waypoints: min-jerk through points")
                  .OneOf({"sine", "waypoints"}));
  t.push_back(Field("trajectory[].offset", T::kNumber, "(the keyframe's value)", "rad", "sine: the offset"));
  t.push_back(Field("trajectory[].amplitude", T::kNumber, "(required for a sine)", "rad", "sine: the amplitude"));
  t.push_back(Field("trajectory[].frequency", T::kNumber, "0", "Hz", "sine: the frequency").AtLeast(0));
  t.push_back(Field("trajectory[].phase", T::kNumber, "0", "rad", "sine: the phase"));
  t.push_back(Field("trajectory[].points", T::kPairList, "(required for waypoints)", "s, rad",
                    "waypoints: [time, position] pairs, from the keyframe value to each in turn")
                  .Where("times increase from >= 0"));
  t.push_back(Field("pushes", T::kList, "[]", "", "scripted external wrenches"));
  t.push_back(Field("pushes[].link", T::kString, "", "", "the robot link pushed").Where("a link of the scene"));
  t.push_back(Field("pushes[].point", T::kVector3, "[0, 0, 0]", "m", "application point, link frame"));
  t.push_back(Field("pushes[].force", T::kVector3, "[0, 0, 0]", "N", "force at the point, world frame"));
  t.push_back(Field("pushes[].torque", T::kVector3, "[0, 0, 0]", "N m", "an extra pure couple, world frame"));
  t.push_back(Field("pushes[].start", T::kNumber, "0", "s",
                    "active on [start, start + duration); one after the end of the run is not applied")
                  .AtLeast(0));
  t.push_back(Field("pushes[].duration", T::kNumber, "", "s", "how long it acts").Above(0));
  t.push_back(
      Field("pushes[].sensed_by_skin", T::kBoolean, "true", "", "the skin reports the push point as a contact"));
  t.push_back(Field("pushes[].ramp", T::kNumber, "0", "s",
                    "rises linearly from zero over the first ramp seconds and falls over the last (0: a step)")
                  .AtLeast(0)
                  .Where("at most duration / 2"));
}

// Faults of the robot's own sensors (sim/sensor_faults.h), in what its software receives.
void AddSensorFaults(std::vector<robot::YamlField>& t) {
  t.push_back(Field("faults", T::kList, "[]", "",
                    "faults of the robot's sensors, applied after the noise, never "
                    "to the truth (sim/sensor_faults.h)"));
  t.push_back(Field("faults[].channel", T::kString, "", "",
                    "ft.<sensor>[.force|.torque[.x|.y|.z]], imu[.<angular_velocity|linear_acceleration|"
                    "angular_acceleration>[.x|.y|.z]], encoder.<joint>, motor_encoder.<motor>")
                  .Where("a sensor, joint or motor of the robot"));
  t.push_back(Field("faults[].kind", T::kString, "", "",
                    "saturation at +-magnitude, dropout (held, with its time stamp: stale), burst_loss (lost of every "
                    "`of` frames held), nan, "
                    "garbage (uniform +-magnitude), offset (+magnitude), drift (+magnitude per s), bias_walk "
                    "(random walk, magnitude per sqrt(s)), spike (+magnitude for one frame)")
                  .OneOf(sim::SensorFaultKindNames()));
  t.push_back(Field("faults[].start", T::kNumber, "0", "s", "when it begins").AtLeast(0));
  t.push_back(Field("faults[].duration", T::kNumber, "(to the end)", "s", "how long it lasts").Above(0));
  t.push_back(Field("faults[].magnitude", T::kNumber, "(required but for dropout, burst_loss, nan)",
                    "the channel's unit (per s, per sqrt(s))", "the kind's size (above)"));
  t.push_back(
      Field("faults[].lost", T::kInteger, "(required for burst_loss)", "frames", "frames lost in each `of`").Above(0));
  t.push_back(Field("faults[].of", T::kInteger, "(required for burst_loss)", "frames", "the burst's period")
                  .Above(0)
                  .Where("at least lost"));
}

void AddExtraSensors(std::vector<robot::YamlField>& t) {
  t.push_back(Field("contact_detection", T::kMap, "(off)", "",
                    "contact detection at each F/T sensor (eq. 6.1), graded against the truth; needs the estimator"));
  t.push_back(Field("contact_detection.enabled", T::kBoolean, "true", "", "on when the map is given"));
  t.push_back(Field("contact_detection.calibration_time", T::kNumber, "1", "s",
                    "eta = k x the RMS of the residual over the first calibration_time seconds (free of contact)")
                  .Above(0));
  t.push_back(Field("contact_detection.k", T::kNumber, "6", "", "the threshold's factor").Above(0));
  t.push_back(
      Field("contact_detection.release_ratio", T::kNumber, "0.7", "", "a contact ends below release_ratio x eta")
          .Above(0)
          .AtMost(1));
  t.push_back(Field("contact_detection.residual", T::kString, "force", "",
                    "force: |f_measured - f_predicted| (eq. 6.1); wrench: force and moment, each over its no-contact "
                    "RMS")
                  .OneOf({"force", "wrench"}));
  t.push_back(Field("external_ft", T::kMap, "(none)", "",
                    "an F/T sensor outside the robot between the pushes on a link and the link (Sect. 4.3.2.2)"));
  t.push_back(Field("external_ft.link", T::kString, "", "", "the link it is on").Where("a link of the scene"));
  t.push_back(Field("external_ft.point", T::kVector3, "[0, 0, 0]", "m", "its point, link frame"));
  t.push_back(
      Field("external_ft.force_sigma", T::kNumber, "0", "N", "white noise per axis (no source: assumed)").AtLeast(0));
  t.push_back(Field("external_ft.torque_sigma", T::kNumber, "0", "N m", "white noise per axis").AtLeast(0));
  t.push_back(Field("external_ft.seed", T::kInteger, "1", "", "its noise's seed"));
  t.push_back(Field("joint_torque_sensors", T::kMap, "(none)", "",
                    "load-side joint torque sensors (the v2.0 arm, Sect. 6.2.1); needs external_ft and the estimator"));
  t.push_back(Field("joint_torque_sensors.joints", T::kStringList, "", "", "the joints that have one")
                  .Where("joints of the scene"));
  t.push_back(Field("joint_torque_sensors.virtual_joints", T::kStringList, "[]", "",
                    "joints whose measurement is the estimator's virtual torque (the v2.0 shoulder yaw)"));
  t.push_back(Field("joint_torque_sensors.sigma", T::kNumber, "0", "N m",
                    "white noise (no source: the thesis gives "
                    "none)")
                  .AtLeast(0));
  t.push_back(Field("joint_torque_sensors.offset_sigma", T::kNumber, "0", "N m", "spread of an offset drawn per run")
                  .AtLeast(0));
  t.push_back(Field("joint_torque_sensors.seed", T::kInteger, "1", "", "their noise's seed"));
}

// The start-up F/T offset calibration and the calib service called again.
void AddFtOffsetCalibration(std::vector<robot::YamlField>& t) {
  t.push_back(Field("estimator.ft_offset_calibration", T::kBooleanOrMap,
                    "(on, 10 samples, when the sensors have F/T offsets; else off)", "",
                    "the start-up F/T offset calibration of iCub's observer; nothing is published before it ends"));
  t.push_back(Field("estimator.ft_offset_calibration.samples", T::kInteger, "10", "",
                    "updates it averages (icub-main's calibrateOffset(10))")
                  .AtLeast(1));
  t.push_back(Field("estimator.ft_offset_calibration.start", T::kNumber,
                    "(when the longest differentiator window has filled)", "s", "from when it averages")
                  .AtLeast(0)
                  .Where("before the end of the run"));
  t.push_back(Field("estimator.ft_offset_calibration.recalibrations", T::kList, "[]", "",
                    "the calib service called again: the offsets estimated anew over as many updates, the old "
                    "ones applied until then"));
  t.push_back(Field("estimator.ft_offset_calibration.recalibrations[].time", T::kNumber, "", "s", "when it begins")
                  .Above(0)
                  .Where("increasing, after the calibration before it, before the end of the run"));
  t.push_back(Field("estimator.ft_offset_calibration.recalibrate_when_quiet", T::kMap, "(never)", "",
                    "the calib service called whenever the contact detector has seen no contact for a while; needs "
                    "contact_detection"));
  t.push_back(Field("estimator.ft_offset_calibration.recalibrate_when_quiet.window", T::kNumber, "", "s",
                    "no contact on any sensor for this long")
                  .Above(0));
  t.push_back(Field("estimator.ft_offset_calibration.recalibrate_when_quiet.interval", T::kNumber, "(the window)", "s",
                    "at most one call per interval")
                  .Above(0));
}

void AddEstimator(std::vector<robot::YamlField>& t) {
  t.push_back(Field("estimator", T::kMap, "{}", "",
                    "the EOG estimator beside the simulation (it reads the sensor "
                    "frame only)"));
  t.push_back(Field("estimator.enabled", T::kBoolean, "true", "", "run it"));
  t.push_back(Field("estimator.period", T::kNumber, "0.001", "s",
                    "its rate (the real iCub's: 10 ms); its differentiators sample at it, its outputs are held between")
                  .Above(0)
                  .Where("a multiple of the scene's timestep"));
  t.push_back(Field("estimator.derivatives", T::kString, "differentiate", "",
                    "joint velocities and accelerations by adaptive-window least squares, or exact from the truth "
                    "(oracle)")
                  .OneOf({"differentiate", "exact"}));
  t.push_back(Field("estimator.joint_positions", T::kString, "joint_encoders", "",
                    "the joint angles it reads: the joint encoders, the motors' halls through the transmissions, or "
                    "their mean; the last two need actuation: motors")
                  .OneOf({"joint_encoders", "motor_encoders", "mean"}));
  t.push_back(Field("estimator.kinematics", T::kString, "imu", "",
                    "the kinematic source: the head IMU, or the welded root with the scene's gravity")
                  .OneOf({"imu", "fixed_base"}));
  t.push_back(Field("estimator.urdf", T::kString, "(the robot configuration's estimator_urdf)", "",
                    "the estimator's model; relative to the scenario"));
  t.push_back(Field("estimator.outages", T::kList, "[]", "",
                    "windows in which the virtual torques do not reach the controllers (a lost link to the boards)"));
  t.push_back(Field("estimator.outages[].start", T::kNumber, "", "s", "from when")
                  .AtLeast(0)
                  .Where("in time order, before the end of the run"));
  t.push_back(Field("estimator.outages[].duration", T::kNumber, "", "s", "for how long").Above(0));
  AddFtOffsetCalibration(t);
  for (const auto& [key, fallback] : {std::pair<const char*, const char*>{"velocity_window", "16"},
                                      {"acceleration_window", "25"},
                                      {"imu_window", "16"}})
    t.push_back(Field(std::string("estimator.") + key, T::kInteger, fallback, "samples",
                      "the longest adaptive window (Janabi-Sharifi et al. 2000)")
                    .AtLeast(3)
                    .AtMost(200));
  t.push_back(Field("estimator.window_search", T::kString, "icub", "",
                    "icub: iCub's ctrlLib (w - 1, w, w + 1 from the last window); full: every window each sample")
                  .OneOf({"icub", "full"}));
  t.push_back(Field("estimator.encoder_threshold", T::kNumber, "(the encoder quantum + 5 sigma of its noise)", "rad",
                    "the largest residual the encoders' windows accept")
                  .Above(0));
  t.push_back(Field("estimator.gyro_threshold", T::kNumber, "(5 sigma of the gyro noise)", "rad/s",
                    "the largest residual the gyro's window accepts")
                  .Above(0));
  t.push_back(Field("estimator.front_end", T::kString, "adaptive_windows", "",
                    "what feeds the passes: the thesis' adaptive windows, or today's wholeBodyDynamics "
                    "(robotology/whole-body-estimators) low-pass filters on them")
                  .OneOf({"adaptive_windows", "whole_body_dynamics"}));
  t.push_back(Field("estimator.low_pass", T::kMap, "{}", "",
                    "wholeBodyDynamics' first-order filters (robots-configuration's iCub files: 3 Hz)"));
  for (const char* key : {"ft_cutoff", "imu_cutoff", "joint_velocity_cutoff", "joint_acceleration_cutoff"})
    t.push_back(
        Field(std::string("estimator.low_pass.") + key, T::kNumber, "3", "Hz", "the filter's cut-off").Above(0));
  t.push_back(Field("estimator.low_pass.use_joint_acceleration", T::kBoolean, "false", "",
                    "filtered joint accelerations, else zero (the iCub files' useJointAcceleration)"));
  t.push_back(Field("estimator.max_sample_age", T::kNumber, "0.01", "s",
                    "a sensor channel sampled longer ago is stale: flagged, not used (YARP "
                    "multipleanalogsensorsclient's timeout)")
                  .Above(0));
  t.push_back(
      Field("estimator.mass_scale", T::kMapOfNumbers, "{}", "", "model error: link -> factor on its mass and inertia")
          .Above(0));
  t.push_back(Field("estimator.inertia_scale", T::kMapOfNumbers, "{}", "",
                    "model error: link -> factor on its inertia about the centre of mass")
                  .Above(0));
  t.push_back(Field("estimator.com_shift", T::kMapOfVector3, "{}", "m",
                    "model error: link -> shift of its centre of mass, link frame"));
}

void AddOutput(std::vector<robot::YamlField>& t) {
  t.push_back(Field("output", T::kMap, "{}", "", "what the run writes (scenarios/OUTPUTS.md)"));
  t.push_back(Field("output.csv", T::kBoolean, "true", "", "write the CSV streams"));
  t.push_back(Field("output.csv_every_ticks", T::kInteger, "1", "", "decimation of the CSV rows").AtLeast(1));
  t.push_back(Field("output.format", T::kString, "csv", "",
                    "the streams as CSV files, one MATLAB v7.3 file (run.mat, the iCub lab's logger layout) or both")
                  .OneOf({"csv", "mat", "both"}));
  t.push_back(Field("output.mat_deflate", T::kInteger, "0", "",
                    "run.mat's chunks: 0 stored as they are, 1-9 shuffled and deflated (smaller, slower)")
                  .AtLeast(0)
                  .AtMost(9));
  t.push_back(Field("output.limb_contacts", T::kBoolean, "false", "",
                    "per sub-graph, the external force against the truth by the number of links touched (Fig. 4.5); "
                    "needs the estimator"));
  t.push_back(Field("output.video", T::kBooleanOrMap, "true", "", "the MP4 video"));
  const std::string v = "output.video.";
  t.push_back(Field(v + "enabled", T::kBoolean, "true", "", "write it"));
  t.push_back(Field(v + "width", T::kInteger, "640", "pixels", "frame width")
                  .AtLeast(16)
                  .Where("even; at most the scene's offwidth"));
  t.push_back(Field(v + "height", T::kInteger, "480", "pixels", "frame height")
                  .AtLeast(16)
                  .Where("even; at most the scene's offheight"));
  t.push_back(Field(v + "fps", T::kNumber, "30", "1/s", "frames per simulated second").Above(0).AtMost(1000));
  t.push_back(Field(v + "newtons_per_meter", T::kNumber, "100", "N/m", "arrow length = force / this").Above(0));
  t.push_back(Field(v + "transparent_robot", T::kBoolean, "false", "", "see-through bodies: arrows inside limbs show"));
  t.push_back(Field(v + "shadows", T::kBoolean, "false", "", "cast shadows (about half the frame rate)"));
  t.push_back(Field(v + "scale_bar", T::kBoolean, "true", "", "a grey arrow of a round force with its label"));
  t.push_back(Field(v + "camera_follow_base", T::kBoolean, "true", "", "the camera's target moves with the base"));
  t.push_back(Field(v + "camera_azimuth", T::kNumber, "150", "deg", "MuJoCo's free camera"));
  t.push_back(Field(v + "camera_elevation", T::kNumber, "-10", "deg", "MuJoCo's free camera"));
  t.push_back(Field(v + "camera_distance", T::kNumber, "1.8", "m", "MuJoCo's free camera").Above(0));
  t.push_back(Field(v + "camera_lookat", T::kVector3, "[0, 0, -0.05]", "m",
                    "the camera's target: from the base's position with camera_follow_base, else in the world"));
  t.push_back(Field(v + "inset", T::kString, "(none)", "",
                    "a link whose sub-graph's external force, estimated and true, a corner plot shows; needs the "
                    "estimator")
                  .Where("a link of the scene"));
}

std::vector<robot::YamlField> ScenarioFields() {
  std::vector<robot::YamlField> t;
  AddTopLevel(t);
  AddNoise(t);
  AddControllers(t);
  AddActuationOptions(t);
  AddMotion(t);
  AddExtraSensors(t);
  AddSensorFaults(t);
  AddEstimator(t);
  AddOutput(t);
  return t;
}

std::string Number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

const robot::YamlSchema& ScenarioSchema() {
  static const robot::YamlSchema schema(
      "icub-forcesim scenario",
      "A scenario of icub_forcesim_run (scenarios/README.md): what to simulate, how the robot moves, what pushes "
      "it, how noisy its sensors are, what runs beside it and what to write. Units SI, angles in radians.",
      ScenarioFields());
  return schema;
}

std::string ControlLawReference() {
  std::ostringstream md;
  md << "| law | gain | unit | default | minimum | in a schedule | meaning |\n"
        "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const std::string& name : controllers::ControlLawNames()) {
    const controllers::ControlLawInfo& info = *controllers::FindControlLaw(name);
    md << "| `" << name << "` | | | | | | " << info.description << " |\n";
    for (const controllers::GainSpec& g : info.gains)
      md << "| | `" << g.name << "` | " << g.unit << " | " << Number(g.default_value) << " | "
         << (std::isfinite(g.minimum) ? Number(g.minimum) : std::string()) << " | " << (g.runtime ? "yes" : "no")
         << " | " << g.meaning << " |\n";
  }
  return md.str();
}

std::string ScenarioReference() {
  return "### Fields\n\n" + robot::MarkdownReference(ScenarioSchema()) + "\n### Control laws and their gains\n\n" +
         ControlLawReference();
}

}  // namespace forcesim::scenarios::config