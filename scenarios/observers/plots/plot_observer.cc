#include "scenarios/observers/plots/plot_observer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "scenarios/observers/plots/run_plots.h"

namespace forcesim::scenarios::plots {
namespace {

// Rows of each decimated file: about two per pixel column of a 1400-pixel-wide plot.
constexpr long kMaxPlotRows = 2000;

}  // namespace

PlotObserver::PlotObserver(const session::Session& session, std::string output_dir,
                           const grading::GradingObserver& grading, GnuplotJobs* jobs)
    : output_dir_(std::move(output_dir)),
      grading_(grading),
      jobs_(jobs),
      streams_(static_cast<int>(RunPlotStreamColumns(session.estimator_model()).size()),
               MinMaxDecimator::TicksPerBucket(session.num_ticks(), kMaxPlotRows)),
      estimates_(static_cast<int>(RunPlotEstimateColumns(session.estimator_model()).size()),
                 MinMaxDecimator::TicksPerBucket(session.num_ticks() / std::max(1L, session.estimator_period_ticks()),
                                                 kMaxPlotRows)),
      stream_row_(streams_.num_series()),
      estimate_row_(estimates_.num_series()) {}

void PlotObserver::OnTick(const session::Session& session) {
  const estimator::EogModel& model = session.estimator_model();
  const session::SimEstimatorMap& map = session.estimator_map();
  const double t = session.truth().time;
  // RunPlotStreamColumns: measured F/T forces, then true joint torques, estimator order
  size_t k = 0;
  for (size_t i = 0; i < model.ft_sensors().size(); ++i) {
    const Eigen::Vector3d& f = session.sensors().ft[map.sim_ft_of_estimator_ft[i]].force;
    for (int a = 0; a < 3; ++a) stream_row_[k++] = f(a);
  }
  for (int j = 0; j < model.num_joints(); ++j)
    stream_row_[k++] = session.truth().joint_torque(map.sim_joint_of_estimator_joint[j]);
  streams_.Add(session.tick() - 1, t, stream_row_.data());

  if (!session.estimated_this_tick()) return;
  RunPlotEstimateRow(session.estimator().data(), &grading_.grader().last_truth_valid(),
                     &grading_.grader().last_truth_in_estimate_frame(), estimate_row_);
  estimates_.Add(estimate_count_++, t, estimate_row_.data());
}

void PlotObserver::Finish(const session::Session& session, observer::RunSummary& summary) {
  const grading::EstimateGrader& grader = grading_.grader();
  PlotSelection selection;
  const std::vector<double> range = grader.joint_torque_range();
  std::vector<int> order(range.size());
  for (size_t j = 0; j < order.size(); ++j) order[j] = static_cast<int>(j);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return range[a] > range[b]; });
  selection.joints.assign(order.begin(), order.begin() + std::min<size_t>(6, order.size()));
  for (size_t g = 0; g < session.estimator_model().subgraphs().size(); ++g)
    if (grader.external_error(static_cast<int>(g)).count() > 0) selection.subgraphs.push_back(static_cast<int>(g));
  WriteAndDraw(
      jobs_, "plots           ", summary,
      [&] { return WriteRunPlots(output_dir_, session.estimator_model(), selection, streams_, estimates_); },
      "plots           " + output_dir_ + "/plots/ (gnuplot script plots.gp)\n");
}

}  // namespace forcesim::scenarios::plots