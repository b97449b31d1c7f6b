// Grades the contact detector (thesis eq. 6.1) against the truth: per F/T sensor, whether the
// truth has a contact or push on its distal sub-graph, tick by tick after the calibration window;
// the detection latency at each onset and offset, the time of false positives and of missed
// contact. Adds a table to the summary; with an output folder, contact_detection.csv (per estimator
// update and sensor: the residual, eta, xi and the true contact) and, with plots,
// plots/contact_detection.png in the manner of the thesis' Fig. 6.4.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "scenarios/observers/plots/gnuplot_jobs.h"
#include "scenarios/observers/recording/csv_writer.h"
#include "scenarios/observers/recording/run_log.h"
#include "scenarios/observers/run_observer.h"

namespace forcesim::scenarios::experiments {

class ContactDetectionObserver : public observer::RunObserver {
 public:
  struct SensorGrade {
    double false_positive_seconds = 0, missed_seconds = 0;
    double worst_onset_latency = 0, worst_offset_latency = 0;                // [s]
    int onsets = 0, offsets = 0, detected_onsets = 0, detected_offsets = 0;  // the latencies' samples
  };

  // output_dir empty: the grades only.
  ContactDetectionObserver(const session::Session& session, const std::string& output_dir = "", bool plots = false,
                           plots::GnuplotJobs* jobs = nullptr, recording::RunLog* log = nullptr);
  void OnTick(const session::Session& session) override;
  void Finish(const session::Session& session, observer::RunSummary& summary) override;
  const std::vector<SensorGrade>& grades() const { return grades_; }  // estimator F/T order

 private:
  std::vector<std::vector<int>> subgraphs_beyond_;  // per sensor: a contact there is one for it
  std::vector<bool> truth_, previous_truth_, detected_;
  std::vector<double> onset_time_, offset_time_;  // of the pending transition, -1 when none
  std::vector<SensorGrade> grades_;
  std::string output_dir_;
  bool plots_ = false;
  plots::GnuplotJobs* jobs_ = nullptr;  // null: the plots are drawn in Finish()
  std::unique_ptr<recording::TableWriter> csv_;
  bool csv_file_ = true;  // csv_ writes contact_detection.csv (else only run.mat)
};

}  // namespace forcesim::scenarios::experiments