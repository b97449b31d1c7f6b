#include "scenarios/observers/recording/sensor_log_description.h"

#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "models/robot_config/yaml_fields.h"

namespace forcesim::scenarios::recording {

std::string SensorLogDescriptionText(const SensorLogDescription& d) {
  std::ostringstream out;
  out << std::setprecision(std::numeric_limits<double>::max_digits10);  // thresholds read back exactly
  out << "# What stands behind sensors.csv, written by icub_forcesim_run. Offline mode (--offline) reads it\n"
         "# from beside the log and estimates as the run did; its options override these fields.\n";
  out << "sample_time: " << d.sample_time << "   # [s] between rows\n";
  out << "encoders: {ticks_per_revolution: " << d.encoder_ticks_per_revolution << ", sigma: " << d.encoder_sigma
      << "}   # 0 ticks: no quantisation; sigma [rad]\n";
  out << "imu: {angular_acceleration: " << (d.imu_angular_acceleration ? "measured" : "from_gyro")
      << ", gyro_sigma: " << d.gyro_sigma << "}   # gyro output noise [rad/s]\n";
  if (d.estimator) {
    const SensorLogDescription::Estimator& e = *d.estimator;
    out << "estimator:   # the run's\n"
        << "  kinematics: " << (e.fixed_base_kinematics ? "fixed_base" : "imu") << "\n"
        << "  window_search: "
        << (e.window_search == estimator::AdaptiveWindowSettings::Search::kIcub ? "icub" : "full") << "\n"
        << "  velocity_window: " << e.velocity_window << "   # [samples]\n"
        << "  acceleration_window: " << e.acceleration_window << "\n"
        << "  imu_window: " << e.imu_window << "\n"
        << "  velocity_threshold: " << e.velocity_threshold << "   # [rad]\n"
        << "  acceleration_threshold: " << e.acceleration_threshold << "   # [rad]\n"
        << "  imu_threshold: " << e.imu_threshold << "   # [rad/s]\n"
        << "  period: " << e.period << "   # [s]\n"
        << "  joint_positions: " << e.joint_positions << "\n"
        << "  ft_offset_calibration_samples: " << e.ft_offset_calibration_samples << "\n"
        << "  ft_offset_calibration_start: " << e.ft_offset_calibration_start << "   # [s]\n"
        << "  exact_derivatives: " << (e.exact_derivatives ? "true" : "false") << "\n";
    if (e.low_pass)
      out << "  front_end: whole_body_dynamics\n"
          << "  low_pass: {ft_cutoff: " << e.low_pass->ft_cutoff << ", imu_cutoff: " << e.low_pass->imu_cutoff
          << ", joint_velocity_cutoff: " << e.low_pass->joint_velocity_cutoff
          << ", joint_acceleration_cutoff: " << e.low_pass->joint_acceleration_cutoff
          << ", use_joint_acceleration: " << (e.low_pass->use_joint_acceleration ? "true" : "false") << "}   # [Hz]\n";
  }
  return out.str();
}

void WriteSensorLogDescription(const std::string& path, const SensorLogDescription& d) {
  std::ofstream out(path);
  out << SensorLogDescriptionText(d);
  out.close();
  if (!out) throw std::runtime_error(path + ": cannot be written");
}

namespace {

// front_end and low_pass, as a run with today's front end writes them.
void ReadLowPass(robot::Fields& e, SensorLogDescription::Estimator& est) {
  const std::string front_end = e.String("front_end", "adaptive_windows");
  if (front_end != "adaptive_windows" && front_end != "whole_body_dynamics")
    e.Fail("front_end", "expected adaptive_windows or whole_body_dynamics");
  if (front_end == "adaptive_windows") return;
  robot::Fields l(e.Node("low_pass"), e.file(), "estimator.low_pass");
  estimator::LowPassFrontEndSettings lp;
  lp.ft_cutoff = l.Positive("ft_cutoff");
  lp.imu_cutoff = l.Positive("imu_cutoff");
  lp.joint_velocity_cutoff = l.Positive("joint_velocity_cutoff");
  lp.joint_acceleration_cutoff = l.Positive("joint_acceleration_cutoff");
  lp.use_joint_acceleration = l.Boolean("use_joint_acceleration", false);
  l.RejectUnknown();
  est.low_pass = lp;
}

}  // namespace

SensorLogDescription LoadSensorLogDescription(const std::string& path) {
  const YAML::Node root = robot::LoadYamlFile(path, "a sensors.yaml as a run writes it (a map)");
  SensorLogDescription d;
  d.source = path;
  robot::Fields f(root, path, "");
  d.sample_time = f.Positive("sample_time");
  {
    robot::Fields e(f.Node("encoders"), path, "encoders");
    d.encoder_ticks_per_revolution = e.Integer("ticks_per_revolution", 0);
    if (d.encoder_ticks_per_revolution < 0) e.Fail("ticks_per_revolution", "expected an integer >= 0");
    d.encoder_sigma = e.NonNegative("sigma", 0);
    e.RejectUnknown();
  }
  {
    robot::Fields i(f.Node("imu"), path, "imu");
    const std::string a = i.String("angular_acceleration");
    if (a != "measured" && a != "from_gyro")
      i.Fail("angular_acceleration", "expected measured or from_gyro, got '" + a + "'");
    d.imu_angular_acceleration = a == "measured";
    d.gyro_sigma = i.NonNegative("gyro_sigma", 0);
    i.RejectUnknown();
  }
  if (f.Has("estimator")) {
    robot::Fields e(f.Node("estimator"), path, "estimator");
    SensorLogDescription::Estimator est;
    const std::string kinematics = e.String("kinematics", "imu");
    if (kinematics != "imu" && kinematics != "fixed_base") e.Fail("kinematics", "expected imu or fixed_base");
    est.fixed_base_kinematics = kinematics == "fixed_base";
    const std::string search = e.String("window_search", "icub");
    if (search != "icub" && search != "full") e.Fail("window_search", "expected icub or full");
    est.window_search = search == "icub" ? estimator::AdaptiveWindowSettings::Search::kIcub
                                         : estimator::AdaptiveWindowSettings::Search::kFull;
    for (auto [key, window] : {std::pair<const char*, int*>{"velocity_window", &est.velocity_window},
                               {"acceleration_window", &est.acceleration_window},
                               {"imu_window", &est.imu_window}}) {
      *window = e.Integer(key, *window);
      if (*window < 3 || *window > 200) e.Fail(key, "expected a window of 3 to 200 samples, as a scenario's");
    }
    est.velocity_threshold = e.Positive("velocity_threshold");
    est.acceleration_threshold = e.Positive("acceleration_threshold");
    est.imu_threshold = e.Positive("imu_threshold");
    est.period = e.Positive("period", d.sample_time);
    est.joint_positions = e.String("joint_positions", "joint_encoders");
    est.ft_offset_calibration_samples = e.Integer("ft_offset_calibration_samples", 0);
    if (est.ft_offset_calibration_samples < 0) e.Fail("ft_offset_calibration_samples", "expected an integer >= 0");
    est.ft_offset_calibration_start = e.NonNegative("ft_offset_calibration_start", 0);
    est.exact_derivatives = e.Boolean("exact_derivatives", false);
    ReadLowPass(e, est);
    e.RejectUnknown();
    d.estimator = est;
  }
  f.RejectUnknown();
  return d;
}

}  // namespace forcesim::scenarios::recording