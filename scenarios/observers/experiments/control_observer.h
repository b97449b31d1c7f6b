// Watches the control laws: what each saw and commanded, tick by tick, graded against the truth.
// Writes controllers.csv (per controlled joint the references, the encoder, the desired torque
// tau_d, the virtual torque and tau_g as the law saw them, the command y or tau, the fallback
// flag; per motor the duty; per F/T sensor the contact flag xi), adds a tracking table to the
// summary (position error q_ref - q_true, torque error tau_d - tau_true, the virtual torque's
// error as the law saw it, fallback time) and draws desired vs measured position and torque.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "scenarios/observers/plots/gnuplot_jobs.h"
#include "scenarios/observers/recording/csv_writer.h"
#include "scenarios/observers/recording/run_log.h"
#include "scenarios/observers/run_observer.h"

namespace forcesim::scenarios::experiments {

class ControlObserver : public observer::RunObserver {
 public:
  struct JointGrade {
    int joint = 0;                                      // robot joint index
    std::string law;                                    // the law that drives it
    long ticks = 0;                                     // graded ticks
    double position_sum_squares = 0, position_max = 0;  // q_ref - q_true [rad]
    long torque_ticks = 0;                              // ticks with a desired torque (not in fallback)
    double torque_sum_squares = 0, torque_max = 0;      // tau_d - tau_true [N m]
    long seen_ticks = 0;                                // ticks with a finite virtual torque
    double seen_sum_squares = 0;                        // tau_hat as seen - tau_true [N m]
    double fallback_seconds = 0;
    double q_min = 0, q_max = 0;  // true position range [rad]
    double final_error = 0;       // q_ref - q_true at the last tick [rad]
    double PositionRms() const;   // [rad]
    double TorqueRms() const;     // [N m], NaN without desired torques
    double SeenRms() const;       // [N m], NaN without virtual torques
  };

  // output_dir empty: no CSV and no plots, the grades only. every_ticks: CSV rows every so many
  // ticks (as the other streams).
  ControlObserver(const session::Session& session, const std::string& output_dir, int every_ticks, bool plots,
                  plots::GnuplotJobs* jobs = nullptr, recording::RunLog* log = nullptr);
  void OnTick(const session::Session& session) override;
  void Finish(const session::Session& session, observer::RunSummary& summary) override;
  const std::vector<JointGrade>& grades() const { return grades_; }  // controlled joints, scenario order

  // The column names of controllers.csv.
  static std::vector<std::string> Columns(const session::Session& session);

 private:
  std::string output_dir_;
  int every_ticks_ = 1;
  bool plots_ = false;
  plots::GnuplotJobs* jobs_ = nullptr;  // null: the plots are drawn in Finish()
  std::vector<JointGrade> grades_;
  std::vector<bool> acceleration_output_;  // per graded joint: its law writes y
  std::unique_ptr<recording::TableWriter> csv_;
  bool csv_file_ = true;  // csv_ writes controllers.csv (else only run.mat)
  // For the plots, every kPlotStrideTicks ticks: time, then per graded joint q_ref, q_true, tau_d,
  // tau_hat as seen, tau_true (written per plotted joint to ControlPlotDataFile, small files gnuplot reads quickly).
  static constexpr int kPlotStrideTicks = 5;
  std::vector<double> plot_rows_;
};

}  // namespace forcesim::scenarios::experiments