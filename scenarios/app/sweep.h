// A sweep: one scenario run over a grid of field values (stiffness x push, noise seed, model
// error...). The sweep file names the scenario, the grid and where the runs go; expanding it gives
// one independent runner command per grid point (each its own process and output folder, so GNU
// parallel or a Slurm array can fan them out), and collecting reads each run's metrics.csv into
// one sweep.csv and draws the sweep's plot.
//
//   name: stiffness_sweep                 # runs are <name>_000, <name>_001, ...
//   scenario: ../impedance_right_arm.yaml # relative to the sweep file
//   output: runs/stiffness_sweep          # relative to the working folder
//   set:                                  # the same for every point
//     duration: 10.5
//     "controllers[0].schedule": []
//   grid:                                 # the Cartesian product, the first field slowest
//     - {field: "controllers[0].gains.stiffness", values: [5.73, 17.2, 34.4]}
//     - {field: noise, values: [{preset: icub_2010, seed: 1}, {preset: icub_2010, seed: 2}]}
//   flags: [--no-video]                   # extra runner options
//   plot: {x: "controllers[0].gains.stiffness", y: [stiffness.r_elbow.phase0.fit]}
//   map: {x: "decoupling.back_emf_compensation", y: "controllers[0].gains.damping", z: control.r_elbow.q_rms_deg}
//   plot: {x: "faults[0].magnitude", y: [faults.1.torque_rms_during], by: "faults[0].kind", log: [x, y]}
// (plot: metrics against one grid field, with `by` one curve per value of another and one panel
// per metric, `log` the axes on a log scale; map: one metric coloured over two grid fields.)
// A grid field can also take `per_link: [v1, v2]` (optionally `links: [...]`): the values
// {link: v1}, {link: v2} for every link with mass of the scenario's estimator URDF, for the model
// errors estimator.mass_scale, com_shift and inertia_scale.
// (Fields with brackets are quoted: YAML's flow style reserves them.)
#pragma once

#include <string>
#include <vector>

#include "scenarios/config/scenario.h"

namespace forcesim::scenarios::app {

struct Sweep {
  std::string source;  // the sweep file
  std::string name;
  std::string scenario;                         // resolved path
  std::string output;                           // folder that receives the runs
  std::vector<config::ScenarioOverride> fixed;  // `set` (output.format: mat first unless it names one)
  struct Parameter {
    std::string field;
    std::vector<std::string> values;  // YAML text of each value
  };
  std::vector<Parameter> grid;
  std::vector<std::string> flags;
  std::string plot_x;               // a grid field, or empty: no plot
  std::vector<std::string> plot_y;  // metrics
  std::string plot_by;              // a grid field: one curve per value, one panel per metric; or empty
  bool plot_log_x = false, plot_log_y = false;
  std::string map_x, map_y, map_z;  // two grid fields and a metric, or empty: no map
};

struct SweepPoint {
  std::string name;                                 // <sweep name>_<index, 3 digits>
  std::vector<std::string> values;                  // one per grid parameter
  std::vector<config::ScenarioOverride> overrides;  // fixed, then the grid's, then name
};

// Reads and checks a sweep file. With check_points every grid point's scenario is loaded once, so
// that a bad field or value stops here with the scenario's own message (expanding needs it;
// collecting runs that already ran does not). Throws InputError naming the file.
Sweep LoadSweepFile(const std::string& path, bool check_points = true);
std::vector<SweepPoint> ExpandSweep(const Sweep& sweep);
// Whether the point's <output>/<name>/metrics.csv says the run completed (run.completed 1): done,
// so that a resumed sweep (after a time limit, a crash or a signal) skips it.
bool SweepPointCompleted(const Sweep& sweep, const SweepPoint& point);
// One shell command per point: `program run scenario --set 'field=value'... -o output -q flags`;
// with skip_completed, none for the points already completed (their count in *skipped).
std::vector<std::string> SweepCommands(const Sweep& sweep, const std::string& program, bool skip_completed = false,
                                       int* skipped = nullptr);

struct SweepCollection {
  std::string csv;                   // <output>/sweep.csv
  std::string plot;                  // <output>/sweep.png, or empty
  std::string map;                   // <output>/sweep_map.png, or empty
  std::vector<std::string> missing;  // points without a metrics.csv (not run, or killed)
  std::vector<std::string> failed;   // points whose metrics.csv says the run did not complete
};
// Writes <output>/sweep.csv: one row per point (name, the grid values, every metric any run
// wrote; empty where a run lacks it) and, with a plot, <output>/sweep.png (gnuplot).
SweepCollection CollectSweep(const Sweep& sweep);

}  // namespace forcesim::scenarios::app