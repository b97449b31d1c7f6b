// Everything that only watches a run — CSV recorders, grading, video, progress, statistics,
// plots — is a RunObserver: it sees the session after every tick and, once the run is over,
// writes what it has and adds its lines to the summary. The runner composes a Session with the
// observers a run asks for (scenarios/observers/).
#pragma once

#include <exception>
#include <string>
#include <utility>
#include <vector>

#include "scenarios/observers/six_axis_statistics.h"
#include "scenarios/session/session.h"

namespace forcesim::scenarios::observer {

// The estimator's grades of a run (empty when the estimator was off).
struct EstimateReport {
  std::vector<std::string> ft_sensors;              // estimator F/T order
  std::vector<SixAxisStatistics> prediction_error;  // predicted minus measured, untouched limbs
  std::vector<std::string> subgraphs;               // named after their default link
  std::vector<SixAxisStatistics> external_error;    // estimate minus truth, one-contact ticks
  double joint_torque_rms = 0;                      // over joints and graded ticks [N m]; NaN: none graded
  double joint_torque_max = 0;                      // [N m]
};

struct RunSummary {
  std::string output_dir;
  unsigned long noise_seed = 0;  // the scenario's noise.seed (metrics.csv: run.noise_seed)
  std::vector<std::string> files;
  long ticks = 0;
  double simulated_seconds = 0;
  double wall_seconds = 0;             // whole loop
  double simulation_wall_seconds = 0;  // simulator ticks only (physics + sensors + truth)
  double render_wall_seconds = 0;
  int video_frames = 0;
  EstimateReport estimates;
  // One number per line of metrics.csv (what a sweep collects): "<what>.<where>.<quantity>", e.g.
  // control.r_elbow.q_rms_deg, stiffness.r_elbow.phase0.fit, estimator.joint_torque_rms.
  std::vector<std::pair<std::string, double>> metrics;
  // The summary table as observers contribute to it: lines under the run's header, sections in
  // observer order, lines above the output folder.
  std::string header_lines, sections, footer_lines;
  std::string table;  // the printed summary
  // Why the run ended before its duration (empty when it ran to the end), and the failure that
  // ended it (null for a requested stop).
  std::string stopped;
  std::exception_ptr failure;
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  // After each Session::Step().
  virtual void OnTick(const session::Session& session) = 0;
  // Once, after the last tick: close files, list them in summary.files, add summary lines.
  virtual void Finish(const session::Session& session, RunSummary& summary) = 0;
};

}  // namespace forcesim::scenarios::observer