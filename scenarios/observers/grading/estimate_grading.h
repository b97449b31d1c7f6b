// Grades the estimator against the simulator's truth tick by tick and prints the statistics in
// the units and layout of the thesis (Table 4.1: predicted minus measured F/T, mean and standard
// deviation per axis and limb, forces in N, moments in N m).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "estimator/eog_data.h"
#include "models/robot_config/robot_config.h"
#include "scenarios/observers/six_axis_statistics.h"
#include "scenarios/session/estimator_bridge.h"
#include "sim/robot_layout.h"
#include "sim/truth_frame.h"

namespace forcesim::scenarios::grading {

// Thesis Table 4.1 as the reference text gives it: per limb five numbers for the mean and five
// for the standard deviation (the sixth column did not survive in the text; which one is
// unknown), forces [N] then moments [N m].
struct ThesisTable41Row {
  const char* limb;
  double mean[5];
  double sigma[5];
};
const std::vector<ThesisTable41Row>& ThesisTable41();

// The thesis' row for a limb label ("right arm", ...), or nullptr.
const ThesisTable41Row* FindThesisTable41Row(const std::string& limb);

// Table 4.1 layout: one pair of rows per entry of `robot.ft_sensors` (in its order, with its limb
// label) and the thesis' numbers beside where the thesis has that limb; `errors` is indexed like
// `ft_names` (the estimator's sensor order).
std::string FormatPredictionErrorTable(const robot::RobotConfig& robot, const std::vector<std::string>& ft_names,
                                       const std::vector<observer::SixAxisStatistics>& errors);

class EstimateGrader {
 public:
  EstimateGrader(const estimator::EogModel& model, const sim::RobotLayout& layout, const session::SimEstimatorMap& map);

  // Adds one tick: the estimator's input and estimate of this tick (its F/T input is the
  // measurement Table 4.1 compares with) and the truth of the same instant. R_world_link: link
  // orientations of the truth (to put the true external wrench in the contact link frame).
  void Add(const estimator::EogMeasurements& input, const estimator::EogData& estimate, const sim::TruthFrame& truth,
           const std::vector<Eigen::Matrix3d>& R_world_link);

  // Table 4.1 layout: predicted minus measured F/T for each sensor whose distal side was not
  // touched, mean and sigma per axis, with the thesis' numbers beside.
  std::string PredictionErrorTable(const robot::RobotConfig& robot) const;
  // Joint torque and external wrench errors.
  std::string EstimateErrorTable() const;

  const observer::SixAxisStatistics& prediction_error(int ft) const { return prediction_error_[ft]; }
  const observer::SixAxisStatistics& external_error(int subgraph) const { return external_error_[subgraph]; }
  double joint_torque_rms(int joint) const;
  double joint_torque_rms() const;  // over all joints
  double joint_torque_max_abs_error() const { return torque_max_abs_; }
  long ticks() const { return ticks_; }
  // Range (max - min) of each joint's true torque over the graded ticks [N m], estimator order.
  std::vector<double> joint_torque_range() const;
  // Of the last Add(): per sub-graph, whether one link was touched and reported, and the true
  // external wrench there in the estimate's frame (contact link, about the estimate's point).
  const std::vector<bool>& last_truth_valid() const { return last_truth_valid_; }
  const std::vector<spatial::Wrench>& last_truth_in_estimate_frame() const { return last_truth_; }

 private:
  const estimator::EogModel& model_;
  const sim::RobotLayout& layout_;
  const session::SimEstimatorMap& map_;
  std::vector<observer::SixAxisStatistics> prediction_error_;  // per estimator F/T sensor
  std::vector<observer::SixAxisStatistics> external_error_;    // per sub-graph, ticks with one contact
  std::vector<double> torque_sum_sq_;
  std::vector<long> torque_count_;  // per joint, the ticks its torque was determined (graded)
  double torque_max_abs_ = 0;
  long undetermined_torques_ = 0;
  double internal_force_sum_sq_ = 0, internal_torque_sum_sq_ = 0, dq_sum_sq_ = 0, ddq_sum_sq_ = 0;
  long internal_count_ = 0;
  std::vector<double> torque_truth_min_, torque_truth_max_;
  std::vector<bool> last_truth_valid_;
  std::vector<spatial::Wrench> last_truth_;
  std::vector<int> touched_links_, touched_link_;  // per sub-graph, scratch of Add()
  long ticks_ = 0;
};

}  // namespace forcesim::scenarios::grading