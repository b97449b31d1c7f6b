#include "scenarios/observers/plots/run_plots.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace forcesim::scenarios::plots {
namespace {

namespace fs = std::filesystem;

// Index of the first column whose name starts with `prefix`.
int ColumnStartingWith(const std::vector<std::string>& columns, const std::string& prefix) {
  for (size_t i = 0; i < columns.size(); ++i)
    if (columns[i].rfind(prefix, 0) == 0) return static_cast<int>(i) + 1;
  throw std::logic_error("plot: no column starting with '" + prefix + "'");
}

std::string Quoted(const std::string& s) { return "'" + s + "'"; }

const char* kGnuplotPreamble =
    "set datafile separator ','\nset terminal pngcairo size 1400,1000 font ',10' noenhanced\nset grid\n"
    "set key top right font ',8'\nset xlabel 'time [s]'\n";

}  // namespace

std::vector<std::string> RunPlotStreamColumns(const estimator::EogModel& model) {
  std::vector<std::string> c;
  const char* axes[] = {"x", "y", "z"};
  for (const auto& s : model.ft_sensors())
    for (const char* a : axes) c.push_back("ft." + s.name + ".force." + a + " [N] {sensor}");
  for (const auto& j : model.joint_names()) c.push_back("tau." + j + " [N m]");
  return c;
}

std::vector<std::string> RunPlotEstimateColumns(const estimator::EogModel& model) {
  std::vector<std::string> c;
  const char* axes[] = {"x", "y", "z"};
  for (const auto& s : model.ft_sensors())
    for (const char* a : axes) c.push_back("ft_predicted." + s.name + ".force." + a + " [N] {sensor}");
  for (const auto& j : model.joint_names()) c.push_back("tau_hat." + j + " [N m]");
  for (const auto& g : model.subgraphs()) {
    for (const char* a : axes) c.push_back("external_true." + g.default_link + ".force." + a + " [N] {link}");
    for (const char* a : axes) c.push_back("external_hat." + g.default_link + ".force." + a + " [N] {link}");
  }
  return c;
}

void RunPlotEstimateRow(const estimator::EogData& e, const std::vector<bool>* truth_valid,
                        const std::vector<spatial::Wrench>* truth, std::vector<double>& row) {
  size_t k = 0;
  for (const spatial::Wrench& w : e.predicted_ft)
    for (int a = 0; a < 3; ++a) row[k++] = w.force(a);
  for (Eigen::Index j = 0; j < e.joint_torques.size(); ++j) row[k++] = e.joint_torques(j);
  for (size_t g = 0; g < e.subgraphs.size(); ++g) {
    const bool defined = truth_valid && (*truth_valid)[g];
    for (int a = 0; a < 3; ++a) row[k++] = defined ? (*truth)[g].force(a) : std::nan("");
    const bool contact = e.subgraphs[g].num_contacts > 0;
    for (int a = 0; a < 3; ++a) row[k++] = contact ? e.subgraphs[g].wrench_at_point_in_link.force(a) : std::nan("");
  }
}

namespace {

// What the run's three figures share while plots.gp is written.
struct RunPlotFigures {
  const estimator::EogModel& model;
  const MinMaxDecimator &streams, &estimates;
  std::vector<std::string> stream_columns, estimate_columns;
  fs::path plots;
  std::ofstream& gp;
  PlotScript& script;
  bool with_truth;
  const char* axes[3] = {"x", "y", "z"};
  const char* colours[3] = {"#d62728", "#2ca02c", "#1f77b4"};

  // Each figure reads files of its own with only the series it draws (gnuplot parses every field
  // of a row for every curve): `series` are indices into the decimator's columns, the file's
  // gnuplot column of series k is k + 2.
  std::string Write(const MinMaxDecimator& d, const std::vector<std::string>& columns, const std::string& file,
                    const std::vector<int>& series) const {
    d.Write((plots / file).string(), columns, series);
    return "'plots/" + file + "'";
  }
  static int Find(const std::vector<std::string>& columns, const std::string& prefix) {
    return ColumnStartingWith(columns, prefix) - 1;
  }
};

// F/T: measured (thin) and predicted with nothing touching (thick), per sensor.
void WriteFtPredictionFigure(RunPlotFigures& f) {
  std::vector<int> measured, predicted;
  for (const auto& s : f.model.ft_sensors())
    for (const char* a : f.axes) {
      const std::string axis = std::string(".force.") + a;
      measured.push_back(f.Find(f.stream_columns, "ft." + s.name + axis));
      predicted.push_back(f.Find(f.estimate_columns, "ft_predicted." + s.name + axis));
    }
  const std::string measured_file = f.Write(f.streams, f.stream_columns, "ft_measured.csv", measured);
  const std::string predicted_file = f.Write(f.estimates, f.estimate_columns, "ft_predicted.csv", predicted);
  f.gp << "set output 'plots/ft_prediction.png'\nset multiplot layout 2,2 title "
          "'F/T sensors: measured (thin) and predicted by the model with no contact (thick), sensor frame'\n";
  for (size_t i = 0; i < f.model.ft_sensors().size(); ++i) {
    f.gp << "set title " << Quoted(f.model.ft_sensors()[i].name) << "\nset ylabel 'force [N]'\nplot ";
    for (int k = 0; k < 3; ++k) {
      const size_t column = 2 + 3 * i + k;
      f.gp << (k ? ", " : "") << measured_file << " skip 1 using 1:" << column << " with lines lw 0.6 lc rgb '"
           << f.colours[k] << "' title 'f_" << f.axes[k] << " measured', " << predicted_file
           << " skip 1 using 1:" << column << " with lines lw 2 lc rgb '" << f.colours[k] << "' dt 2 title 'f_"
           << f.axes[k] << " predicted'";
    }
    f.gp << "\n";
  }
  f.gp << "unset multiplot\n";
  f.script.pngs.push_back((f.plots / "ft_prediction.png").string());
}

// Joint torques: true (thin) and estimated (thick, dashed).
void WriteJointTorqueFigure(RunPlotFigures& f, const std::vector<int>& joints) {
  std::vector<int> truth, estimated;
  for (int j : joints) {
    const std::string& name = f.model.joint_names()[j];
    truth.push_back(f.Find(f.stream_columns, "tau." + name + " "));
    estimated.push_back(f.Find(f.estimate_columns, "tau_hat." + name + " "));
  }
  const std::string truth_file =
      f.with_truth ? f.Write(f.streams, f.stream_columns, "joint_torques_true.csv", truth) : "";
  const std::string estimated_file = f.Write(f.estimates, f.estimate_columns, "joint_torques_estimated.csv", estimated);
  const int rows = (static_cast<int>(joints.size()) + 1) / 2;
  f.gp << "set output 'plots/joint_torques.png'\nset multiplot layout " << rows << ",2 title "
       << Quoted(f.with_truth ? "Joint torques: true (thin) and estimated by the EOG (thick, dashed)"
                              : "Joint torques estimated by the EOG")
       << "\nset ylabel 'torque [N m]'\n";
  for (size_t k = 0; k < joints.size(); ++k) {
    f.gp << "set title " << Quoted(f.model.joint_names()[joints[k]]) << "\nplot ";
    if (f.with_truth)
      f.gp << truth_file << " skip 1 using 1:" << 2 + k << " with lines lw 0.8 lc rgb 'black' title 'true', ";
    f.gp << estimated_file << " skip 1 using 1:" << 2 + k
         << " with lines lw 2 dt 2 lc rgb '#ff7f0e' title 'estimated'\n";
  }
  f.gp << "unset multiplot\n";
  f.script.pngs.push_back((f.plots / "joint_torques.png").string());
}

// External forces where a contact was graded: true (thin) and estimated (thick, dashed); the
// file holds per sub-graph the true force x, y, z, then the estimated one.
void WriteExternalForceFigure(RunPlotFigures& f, const std::vector<int>& subgraphs) {
  std::vector<int> series;
  for (int g : subgraphs) {
    const std::string& sub = f.model.subgraphs()[g].default_link;
    for (const char* kind : {"external_true.", "external_hat."})
      for (const char* a : f.axes) series.push_back(f.Find(f.estimate_columns, kind + sub + ".force." + a));
  }
  const std::string file = f.Write(f.estimates, f.estimate_columns, "external_forces.csv", series);
  f.gp << "set output 'plots/external_wrench.png'\nset multiplot layout " << subgraphs.size() << ",1 title "
       << Quoted(f.with_truth
                     ? "External force at the contact: true (thin) and estimated (thick, dashed), contact link frame"
                     : "External force at the contact, estimated, contact link frame")
       << "\nset ylabel 'force [N]'\n";
  for (size_t i = 0; i < subgraphs.size(); ++i) {
    f.gp << "set title " << Quoted("sub-graph of " + f.model.subgraphs()[subgraphs[i]].default_link) << "\nplot ";
    for (int k = 0; k < 3; ++k) {
      const size_t true_column = 2 + 6 * i + k;
      f.gp << (k ? ", " : "");
      if (f.with_truth)
        f.gp << file << " skip 1 using 1:" << true_column << " with lines lw 0.8 lc rgb '" << f.colours[k]
             << "' title 'f_" << f.axes[k] << " true', ";
      f.gp << file << " skip 1 using 1:" << true_column + 3 << " with lines lw 2 dt 2 lc rgb '" << f.colours[k]
           << "' title 'f_" << f.axes[k] << " estimated'";
    }
    f.gp << "\n";
  }
  f.gp << "unset multiplot\n";
  f.script.pngs.push_back((f.plots / "external_wrench.png").string());
}

}  // namespace

PlotScript WriteRunPlots(const std::string& run_dir, const estimator::EogModel& model, const PlotSelection& selection,
                         const MinMaxDecimator& streams, const MinMaxDecimator& estimates, bool with_truth) {
  const fs::path plots = fs::path(run_dir) / "plots";
  fs::create_directories(plots);
  PlotScript script{run_dir, "plots.gp", {}};
  std::ofstream gp(fs::path(run_dir) / script.script);
  gp << "# gnuplot script written by icub_forcesim_run; run from the run folder: gnuplot plots.gp\n"
     << "# data: plots/*.csv, the run's streams (every tick) and estimates (every estimator update) min/max-decimated\n"
     << "# to about 2000 rows (two rows per bucket of ticks: its minimum, then its maximum), one pair of files per "
        "figure\n"
     << kGnuplotPreamble;
  RunPlotFigures figures{model, streams, estimates, RunPlotStreamColumns(model), RunPlotEstimateColumns(model), plots,
                         gp,    script,  with_truth};
  WriteFtPredictionFigure(figures);
  if (!selection.joints.empty()) WriteJointTorqueFigure(figures, selection.joints);
  if (!selection.subgraphs.empty()) WriteExternalForceFigure(figures, selection.subgraphs);
  gp.close();
  if (!gp) throw std::runtime_error(run_dir + "/plots.gp: file: cannot be written");
  return script;
}

std::string ControlPlotDataFile(const std::string& joint) { return "plots/control_" + joint + ".csv"; }

PlotScript WriteControlPlots(const std::string& run_dir, const std::vector<std::string>& joints) {
  if (joints.empty()) return {};
  fs::create_directories(fs::path(run_dir) / "plots");
  std::ofstream gp(fs::path(run_dir) / "control_plots.gp");
  gp << "# gnuplot script written by icub_forcesim_run; run from the run folder: gnuplot control_plots.gp\n"
     << "# data: plots/control_<joint>.csv: time, q_ref, q_true [deg], tau_desired, tau_hat_seen, tau_true [N m]\n"
     << kGnuplotPreamble;
  const int rows = (static_cast<int>(joints.size()) + 1) / 2;
  gp << "set output 'plots/control_positions.png'\nset multiplot layout " << rows
     << ",2 title 'Controlled joints: reference (dashed) and true position (solid)'\nset ylabel 'position [deg]'\n";
  for (const std::string& joint : joints) {
    const std::string data = Quoted(ControlPlotDataFile(joint));
    gp << "set title " << Quoted(joint) << "\nplot " << data
       << " skip 1 using 1:2 with lines lw 2 dt 2 lc rgb 'black' title 'reference', " << data
       << " skip 1 using 1:3 with lines lw 1 lc rgb '#d62728' title 'true'\n";
  }
  gp << "unset multiplot\n";
  gp << "set output 'plots/control_torques.png'\nset multiplot layout " << rows
     << ",2 title 'Controlled joints: desired torque tau_d (dashed), virtual torque as the law saw it (orange), true "
        "torque (black)'\nset ylabel 'torque [N m]'\n";
  for (const std::string& joint : joints) {
    const std::string data = Quoted(ControlPlotDataFile(joint));
    gp << "set title " << Quoted(joint) << "\nplot " << data
       << " skip 1 using 1:6 with lines lw 0.8 lc rgb 'black' title 'true', " << data
       << " skip 1 using 1:5 with lines lw 1 lc rgb '#ff7f0e' title 'virtual (seen)', " << data
       << " skip 1 using 1:4 with lines lw 2 dt 2 lc rgb '#1f77b4' title 'desired'\n";
  }
  gp << "unset multiplot\n";
  gp.close();
  return {run_dir,
          "control_plots.gp",
          {(fs::path(run_dir) / "plots" / "control_positions.png").string(),
           (fs::path(run_dir) / "plots" / "control_torques.png").string()}};
}

PlotScript WriteExternalFtPlots(const std::string& run_dir, const std::vector<std::string>& joints) {
  fs::create_directories(fs::path(run_dir) / "plots");
  std::ofstream gp(fs::path(run_dir) / "external_ft_plots.gp");
  gp << "# gnuplot script written by icub_forcesim_run; run from the run folder: gnuplot external_ft_plots.gp\n"
     << kGnuplotPreamble << "data = 'external_ft.csv'\n";
  // external_ft.csv: time, w^E (6), w^E_hat (6), w^E true (6), then per joint tau^E, tau^E_hat
  const char* axes[] = {"f_x [N]", "f_y [N]", "f_z [N]", "mu_x [N m]", "mu_y [N m]", "mu_z [N m]"};
  gp << "set output 'plots/external_ft_wrench.png'\nset multiplot layout 3,2 title 'External wrench at the sensor "
        "(link frame): external F/T sensor (black) and estimate from the proximal F/T (orange)'\n";
  for (int a = 0; a < 6; ++a)
    gp << "set title " << Quoted(axes[a]) << "\nplot data skip 1 using 1:" << 2 + a
       << " with points pt 7 ps 0.3 lc rgb 'black' title 'external sensor', data skip 1 using 1:" << 8 + a
       << " with points pt 7 ps 0.3 lc rgb '#ff7f0e' title 'estimate'\n";
  gp << "unset multiplot\n";
  if (!joints.empty()) {
    const int rows = (static_cast<int>(joints.size()) + 1) / 2;
    gp << "set output 'plots/external_ft_torques.png'\nset multiplot layout " << rows
       << ",2 title 'External joint torques: -J^T w^E of the external sensor (black) and tau_hat - tau_hat^I "
          "(orange)'\n"
          "set ylabel 'torque [N m]'\n";
    for (size_t k = 0; k < joints.size(); ++k) {
      const int first = 20 + 2 * static_cast<int>(k);
      gp << "set title " << Quoted(joints[k]) << "\nplot data skip 1 using 1:" << first
         << " with points pt 7 ps 0.3 lc rgb 'black' title '-J^T w^E', data skip 1 using 1:" << first + 1
         << " with points pt 7 ps 0.3 lc rgb '#ff7f0e' title 'estimate'\n";
    }
    gp << "unset multiplot\n";
  }
  gp.close();
  PlotScript script{
      run_dir, "external_ft_plots.gp", {(fs::path(run_dir) / "plots" / "external_ft_wrench.png").string()}};
  if (!joints.empty()) script.pngs.push_back((fs::path(run_dir) / "plots" / "external_ft_torques.png").string());
  return script;
}

PlotScript WriteJointTorqueSensorPlots(const std::string& run_dir, const std::vector<std::string>& chain,
                                       const std::vector<std::string>& sensed) {
  fs::create_directories(fs::path(run_dir) / "plots");
  std::ofstream gp(fs::path(run_dir) / "joint_torque_sensor_plots.gp");
  gp << "# gnuplot script written by icub_forcesim_run; run from the run folder: gnuplot joint_torque_sensor_plots.gp\n"
     << kGnuplotPreamble << "data = 'external_ft.csv'\n";
  // external_ft.csv: time, w^E (6), estimate (6), truth (6), per chain joint tau^E and tau^E_hat,
  // per sensed joint tau_s and tau_v, then w_tau (6)
  const int chain_first = 20, sensed_first = chain_first + 2 * static_cast<int>(chain.size());
  const int w_tau_first = sensed_first + 2 * static_cast<int>(sensed.size());
  const int rows = (static_cast<int>(sensed.size()) + 1) / 2;
  gp << "set output 'plots/joint_torque_sensors.png'\nset multiplot layout " << rows << ",2 title "
     << Quoted(
            "Joint torques in contact (thesis Fig. 6.8): tau_e = -J^T w^E of the external sensor (black), virtual "
            "tau_v (orange), measured tau_s (blue); tau_v and tau_s also hold the weight of the arm, tau_e does not")
     << "\nset ylabel 'torque [N m]'\n";
  for (size_t k = 0; k < sensed.size(); ++k) {
    const auto it = std::find(chain.begin(), chain.end(), sensed[k]);
    if (it == chain.end()) throw std::logic_error("plot: sensed joint " + sensed[k] + " is not in the chain");
    const int tau_e = chain_first + 2 * static_cast<int>(it - chain.begin());
    const int tau_s = sensed_first + 2 * static_cast<int>(k);
    gp << "set title " << Quoted(sensed[k]) << "\nplot data skip 1 using 1:" << tau_e
       << " with points pt 7 ps 0.3 lc rgb 'black' title 'tau_e', data skip 1 using 1:" << tau_s + 1
       << " with points pt 7 ps 0.3 lc rgb '#ff7f0e' title 'tau_v', data skip 1 using 1:" << tau_s
       << " with points pt 7 ps 0.3 lc rgb '#1f77b4' title 'tau_s'\n";
  }
  gp << "unset multiplot\n";
  const char* axes[] = {"f_x [N]", "f_y [N]", "f_z [N]", "mu_x [N m]", "mu_y [N m]", "mu_z [N m]"};
  gp << "unset ylabel\nset output 'plots/joint_torque_wrench.png'\nset multiplot layout 3,2 title "
     << Quoted(
            "External wrench at the sensor (thesis Fig. 6.9): external sensor (black), estimate from the proximal F/T "
            "(orange), w_tau from the joint torques (blue): J_m^T has rank < 6")
     << "\n";
  for (int a = 0; a < 6; ++a)
    gp << "set title " << Quoted(axes[a]) << "\nplot data skip 1 using 1:" << 2 + a
       << " with points pt 7 ps 0.3 lc rgb 'black' title 'external sensor', data skip 1 using 1:" << 8 + a
       << " with points pt 7 ps 0.3 lc rgb '#ff7f0e' title 'estimate', data skip 1 using 1:" << w_tau_first + a
       << " with points pt 7 ps 0.3 lc rgb '#1f77b4' title 'w_tau'\n";
  gp << "unset multiplot\n";
  gp.close();
  return {run_dir,
          "joint_torque_sensor_plots.gp",
          {(fs::path(run_dir) / "plots" / "joint_torque_sensors.png").string(),
           (fs::path(run_dir) / "plots" / "joint_torque_wrench.png").string()}};
}

PlotScript WriteContactDetectionPlots(const std::string& run_dir, const std::vector<std::string>& sensors,
                                      bool wrench_residual) {
  fs::create_directories(fs::path(run_dir) / "plots");
  std::ofstream gp(fs::path(run_dir) / "contact_detection_plots.gp");
  gp << "# gnuplot script written by icub_forcesim_run; run from the run folder: gnuplot contact_detection_plots.gp\n"
     << kGnuplotPreamble << "data = 'contact_detection.csv'\n";
  // contact_detection.csv: time, then per sensor residual, eta, xi, true contact; xi and the truth
  // are drawn as steps at 1.3 and 1.15 x eta, so that they sit above the threshold line
  gp << "set output 'plots/contact_detection.png'\nset multiplot layout 2,2 title "
     << Quoted(std::string("Contact detection (thesis eq. 6.1, Fig. 6.4): ") +
               (wrench_residual ? "wrench residual" : "|f_measured - f_predicted|") +
               " (black), threshold eta (red, dashed), xi (blue) and the true contact (green) as steps")
     << "\nset ylabel " << Quoted(wrench_residual ? "residual [-]" : "residual [N]") << "\n";
  for (size_t k = 0; k < sensors.size(); ++k) {
    const int first = 2 + 4 * static_cast<int>(k);
    gp << "set title " << Quoted(sensors[k]) << "\nplot data skip 1 using 1:" << first
       << " with lines lw 1 lc rgb 'black' title 'residual', data skip 1 using 1:" << first + 1
       << " with lines lw 2 dt 2 lc rgb '#d62728' title 'eta', data skip 1 using 1:($" << first + 2 << " * 1.3 * $"
       << first + 1 << ") with steps lw 2 lc rgb '#1f77b4' title 'xi', data skip 1 using 1:($" << first + 3
       << " * 1.15 * $" << first + 1 << ") with steps lw 2 lc rgb '#2ca02c' title 'true contact'\n";
  }
  gp << "unset multiplot\n";
  gp.close();
  return {run_dir, "contact_detection_plots.gp", {(fs::path(run_dir) / "plots" / "contact_detection.png").string()}};
}

PlotScript WriteLimbContactPlots(const std::string& run_dir, const std::vector<std::string>& subgraphs,
                                 const std::vector<int>& drawn) {
  if (drawn.empty()) return {};
  fs::create_directories(fs::path(run_dir) / "plots");
  std::ofstream gp(fs::path(run_dir) / "limb_contact_plots.gp");
  gp << "# gnuplot script written by icub_forcesim_run; run from the run folder: gnuplot limb_contact_plots.gp\n"
     << kGnuplotPreamble << "data = 'limb_contacts.csv'\n";
  // limb_contacts.csv: time, then per sub-graph the skin's and the truth's contact counts, the true
  // force x, y, z and the estimated one [N, world]
  const int rows = (static_cast<int>(drawn.size()) + 1) / 2;
  gp << "set output 'plots/limb_contacts.png'\nset multiplot layout " << rows << ",2 title "
     << Quoted(
            "External force per sub-graph, world frame: vertical (solid) and horizontal (dashed), true (green) and "
            "estimated (orange); grey steps: contacts the skin reports (right axis)")
     << "\nset ylabel 'force [N]'\nset y2label 'contacts'\nset y2range [0:4]\nset y2tics 1\n";
  for (const int k : drawn) {
    const int c = 2 + 8 * k;
    gp << "set title " << Quoted(subgraphs[k]) << "\nplot data skip 1 using 1:" << c + 4
       << " with lines lw 2 lc rgb '#2ca02c' title 'f_z true', data skip 1 using 1:" << c + 7
       << " with lines lw 1 lc rgb '#ff7f0e' title 'f_z estimated', data skip 1 using 1:(sqrt($" << c + 2 << "**2 + $"
       << c + 3 << "**2)) with lines lw 2 dt 2 lc rgb '#2ca02c' title '|f_xy| true', data skip 1 using 1:(sqrt($"
       << c + 5 << "**2 + $" << c + 6
       << "**2)) with lines lw 1 dt 2 lc rgb '#ff7f0e' title '|f_xy| estimated', data skip 1 using 1:" << c
       << " axes x1y2 with steps lw 1 lc rgb '#888888' title 'contacts'\n";
  }
  gp << "unset multiplot\n";
  gp.close();
  return {run_dir, "limb_contact_plots.gp", {(fs::path(run_dir) / "plots" / "limb_contacts.png").string()}};
}

PlotScript WriteStiffnessPlots(const std::string& run_dir, const std::vector<StiffnessPlotPhase>& phases) {
  if (phases.empty()) return {};
  constexpr double kDeg = 180.0 / M_PI;
  fs::create_directories(fs::path(run_dir) / "plots");
  // joints in order of appearance, and each phase's block index in the points file
  std::vector<std::string> joints;
  for (const auto& p : phases)
    if (std::find(joints.begin(), joints.end(), p.joint) == joints.end()) joints.push_back(p.joint);
  {
    std::ofstream points(fs::path(run_dir) / "plots" / "stiffness_points.dat");
    points << "# per phase (blocks in phase order): deflection [deg], external joint torque [N m]\n";
    for (const auto& p : phases) {
      points << "# " << p.joint << " " << p.start << "-" << p.end << " s\n";
      for (size_t k = 0; k < p.deflection.size(); ++k)
        points << p.deflection[k] * kDeg << " " << p.external_torque[k] << "\n";
      points << (p.deflection.empty() ? "NaN NaN\n" : "") << "\n\n";
    }
    std::ofstream fits(fs::path(run_dir) / "plots" / "stiffness_fits.dat");
    fits << "# per joint (blocks in joint order): desired, measured stiffness, 95 % half interval [N m/rad]\n";
    for (const std::string& j : joints) {
      fits << "# " << j << "\n";
      for (const auto& p : phases)
        if (p.joint == j && p.fitted)
          fits << p.desired_stiffness << " " << p.slope << " " << p.slope_half_interval << "\n";
      fits << "NaN NaN NaN\n\n\n";
    }
  }
  std::ofstream gp(fs::path(run_dir) / "stiffness_plots.gp");
  gp << "# gnuplot script written by icub_forcesim_run; run from the run folder: gnuplot stiffness_plots.gp\n"
     << "set terminal pngcairo size 1400,1000 font ',10' noenhanced\nset grid\nset key top left font ',8'\n";
  const char* colours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b"};
  const int rows = (static_cast<int>(joints.size()) + 1) / 2;
  gp << "set output 'plots/stiffness_fit.png'\nset multiplot layout " << rows << ",2 title "
     << Quoted(
            "Impedance: external joint torque against deflection per phase: points, fit (solid), desired K_d (dashed)")
     << "\nset xlabel 'deflection q - q_d [deg]'\nset ylabel 'external joint torque [N m]'\n";
  for (const std::string& j : joints) {
    gp << "set title " << Quoted(j) << "\nplot ";
    bool first = true;
    int colour = 0;
    for (size_t b = 0; b < phases.size(); ++b) {
      const auto& p = phases[b];
      if (p.joint != j) continue;
      const std::string c = colours[colour++ % 6];
      std::ostringstream label;
      label << std::fixed << std::setprecision(1) << "K_d " << p.desired_stiffness << " N m/rad (" << p.start << "-"
            << p.end << " s)";
      gp << (first ? "" : ", ") << "'plots/stiffness_points.dat' index " << b
         << " using 1:2 with points pt 7 ps 0.4 lc rgb '" << c << "' title " << Quoted(label.str());
      if (p.fitted) {
        std::ostringstream fit;
        fit << std::setprecision(4) << "fit " << p.slope << " +- " << p.slope_half_interval << " N m/rad";
        gp << ", " << p.slope / kDeg << " * x + " << p.intercept << " with lines lw 2 lc rgb '" << c << "' title "
           << Quoted(fit.str());
      }
      gp << ", " << p.desired_stiffness / kDeg << " * x with lines lw 1 dt 2 lc rgb '" << c << "' notitle";
      first = false;
    }
    gp << "\n";
  }
  gp << "unset multiplot\n";
  gp << "set output 'plots/stiffness_measured.png'\nset title "
     << Quoted("Impedance: measured against desired stiffness, 95 % intervals (the line: measured = desired)")
     << "\nset xlabel 'desired stiffness K_d [N m/rad]'\nset ylabel 'measured stiffness [N m/rad]'\nset key top "
        "left\nplot ";
  for (size_t k = 0; k < joints.size(); ++k)
    gp << (k ? ", " : "") << "'plots/stiffness_fits.dat' index " << k
       << " using 1:2:3 with yerrorlines lw 1.5 pt 7 lc rgb '" << colours[k % 6] << "' title " << Quoted(joints[k]);
  gp << ", x with lines lw 1 dt 2 lc rgb 'black' title 'desired'\n";
  gp.close();
  return {run_dir,
          "stiffness_plots.gp",
          {(fs::path(run_dir) / "plots" / "stiffness_fit.png").string(),
           (fs::path(run_dir) / "plots" / "stiffness_measured.png").string()}};
}

}  // namespace forcesim::scenarios::plots