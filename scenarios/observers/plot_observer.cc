#include "scenarios/observers/plot_observer.h"

#include <algorithm>
#include <stdexcept>

#include "scenarios/run_plots.h"

namespace forcesim::scenarios {

void PlotObserver::Finish(const Session& session, RunSummary& summary) {
  const EstimateGrader& grader = grading_.grader();
  PlotSelection selection;
  const std::vector<double> range = grader.joint_torque_range();
  std::vector<int> order(range.size());
  for (size_t j = 0; j < order.size(); ++j) order[j] = static_cast<int>(j);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return range[a] > range[b]; });
  selection.joints.assign(order.begin(), order.begin() + std::min<size_t>(6, order.size()));
  for (size_t g = 0; g < session.estimator_model().subgraphs().size(); ++g)
    if (grader.external_error(static_cast<int>(g)).count() > 0) selection.subgraphs.push_back(static_cast<int>(g));
  try {
    for (const auto& png : WriteRunPlots(output_dir_, session.layout(), session.estimator_model(), selection))
      summary.files.push_back(png);
    summary.footer_lines += "plots           " + output_dir_ + "/plots/ (gnuplot script plots.gp)\n";
  } catch (const std::runtime_error& e) {
    summary.footer_lines += std::string("plots           not drawn: ") + e.what() + "\n";
  }
}

}  // namespace forcesim::scenarios
