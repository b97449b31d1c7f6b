// PNG plots of a run, drawn by gnuplot from the run's CSV files, in the spirit of the thesis'
// figures: measured vs predicted F/T per limb (Fig. 4.10), true vs estimated external force
// (Fig. 4.11) and true vs estimated joint torques (Fig. 4.12); for the controllers, desired vs
// measured position and torque (Fig. 5.6).
#pragma once

#include <string>
#include <vector>

#include "estimator/eog_model.h"
#include "sim/robot_layout.h"

namespace forcesim::scenarios {

struct PlotSelection {
  std::vector<int> joints;     // estimator joints to plot (a few)
  std::vector<int> subgraphs;  // sub-graphs whose external wrench was graded
};

// Writes <run_dir>/plots.gp and runs gnuplot on it, producing <run_dir>/plots/*.png. Returns the
// PNG paths. Throws std::runtime_error with gnuplot's exit status (and the hint to install
// gnuplot-nox) when it cannot run.
std::vector<std::string> WriteRunPlots(const std::string& run_dir, const sim::RobotLayout& layout,
                                       const estimator::EogModel& model, const PlotSelection& selection);

// Writes <run_dir>/control_plots.gp and runs gnuplot on it: per joint (names, a few) the reference
// and the true position (plots/control_positions.png), the desired torque tau_d, the virtual
// torque as the law saw it and the true torque (plots/control_torques.png), from
// plots/control_plot_data.csv: time, then per joint in `joints` order q_ref, q_true [rad],
// tau_desired, tau_hat_seen, tau_true [N m]. Returns the PNG paths; throws like WriteRunPlots.
std::vector<std::string> WriteControlPlots(const std::string& run_dir, const std::vector<std::string>& joints);

}  // namespace forcesim::scenarios
