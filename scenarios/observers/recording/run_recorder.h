// Writes the sensor and truth streams of a run as tables of its RunLog (CSV, MAT or both) (see scenarios/OUTPUTS.md for
// every column's quantity, unit, frame and direction).
#pragma once

#include <memory>
#include <string>

#include "estimator/eog_data.h"
#include "scenarios/observers/recording/run_log.h"
#include "sim/robot_layout.h"
#include "sim/sensor_frame.h"
#include "sim/truth_frame.h"

namespace forcesim::scenarios::recording {

// Column names of sensors.csv in order (the offline estimator reads the same layout); with the
// motors in the loop, their hall encoders and currents follow the joints.
std::vector<std::string> SensorColumns(const sim::RobotLayout& layout, const std::vector<std::string>& motors = {});

// truth_motors.csv: per motor its exact shaft angle and speed, duty, voltage, back-EMF,
// current, mean current over the step, shaft torque, electrical and mechanical power.
std::vector<std::string> MotorTruthColumns(const std::vector<std::string>& motors);

// Column names of truth.csv in order.
std::vector<std::string> TruthColumns(const sim::RobotLayout& layout);

// estimates.csv: the joint velocities and accelerations the estimator used, virtual joint
// torques, one external wrench per sub-graph (contact link frame, about the contact point, with
// the contact count, and the rank and residual of several contacts' least squares) and the
// no-contact F/T prediction, one row per tick; estimates_joint_wrenches.csv: the internal wrench at
// every joint (parent on child, child frame), laid out like truth_joint_wrenches.csv;
// estimates_contact_forces.csv: with several contacts in a sub-graph, one row per contact and tick
// (its least-squares force, contact link frame), laid out like truth_contacts.csv.
std::vector<std::string> EstimateColumns(const estimator::EogModel& model);
class EstimateRecorder {
 public:
  EstimateRecorder(RunLog& log, const estimator::EogModel& model);
  void Record(double time, const estimator::EogMeasurements& input, const estimator::EogData& estimate);
  // Completes the files; throws std::runtime_error naming a file that could not be written.
  void Close();

 private:
  const estimator::EogModel& model_;
  std::unique_ptr<TableWriter> csv_, joint_wrenches_, contact_forces_;  // estimates*.csv
};

// grading.csv: per tick and sub-graph, the true external wrench in the estimate's frame (contact
// link, about the estimate's point), and whether it is defined (exactly one link touched, and the
// skin reported it): the estimate's counterpart column by column.
std::vector<std::string> GradingColumns(const estimator::EogModel& model);
class GradingRecorder {
 public:
  GradingRecorder(RunLog& log, const estimator::EogModel& model);
  void Record(double time, const std::vector<bool>& valid, const std::vector<spatial::Wrench>& truth_in_estimate_frame);
  void Close() { csv_->Close(); }  // as EstimateRecorder::Close

 private:
  std::unique_ptr<TableWriter> csv_;
};

class RunRecorder {
 public:
  // motors: the plant's motor names (empty with ideal joint torques: no motor columns).
  RunRecorder(RunLog& log, const sim::RobotLayout& layout, const std::vector<std::string>& motors = {});
  void Record(const sensors::SensorFrame& sensors, const sim::TruthFrame& truth);
  void Close();  // as EstimateRecorder::Close

 private:
  const sim::RobotLayout& layout_;
  std::unique_ptr<TableWriter> sensors_, skin_, truth_, contacts_, external_, joint_wrenches_, motors_;
};

}  // namespace forcesim::scenarios::recording