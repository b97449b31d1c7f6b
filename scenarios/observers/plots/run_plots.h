// PNG plots of a run, drawn by gnuplot from the run's CSV files, in the spirit of the thesis'
// figures: measured vs predicted F/T per limb (Fig. 4.10), true vs estimated external force
// (Fig. 4.11) and true vs estimated joint torques (Fig. 4.12); for the controllers, desired vs
// measured position and torque (Fig. 5.6).
//
// Each Write*Plots() writes a gnuplot script (and the small data files it reads) and returns it
// undrawn: DrawPlots() draws it at once, GnuplotJobs in the background (scenarios/observers/plots/gnuplot_jobs.h).
// A script with no figure to draw has an empty `script`.
#pragma once

#include <string>
#include <vector>

#include "estimator/eog_data.h"
#include "estimator/eog_model.h"
#include "scenarios/observers/plots/gnuplot_jobs.h"
#include "scenarios/observers/plots/plot_decimation.h"

namespace forcesim::scenarios::plots {

struct PlotSelection {
  std::vector<int> joints;     // estimator joints to plot (a few)
  std::vector<int> subgraphs;  // sub-graphs whose external wrench was graded
};

// The series a run's plots draw, as the PlotObserver (and offline mode) gathers them into two
// min/max decimators (scenarios/observers/plots/plot_decimation.h), estimator order. Every tick: per F/T sensor
// the measured force x, y, z [N, sensor frame], then per joint the true torque [N m] (NaN
// offline). Every estimator update: per F/T sensor the predicted force, per joint the estimated
// torque, then per sub-graph the true external force (NaN where not defined or offline) and the
// estimated one (NaN without a contact) [N, contact link frame].
std::vector<std::string> RunPlotStreamColumns(const estimator::EogModel& model);
std::vector<std::string> RunPlotEstimateColumns(const estimator::EogModel& model);
// One row of RunPlotEstimateColumns from an estimate (row sized to the columns). truth_valid and
// truth (per sub-graph, the true external wrench in the estimate's frame) are null offline: NaN.
void RunPlotEstimateRow(const estimator::EogData& estimate, const std::vector<bool>* truth_valid,
                        const std::vector<spatial::Wrench>* truth, std::vector<double>& row);

// Writes <run_dir>/plots.gp for plots/ft_prediction.png, joint_torques.png and external_wrench.png
// and, from the decimators, the files it reads, each with only the series of one figure:
// plots/ft_measured.csv and ft_predicted.csv (per sensor force x, y, z), joint_torques_true.csv
// and joint_torques_estimated.csv (the selected joints), external_forces.csv (per selected
// sub-graph the true force x, y, z, then the estimated one). Without truth (offline) only the
// estimates and the measurements are drawn. Throws std::runtime_error naming a file that cannot
// be written.
PlotScript WriteRunPlots(const std::string& run_dir, const estimator::EogModel& model, const PlotSelection& selection,
                         const MinMaxDecimator& streams, const MinMaxDecimator& estimates, bool with_truth = true);

// Writes <run_dir>/control_plots.gp: per joint (names, a few) the reference and the true position
// (plots/control_positions.png), the desired torque tau_d, the virtual torque as the law saw it
// and the true torque (plots/control_torques.png), each joint's from its own file
// (ControlPlotDataFile): time, q_ref, q_true [deg], tau_desired, tau_hat_seen, tau_true [N m].
PlotScript WriteControlPlots(const std::string& run_dir, const std::vector<std::string>& joints);
// The control plots' data file of a joint, relative to the run folder.
std::string ControlPlotDataFile(const std::string& joint);

// Writes <run_dir>/external_ft_plots.gp for external_ft.csv (ExternalFtObserver):
// the external sensor's wrench against the estimate, six axes (plots/external_ft_wrench.png,
// thesis Fig. 4.11), and per joint in `joints` tau^E = -J^T w^E against tau^E_hat
// (plots/external_ft_torques.png, Fig. 4.12).
PlotScript WriteExternalFtPlots(const std::string& run_dir, const std::vector<std::string>& joints);

// Writes <run_dir>/joint_torque_sensor_plots.gp for external_ft.csv with the
// joint torque sensors' columns (ExternalFtObserver, the v2.0 arm): per sensed joint tau_e =
// -J^T w^E, tau_v and tau_s (plots/joint_torque_sensors.png, thesis Fig. 6.8), and per axis w^E,
// the estimate from the proximal F/T and w_tau from the joint torques
// (plots/joint_torque_wrench.png, Fig. 6.9). `chain`: the chain joints of external_ft.csv in its
// order; `sensed`: the sensed joints in theirs.
PlotScript WriteJointTorqueSensorPlots(const std::string& run_dir, const std::vector<std::string>& chain,
                                       const std::vector<std::string>& sensed);

// Writes <run_dir>/contact_detection_plots.gp for contact_detection.csv
// (ContactDetectionObserver): per F/T sensor the residual |f_measured - f_predicted| (or the
// wrench's, dimensionless), the threshold eta, the detector's xi and the true contact against
// time, as the thesis' Fig. 6.4 (plots/contact_detection.png).
PlotScript WriteContactDetectionPlots(const std::string& run_dir, const std::vector<std::string>& sensors,
                                      bool wrench_residual);

// Writes <run_dir>/limb_contact_plots.gp for limb_contacts.csv
// (LimbContactObserver): per sub-graph (names in its order) the true and the estimated external
// force against time, vertical and horizontal parts in the world frame, with the skin's contact
// count as steps (plots/limb_contacts.png, for thesis Fig. 4.5's crawling). `subgraphs`: every
// sub-graph's name in the file's order; `drawn`: the indices of those to draw (a sub-graph never
// touched has no force to draw).
PlotScript WriteLimbContactPlots(const std::string& run_dir, const std::vector<std::string>& subgraphs,
                                 const std::vector<int>& drawn);

// One phase of constant impedance gains of one joint, as the stiffness plots draw it.
struct StiffnessPlotPhase {
  std::string joint;
  double start = 0, end = 0;     // [s]
  double desired_stiffness = 0;  // [N m/rad]
  bool fitted = false;
  double slope = 0, intercept = 0, slope_half_interval = 0;  // the fit: tau_ext = slope delta + intercept
  std::vector<double> deflection, external_torque;           // [rad], [N m]
};

// Writes <run_dir>/stiffness_plots.gp (data in plots/stiffness_*.dat) for
// plots/stiffness_fit.png, per joint the points, their fits and the desired lines (Fig. 5.7), and
// plots/stiffness_measured.png, measured against desired stiffness with the 95 % intervals
// (Fig. 5.8).
PlotScript WriteStiffnessPlots(const std::string& run_dir, const std::vector<StiffnessPlotPhase>& phases);

}  // namespace forcesim::scenarios::plots