// Grades each sub-graph's external force against the truth by how many links the skin reports
// touched there (thesis Fig. 4.5, crawling: contacts made and broken on every limb, sometimes at
// two places of one limb). At every estimator update and per sub-graph, world frame, forces only:
//  - one contact: the estimated contact force against the true force on that link;
//  - several: the resultant of the estimated forces, which the sub-graph's equations fix, and each
//    contact's force, which they do not (the squeeze between two points is invisible to them:
//    contact_least_squares.h), each against the truth; the rank and residual of the system.
// Counts the contacts made (skin onsets) per sub-graph. Adds a table to the summary and metrics;
// with an output folder, limb_contacts.csv and, with plots, plots/limb_contacts.png.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "scenarios/observers/plots/gnuplot_jobs.h"
#include "scenarios/observers/recording/csv_writer.h"
#include "scenarios/observers/recording/run_log.h"
#include "scenarios/observers/run_observer.h"

namespace forcesim::scenarios::experiments {

class LimbContactObserver : public observer::RunObserver {
 public:
  // One-contact updates this long after the sub-graph's contact count last changed are also graded
  // apart: away from the impacts, which the differentiators' windows smooth over.
  static constexpr double kSettleTime = 0.05;  // [s]

  struct SubgraphGrade {
    long updates_by_contacts[3] = {0, 0, 0};  // updates with 0, 1 and 2 or more skin contacts
    long onsets = 0;                          // updates where the skin found the sub-graph touched after none
    long skin_truth_mismatch = 0;             // updates where the skin's and the truth's touched links differ in number
    long graded_one = 0, graded_several = 0;  // touched updates graded (skin and truth agree, links mapped)
    double true_force_sum_sq = 0;             // |f_true|^2 over the graded updates (a scale for the errors)
    double one_contact_error_sum_sq = 0;      // |f_hat - f_true|^2, one contact
    double settled_error_sum_sq = 0;          // the same, kSettleTime or more after the contact count changed
    long settled_count = 0;
    double resultant_error_sum_sq = 0;      // |sum f_hat - sum f_true|^2, several contacts
    double per_contact_error_sum_sq = 0;    // sum over contacts of |f_hat_i - f_true_i|^2, several
    long per_contact_count = 0;             // contacts behind per_contact_error_sum_sq
    double rank_sum = 0, residual_sum = 0;  // several contacts: the system's rank and residual [N]
    double TrueForceRms() const;
    double OneContactErrorRms() const;  // [N]; NaN without such updates
    double SettledErrorRms() const;     // [N]; NaN without such updates
    double ResultantErrorRms() const;   // [N]; NaN without such updates
    double PerContactErrorRms() const;  // [N]; NaN without such updates
  };

  // Graded from GradingStart(session) on, like the estimate tables; output_dir empty: grades only.
  explicit LimbContactObserver(const session::Session& session, const std::string& output_dir = "", bool plots = false,
                               plots::GnuplotJobs* jobs = nullptr, recording::RunLog* log = nullptr);
  void OnTick(const session::Session& session) override;
  void Finish(const session::Session& session, observer::RunSummary& summary) override;
  const std::vector<SubgraphGrade>& grades() const { return grades_; }  // estimator sub-graph order

 private:
  std::vector<int> true_touched_;         // per sub-graph, scratch
  std::vector<int> previous_contacts_;    // per sub-graph, at the previous graded update (-1 before the first)
  std::vector<double> last_change_time_;  // per sub-graph, when its contact count last changed [s]
  std::vector<Eigen::Vector3d> true_force_, estimated_force_;  // per sub-graph, world, scratch
  std::vector<SubgraphGrade> grades_;
  std::string output_dir_;
  bool plots_ = false;
  plots::GnuplotJobs* jobs_ = nullptr;  // null: the plots are drawn in Finish()
  std::unique_ptr<recording::TableWriter> csv_;
  bool csv_file_ = true;  // csv_ writes limb_contacts.csv (else only run.mat)
};

}  // namespace forcesim::scenarios::experiments