// The thesis' second and third experiments (Sect. 4.3.2.2-4.3.2.3, Figs. 4.11 and 4.12), with an
// F/T sensor outside the robot between the pushes and a link (the scenario's external_ft):
//  - its wrench w^E against the estimate w^E_hat from the proximal F/T sensor, both on the link
//    about the sensor's point in the link frame, and both against the truth;
//  - tau^E = -J^T w^E (the torque the joints add to hold the push; estimator/jacobian_transpose.h,
//    from the estimator's model and encoders, as eq. 4.2) against tau^E_hat = tau_hat - tau_hat^I,
//    tau_hat^I the estimate of the still robot before the contact (the thesis' procedure).
// Graded at the estimator's ticks with the sensor's link in contact and the estimate placed on it.
// Writes external_ft.csv, a summary table, metrics and, with plots, the two figures.
//
// With the scenario's joint_torque_sensors (the v2.0 arm, thesis Sect. 6.2.1, Figs. 6.8 and 6.9),
// also: the measured torques tau_s of the sensed joints (a sensor's reading, or the virtual
// torque for the virtual_joints, as the v2.0 shoulder yaw), beside tau_v = tau_hat and
// tau_e = -J^T w^E; and the external wrench from them, w_tau = -(J_m^T)^+ (tau_s - tau_s^I)
// (eqs. 6.2, 6.3 with zeta = 0: the minimum-norm least squares, J_m^T the rows of the sensed
// joints), against w^E and the estimate: with fewer sensed joints than 6, J_m^T has rank < 6 and
// w_tau misses what lies in its null space.
#pragma once

#include <Eigen/SVD>
#include <memory>
#include <string>
#include <vector>

#include "scenarios/observers/plots/gnuplot_jobs.h"
#include "scenarios/observers/recording/csv_writer.h"
#include "scenarios/observers/recording/run_log.h"
#include "scenarios/observers/run_observer.h"
#include "sim/external_ft_sensor.h"
#include "sim/joint_torque_sensor.h"

namespace forcesim::scenarios::experiments {

class ExternalFtObserver : public observer::RunObserver {
 public:
  // [s]: tau_hat^I is the mean estimate of the still robot from this long after the previous
  // contact (or the start) until the next one begins
  static constexpr double kSettleTime = 0.2;
  // output_dir empty: no files. Needs the scenario's external_ft and the estimator.
  ExternalFtObserver(const session::Session& session, const std::string& output_dir, bool plots,
                     plots::GnuplotJobs* jobs = nullptr, recording::RunLog* log = nullptr);
  void OnTick(const session::Session& session) override;
  void Finish(const session::Session& session, observer::RunSummary& summary) override;

  long samples() const { return wrench_vs_sensor_.count(); }
  const observer::SixAxisStatistics& estimate_minus_sensor() const { return wrench_vs_sensor_; }
  const observer::SixAxisStatistics& estimate_minus_truth() const { return wrench_vs_truth_; }
  // per chain joint (chain_joints() order): rms of tau^E_hat - tau^E and the largest |tau^E|
  std::vector<double> torque_rms() const;
  const std::vector<double>& torque_largest() const { return torque_largest_; }
  const std::vector<int>& chain_joints() const { return chain_; }  // estimator joints
  // With joint torque sensors: w_tau - w^E, the rank of J_m^T (the largest seen) and the
  // sensed joints (estimator indices).
  const observer::SixAxisStatistics& joint_torque_wrench_minus_sensor() const { return w_tau_vs_sensor_; }
  int joint_torque_rank() const { return rank_; }
  const std::vector<int>& sensed_joints() const { return sensed_; }

 private:
  std::string output_dir_;
  bool plots_ = false;
  plots::GnuplotJobs* jobs_ = nullptr;  // null: the plots are drawn in Finish()
  sim::ExternalForceTorqueSensor sensor_;
  int link_ = -1, subgraph_ = -1;  // estimator link and its sub-graph
  std::vector<int> chain_;         // estimator joints between the root and the link
  Eigen::VectorXd jt_w_, internal_sum_, internal_;
  long internal_count_ = 0;
  bool in_contact_ = false;
  double last_contact_end_ = 0;
  observer::SixAxisStatistics wrench_vs_sensor_, wrench_vs_truth_, sensor_vs_truth_;
  std::vector<double> torque_sum_sq_, torque_largest_;
  std::unique_ptr<recording::TableWriter> csv_;
  bool csv_file_ = true;  // csv_ writes external_ft.csv (else only run.mat)
  // joint torque sensors
  std::unique_ptr<sim::JointTorqueSensors> torque_sensors_;
  std::vector<int> sensed_;     // estimator joints, chain order
  std::vector<int> sensor_of_;  // per sensed joint: its sensor, or -1 for a virtual one
  Eigen::VectorXd sensor_reading_, tau_s_, tau_s_sum_, tau_s_internal_;
  Eigen::MatrixXd jt_sensed_;  // J_m^T: sensed joints x 6
  Eigen::VectorXd unit_jt_;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd_;  // of jt_sensed_, its storage kept between ticks
  observer::SixAxisStatistics w_tau_vs_sensor_;
  std::vector<double> tau_s_sum_sq_;  // per sensed joint: (tau_s - tau_s^I) - tau_e
  int rank_ = 0;
};

}  // namespace forcesim::scenarios::experiments