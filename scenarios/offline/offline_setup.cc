#include "scenarios/offline/offline_setup.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "models/robot_config/input_error.h"
#include "models/robot_config/yaml_fields.h"
#include "scenarios/observers/grading/grading_observer.h"
#include "sim/files.h"

namespace forcesim::scenarios::offline {
namespace {

namespace fs = std::filesystem;

// The run's estimator period, in rows of the log: the estimate of every k-th row from the first.
long RowsPerEstimate(const recording::SensorLogDescription::Estimator* run, double dt,
                     std::vector<std::string>& unlike_the_run) {
  if (!run) return 1;
  const long rows = std::max(1L, std::lround(run->period / dt));
  if (std::abs(rows * dt - run->period) <= 1e-9) return rows;
  unlike_the_run.push_back("it ran every " + robot::NumberText(run->period) + " s, not a multiple of the log's " +
                           robot::NumberText(dt) + " s: this one estimates every row");
  return 1;
}

}  // namespace

// The description of the log: the one named, else sensors.yaml beside the log if there is one.
std::optional<recording::SensorLogDescription> FindSensorLogDescription(const OfflineOptions& o) {
  if (!o.use_sensor_description) return std::nullopt;
  if (!o.sensor_description.empty()) return recording::LoadSensorLogDescription(o.sensor_description);
  const std::string beside = (fs::path(o.sensors_csv).parent_path() / "sensors.yaml").string();
  if (!sim::IsRegularFile(beside)) return std::nullopt;
  return recording::LoadSensorLogDescription(beside);
}

bool FixedBaseKinematics(const OfflineOptions& o, const std::optional<recording::SensorLogDescription>& d) {
  if (o.fixed_base_kinematics) return *o.fixed_base_kinematics;
  if (!o.base_link.empty() || !o.base_link_switches.empty()) return true;
  return d && d->estimator && d->estimator->fixed_base_kinematics;
}

std::unique_ptr<estimator::EogModel> MakeOfflineModel(const OfflineOptions& o, const robot::RobotConfig& robot,
                                                      const std::optional<recording::SensorLogDescription>& described) {
  const std::string urdf = o.urdf.empty() ? robot.estimator_urdf : o.urdf;
  const estimator::RobotDescription description = estimator::LoadRobotDescription(urdf);
  estimator::EogOptions options = robot::EstimatorOptions(robot, FixedBaseKinematics(o, described), o.gravity_in_base);
  if (!o.base_link.empty()) {
    if (description.FindLink(o.base_link) < 0)
      throw robot::InputError("--base-link: unknown link '" + o.base_link + "' in " + urdf +
                              "; expected the link assumed fixed (e.g. the sole the robot stands on)");
    options.base_link = o.base_link;
  }
  try {
    return std::make_unique<estimator::EogModel>(description, options);
  } catch (const std::exception& e) {  // a URDF that loads but lacks the robot's frames
    throw std::runtime_error((o.urdf.empty() ? "estimator_urdf " : "--urdf ") + urdf + ": " + e.what() +
                             "; expected a model with the frames that " + robot.source +
                             " names (F/T sensors, IMU, default contacts)");
  }
}

double UniformSampleTime(const std::vector<double>& times, const std::string& source,
                         const std::function<std::string(size_t row)>& where, const std::string& too_few) {
  if (times.size() < 2) throw std::runtime_error(source + ": " + too_few);
  std::vector<double> steps;
  for (size_t i = 1; i < times.size(); ++i) {
    if (!(times[i] > times[i - 1]))
      throw std::runtime_error(source + ": " + where(i) + ": time: expected increasing times");
    steps.push_back(times[i] - times[i - 1]);
  }
  std::vector<double> sorted = steps;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double dt = std::round(sorted[sorted.size() / 2] * 1e9) / 1e9;
  for (size_t i = 0; i < steps.size(); ++i)
    if (std::abs(steps[i] - dt) > 0.1 * dt)
      throw std::runtime_error(source + ": " + where(i + 1) + ": time: expected uniform sampling every " +
                               std::to_string(dt) + " s (the differentiators need it), got a step of " +
                               std::to_string(steps[i]) + " s; resample the log");
  return dt;
}

OfflineEstimatorSetup SetUpOfflineEstimator(const OfflineOptions& o,
                                            const std::optional<recording::SensorLogDescription>& described,
                                            double dt) {
  OfflineEstimatorSetup e;
  const recording::SensorLogDescription::Estimator* run =
      described && described->estimator ? &*described->estimator : nullptr;
  e.encoder_ticks =
      o.encoder_ticks_per_revolution.value_or(described ? described->encoder_ticks_per_revolution : 200000);
  e.imu_has_angular_acceleration =
      o.imu_has_angular_acceleration.value_or(described && described->imu_angular_acceleration);
  e.gyro_sigma = o.gyro_sigma.value_or(described ? described->gyro_sigma : 0.0055);
  e.schedule.period_samples = RowsPerEstimate(run, dt, e.unlike_the_run);
  e.period = e.schedule.period_samples * dt;
  e.settings = estimator::EstimatorSettings::ForSensors(e.encoder_ticks, described ? described->encoder_sigma : 0,
                                                        e.imu_has_angular_acceleration, e.gyro_sigma, e.period);
  if (run) {
    e.settings.joint_velocity.max_window = run->velocity_window;
    e.settings.joint_acceleration.max_window = run->acceleration_window;
    e.settings.imu_angular_acceleration.max_window = run->imu_window;
    if (!o.encoder_ticks_per_revolution) {  // as the run set them (a scenario may have chosen them)
      e.settings.joint_velocity.threshold = run->velocity_threshold;
      e.settings.joint_acceleration.threshold = run->acceleration_threshold;
    }
    if (!o.gyro_sigma) e.settings.imu_angular_acceleration.threshold = run->imu_threshold;
    e.schedule.ft_offset_calibration_samples = run->ft_offset_calibration_samples;
    e.schedule.ft_offset_calibration_start = run->ft_offset_calibration_start;
    if (run->joint_positions != "joint_encoders")
      e.unlike_the_run.push_back("it read the joint angles from " + run->joint_positions +
                                 ", the log has the joint encoders'");
    if (run->exact_derivatives) e.unlike_the_run.push_back("it had the simulator's exact dq and ddq");
    if (run->low_pass) {  // today's front end, as the run had it
      e.settings.front_end = estimator::EstimatorSettings::FrontEnd::kWholeBodyDynamics;
      e.settings.low_pass = *run->low_pass;
    }
  }
  if (described && std::abs(described->sample_time - dt) > 1e-9)
    e.unlike_the_run.push_back(described->source + " gives a sample time of " +
                               robot::NumberText(described->sample_time) + " s, the log's rows are " +
                               robot::NumberText(dt) + " s apart");
  e.search = o.window_search.value_or(run ? run->window_search : estimator::AdaptiveWindowSettings::Search::kIcub);
  e.settings.SetWindowSearch(e.search);
  return e;
}

double OfflineGradingStart(const OfflineEstimatorSetup& setup) {
  const estimator::EstimatorSettings& settings = setup.settings;
  const int longest_window = std::max({settings.joint_velocity.max_window, settings.joint_acceleration.max_window,
                                       settings.imu_angular_acceleration.max_window});
  return std::max(grading::kGradingStart, longest_window * setup.period);
}

}  // namespace forcesim::scenarios::offline