// What offline estimation sets up before its first row, shared by offline mode (a sensors.csv)
// and the Python module's estimator on arrays, so that both estimate alike: the log's
// description (sensors.yaml), the estimator's model, the sample time and the estimator's settings
// and schedule as the run's estimator had them.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "estimator/estimation_loop.h"
#include "models/robot_config/robot_config.h"
#include "scenarios/observers/recording/sensor_log_description.h"
#include "scenarios/offline/offline_estimation.h"

namespace forcesim::scenarios::offline {

// The description of the log: the one named, else sensors.yaml beside the log if there is one.
std::optional<recording::SensorLogDescription> FindSensorLogDescription(const OfflineOptions& o);

// Kinematics from the fixed base: the option, else the description's, else from the IMU.
bool FixedBaseKinematics(const OfflineOptions& o, const std::optional<recording::SensorLogDescription>& d);

// The estimator's model of the robot (options.urdf, else the configuration's); throws
// std::runtime_error naming the URDF and the configuration when it lacks the robot's frames.
std::unique_ptr<estimator::EogModel> MakeOfflineModel(const OfflineOptions& o, const robot::RobotConfig& robot,
                                                      const std::optional<recording::SensorLogDescription>& described);

// The rows' sample time [s] on a nanosecond grid (printed times such as 0.049 differ from
// k * 0.001 in their last bits). Throws std::runtime_error "<source>: <where(row)>: time: ..." for
// times that do not increase or steps more than 10 % off the median (the differentiators need
// uniform sampling), and "<source>: <too_few>" for fewer than two rows.
double UniformSampleTime(const std::vector<double>& times, const std::string& source,
                         const std::function<std::string(size_t row)>& where,
                         const std::string& too_few = "document: expected a header and at least two rows");

// The estimator's settings: each from the options, else the log's description, else offline
// mode's default; what the run's estimator did and this one cannot is listed in the summary.
struct OfflineEstimatorSetup {
  int encoder_ticks = 200000;
  bool imu_has_angular_acceleration = false;
  double gyro_sigma = 0.0055;
  double period = 0;  // [s]
  estimator::AdaptiveWindowSettings::Search search = estimator::AdaptiveWindowSettings::Search::kIcub;
  estimator::EstimatorSettings settings;
  estimator::EstimationSchedule schedule;   // the run's period and F/T offset calibration, when it had them
  std::vector<std::string> unlike_the_run;  // what the run's estimator did that this one does not
};
OfflineEstimatorSetup SetUpOfflineEstimator(const OfflineOptions& o,
                                            const std::optional<recording::SensorLogDescription>& described, double dt);

// From when Table 4.1 is graded [s from the first row]: when the longest window has filled, as a
// run grades (observers/grading_observer.h).
double OfflineGradingStart(const OfflineEstimatorSetup& setup);

}  // namespace forcesim::scenarios::offline