// Measures the stiffness an impedance law gives each of its joints, as the thesis does in
// Figs. 5.7 and 5.8: per phase of constant gains (the law's schedule) and joint, quasi-static
// samples of the deflection delta = q - q_d and the external joint torque
//   tau_ext = tau_hat_d - tau,   tau_hat_d = torque_offset + gravity_compensation x tau_g,
// tau the true transmitted torque (at rest eq. 5.37 makes tau = K_d (q_d - q) + tau_hat_d, so
// tau_ext = K_d delta), and a straight-line fit tau_ext = K delta + c with the 95 % confidence
// interval of K. Samples every 20 ms, from 0.5 s into a phase, where the reference stands still and
// the joint moves slower than 0.02 rad/s (the truth's speed: grading only). Beside it, on the same
// samples, the stiffness from the truth alone: the true external joint torque J^T w (the pushes'
// and contacts', TruthFrame::external_joint_torque) against the deflection, which eq. 5.37 makes
// K_d delta at rest; the two differ by the gravity compensation's error and the torque loop's
// (friction). Writes stiffness.csv, a table in the summary, and plots: the points with their
// fits per joint (Fig. 5.7) and desired against measured stiffness (Fig. 5.8).
#pragma once

#include <string>
#include <vector>

#include "scenarios/observers/experiments/line_fit.h"
#include "scenarios/observers/plots/gnuplot_jobs.h"
#include "scenarios/observers/run_observer.h"

namespace forcesim::scenarios::experiments {

class StiffnessObserver : public observer::RunObserver {
 public:
  static constexpr double kSamplePeriod = 0.02;      // [s]
  static constexpr double kSettleTime = 0.5;         // [s] after a phase starts
  static constexpr double kQuasiStaticSpeed = 0.02;  // [rad/s]

  struct Phase {
    int joint = 0;                                    // robot joint index
    double start = 0, end = 0;                        // [s]
    double desired_stiffness = 0;                     // K_d [N m/rad]
    std::vector<double> deflection, external_torque;  // [rad], [N m]
    std::vector<double> true_external_torque;         // J^T w of the truth [N m]
    LineFit fit;                                      // external_torque against deflection: slope = measured stiffness
    LineFit truth_fit;                                // true_external_torque against deflection
  };

  // output_dir empty: no files, the fits only. Watches every `impedance` law of the scenario.
  StiffnessObserver(const session::Session& session, const std::string& output_dir, bool plots,
                    plots::GnuplotJobs* jobs = nullptr);
  void OnTick(const session::Session& session) override;
  void Finish(const session::Session& session, observer::RunSummary& summary) override;
  const std::vector<Phase>& phases() const { return phases_; }  // law, joint, phase order
  bool empty() const { return phases_.empty(); }

 private:
  std::string Table(const session::Session& session) const;
  void WriteCsv(const session::Session& session) const;
  std::string output_dir_;
  bool plots_ = false;
  plots::GnuplotJobs* jobs_ = nullptr;  // null: the plots are drawn in Finish()
  std::vector<Phase> phases_;
  // per phase: the law's torque offset and gravity-compensation scale for that joint
  std::vector<double> torque_offset_, gravity_scale_;
  long next_sample_tick_ = 0;
};

}  // namespace forcesim::scenarios::experiments