#include "scenarios/observers/experiments/contact_detection_observer.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "scenarios/observers/plots/run_plots.h"

namespace forcesim::scenarios::experiments {

ContactDetectionObserver::ContactDetectionObserver(const session::Session& session, const std::string& output_dir,
                                                   bool plots, plots::GnuplotJobs* jobs, recording::RunLog* log)
    : output_dir_(output_dir), plots_(plots && !output_dir.empty()), jobs_(jobs) {
  const estimator::EogModel& model = session.estimator_model();
  for (const auto& s : model.ft_sensors()) subgraphs_beyond_.push_back(s.subgraphs_beyond);
  const size_t n = subgraphs_beyond_.size();
  truth_.assign(n, false);
  previous_truth_.assign(n, false);
  detected_.assign(n, false);
  onset_time_.assign(n, -1);
  offset_time_.assign(n, -1);
  grades_.assign(n, SensorGrade{});
  if (!output_dir_.empty()) {
    const bool wrench =
        session.scenario().contact_detector.residual == estimator::ContactDetectorSettings::Residual::kWrench;
    const std::string unit = wrench ? " [-]" : " [N]";
    std::vector<std::string> columns{"time [s]"};
    for (const auto& s : model.ft_sensors()) {
      columns.push_back("residual." + s.name + unit);
      columns.push_back("eta." + s.name + unit);
      columns.push_back("xi." + s.name);
      columns.push_back("true_contact." + s.name);
    }
    csv_ = log ? log->Table("contact_detection", columns, plots_)
               : std::make_unique<recording::CsvWriter>(output_dir_ + "/contact_detection.csv", columns);
    csv_file_ = !log || log->csv() || plots_;
  }
}

void ContactDetectionObserver::OnTick(const session::Session& session) {
  const estimator::ContactDetector* detector = session.contact_detector();
  if (!detector || !session.estimated_this_tick()) return;
  const sim::TruthFrame& truth = session.truth();
  const double t = truth.time, dt = session.estimator_period_ticks() * session.timestep();
  std::fill(truth_.begin(), truth_.end(), false);
  for (size_t l = 0; l < truth.external.size(); ++l) {
    if (!truth.external[l].active) continue;
    const int g = session.estimator_map().subgraph_of_sim_link[l];
    for (size_t i = 0; i < subgraphs_beyond_.size(); ++i)
      truth_[i] = truth_[i] || std::count(subgraphs_beyond_[i].begin(), subgraphs_beyond_[i].end(), g) > 0;
  }
  if (csv_) {  // eta (and so xi) only once the calibration window is over
    csv_->Add(t);
    for (size_t i = 0; i < truth_.size(); ++i) {
      const bool calibrated = detector->calibrated();
      csv_->Add(detector->residual()[i]).Add(calibrated ? detector->threshold()[i] : std::nan(""));
      csv_->Add(calibrated ? (detector->contact()[i] ? 1.0 : 0.0) : std::nan("")).Add(truth_[i] ? 1.0 : 0.0);
    }
    csv_->EndRow();
  }
  if (!detector->calibrated()) return;
  for (size_t i = 0; i < truth_.size(); ++i) {
    SensorGrade& g = grades_[i];
    const bool xi = detector->contact()[i];
    if (truth_[i] && !previous_truth_[i]) {  // onset
      ++g.onsets;
      onset_time_[i] = t;
      offset_time_[i] = -1;
    }
    if (!truth_[i] && previous_truth_[i]) {  // offset
      ++g.offsets;
      offset_time_[i] = t;
      onset_time_[i] = -1;
    }
    if (xi && onset_time_[i] >= 0) {
      g.worst_onset_latency = std::max(g.worst_onset_latency, t - onset_time_[i]);
      ++g.detected_onsets;
      onset_time_[i] = -1;
    }
    if (!xi && offset_time_[i] >= 0) {
      g.worst_offset_latency = std::max(g.worst_offset_latency, t - offset_time_[i]);
      ++g.detected_offsets;
      offset_time_[i] = -1;
    }
    if (xi && !truth_[i]) g.false_positive_seconds += dt;
    if (!xi && truth_[i]) g.missed_seconds += dt;
    previous_truth_[i] = truth_[i];
  }
}

void ContactDetectionObserver::Finish(const session::Session& session, observer::RunSummary& summary) {
  const estimator::ContactDetector* detector = session.contact_detector();
  if (!detector) return;
  const bool wrench = detector->settings().residual == estimator::ContactDetectorSettings::Residual::kWrench;
  std::ostringstream out;
  out << std::fixed << std::setprecision(3)
      << (wrench ? "\ncontact detection (thesis eq. 6.1 on the wrench: force and torque parts over their no-contact "
                   "RMS > eta = k)\n"
                 : "\ncontact detection (thesis eq. 6.1: |f_measured - f_predicted| > eta = k x no-contact RMS)\n")
      << std::left << std::setw(18) << "F/T sensor" << std::right << std::setw(10) << (wrench ? "eta [-]" : "eta [N]")
      << std::setw(9) << "onsets" << std::setw(10) << "detected" << std::setw(15) << "onset lag [s]" << std::setw(15)
      << "offset lag [s]" << std::setw(12) << "false + [s]" << std::setw(12) << "missed [s]\n";
  const bool calibrated = detector->calibrated();
  for (size_t i = 0; i < grades_.size() && calibrated; ++i) {  // none over a window never calibrated
    const SensorGrade& g = grades_[i];
    out << std::left << std::setw(18) << session.estimator_model().ft_sensors()[i].name << std::right << std::setw(10)
        << detector->threshold()[i] << std::setw(9) << g.onsets << std::setw(10) << g.detected_onsets << std::setw(15)
        << g.worst_onset_latency << std::setw(15) << g.worst_offset_latency << std::setw(12) << g.false_positive_seconds
        << std::setw(12) << g.missed_seconds << "\n";
  }
  if (!calibrated)  // its thresholds are from less than the calibration window: not the detector's
    out << "not calibrated: the run ended within the calibration time (" << detector->settings().calibration_time
        << " s of contact-free start-up); no threshold was set and no contact detected\n";
  summary.sections += out.str();
  if (csv_) {
    csv_->Close();
    csv_.reset();
    if (csv_file_) summary.files.push_back(output_dir_ + "/contact_detection.csv");
    if (plots_) {
      std::vector<std::string> sensors;
      for (const auto& s : session.estimator_model().ft_sensors()) sensors.push_back(s.name);
      plots::WriteAndDraw(jobs_, "contact plots   ", summary,
                          [&] { return plots::WriteContactDetectionPlots(output_dir_, sensors, wrench); });
    }
  }
  if (!calibrated) return;
  for (size_t i = 0; i < grades_.size(); ++i) {
    const std::string prefix = "contact." + session.estimator_model().ft_sensors()[i].name + ".";
    summary.metrics.emplace_back(prefix + "threshold", detector->threshold()[i]);
    if (grades_[i].detected_onsets > 0)  // a latency over no onset is no statistic: left out
      summary.metrics.emplace_back(prefix + "onset_latency", grades_[i].worst_onset_latency);
    if (grades_[i].detected_offsets > 0)
      summary.metrics.emplace_back(prefix + "offset_latency", grades_[i].worst_offset_latency);
    summary.metrics.emplace_back(prefix + "false_positive_seconds", grades_[i].false_positive_seconds);
    summary.metrics.emplace_back(prefix + "missed_seconds", grades_[i].missed_seconds);
  }
}

}  // namespace forcesim::scenarios::experiments