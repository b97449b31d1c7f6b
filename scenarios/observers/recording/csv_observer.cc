#include "scenarios/observers/recording/csv_observer.h"

#include "scenarios/observers/recording/sensor_log_description.h"

namespace forcesim::scenarios::recording {
namespace {

// sensors.yaml: the sensors behind sensors.csv and the run's estimator settings, for offline mode.
SensorLogDescription DescribeSensorLog(const session::Session& session, int every_ticks) {
  const sim::SensorNoiseSettings& noise = session.scenario().noise;
  SensorLogDescription d;
  d.sample_time = every_ticks * session.timestep();
  d.encoder_ticks_per_revolution = noise.encoders.ticks_per_revolution;
  d.encoder_sigma = noise.encoders.sigma;
  d.imu_angular_acceleration = noise.imu.provides_angular_acceleration;
  d.gyro_sigma = noise.imu.GyroOutputSigma(session.timestep());
  if (!session.has_estimator()) return d;
  const config::EstimatorScenarioSettings& es = session.scenario().estimator;
  const estimator::EstimatorSettings& settings = session.estimator().settings();
  SensorLogDescription::Estimator e;
  e.fixed_base_kinematics = es.fixed_base_kinematics;
  e.window_search = es.window_search;
  e.velocity_window = settings.joint_velocity.max_window;
  e.acceleration_window = settings.joint_acceleration.max_window;
  e.imu_window = settings.imu_angular_acceleration.max_window;
  e.velocity_threshold = settings.joint_velocity.threshold;
  e.acceleration_threshold = settings.joint_acceleration.threshold;
  e.imu_threshold = settings.imu_angular_acceleration.threshold;
  e.period = session.estimator_period_ticks() * session.timestep();
  using JP = config::EstimatorScenarioSettings::JointPositions;
  e.joint_positions = es.joint_positions == JP::kJointEncoders   ? "joint_encoders"
                      : es.joint_positions == JP::kMotorEncoders ? "motor_encoders"
                                                                 : "mean";
  e.ft_offset_calibration_samples = es.ft_offset_calibration_samples;
  e.ft_offset_calibration_start = session.ft_offset_calibration_start();
  e.exact_derivatives = es.exact_derivatives;
  if (es.front_end == estimator::EstimatorSettings::FrontEnd::kWholeBodyDynamics) e.low_pass = es.low_pass;
  d.estimator = e;
  return d;
}

}  // namespace

CsvObserver::CsvObserver(const session::Session& session, RunLog& log, const std::string& output_dir, int every_ticks,
                         const grading::GradingObserver* grading)
    : log_(log), output_dir_(output_dir), every_ticks_(every_ticks), grading_(grading) {
  const std::vector<std::string> no_motors;
  streams_ = std::make_unique<RunRecorder>(
      log, session.layout(), session.simulator().has_motors() ? session.simulator().motors().motor_names() : no_motors);
  has_motors_ = session.simulator().has_motors();
  session_has_estimator_ = session.has_estimator();
  has_grading_ = session.has_estimator() && grading_;
  const SensorLogDescription description = DescribeSensorLog(session, every_ticks);
  WriteSensorLogDescription(output_dir + "/sensors.yaml", description);
  log.AddDescription("sensors_yaml", SensorLogDescriptionText(description));  // run.mat only
  if (session.has_estimator()) {
    estimates_ = std::make_unique<EstimateRecorder>(log, session.estimator_model());
    if (grading_) grading_csv_ = std::make_unique<GradingRecorder>(log, session.estimator_model());
  }
}

void CsvObserver::OnTick(const session::Session& session) {
  if ((session.tick() - 1) % every_ticks_ != 0) return;
  streams_->Record(session.sensors(), session.truth());
  if (!estimates_ || !session.estimated_this_tick()) return;
  const double t = session.truth().time;
  estimates_->Record(t, session.estimator().measurements(), session.estimator().data());
  if (grading_csv_)
    grading_csv_->Record(t, grading_->grader().last_truth_valid(), grading_->grader().last_truth_in_estimate_frame());
}

void CsvObserver::Finish(const session::Session&, observer::RunSummary& summary) {
  streams_->Close();  // a file that could not be written is the run's error
  streams_.reset();
  if (estimates_) estimates_->Close();
  estimates_.reset();
  if (grading_csv_) grading_csv_->Close();
  grading_csv_.reset();
  if (!log_.csv()) {
    summary.files.push_back(output_dir_ + "/sensors.yaml");
    return;
  }
  for (const char* f : {"sensors.csv", "sensors.yaml", "skin.csv", "truth.csv", "truth_contacts.csv",
                        "truth_external_wrenches.csv", "truth_joint_wrenches.csv"})
    summary.files.push_back(output_dir_ + "/" + f);
  if (has_motors_) summary.files.push_back(output_dir_ + "/truth_motors.csv");
  if (session_has_estimator_) {
    summary.files.push_back(output_dir_ + "/estimates.csv");
    summary.files.push_back(output_dir_ + "/estimates_joint_wrenches.csv");
  }
  if (has_grading_) summary.files.push_back(output_dir_ + "/grading.csv");
}

}  // namespace forcesim::scenarios::recording