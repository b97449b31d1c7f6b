// Running gnuplot on the scripts a run writes. A run's figures are drawn by gnuplot processes
// started as soon as their script and data are written (posix_spawn, no shell), so that they draw
// on the second core while the CSV writers finish; the runner waits for all of them before it
// prints the summary. Offline mode and a caller without jobs draw synchronously (DrawPlots).
#pragma once

#include <sys/types.h>

#include <functional>
#include <string>
#include <vector>

namespace forcesim::scenarios::observer {
struct RunSummary;
}  // namespace forcesim::scenarios::observer

namespace forcesim::scenarios::plots {

// A written gnuplot script: `gnuplot <script>` run in `run_dir` draws `pngs`; gnuplot's messages
// go to the script's name with ".log" for ".gp".
struct PlotScript {
  std::string run_dir;
  std::string script;  // file name in run_dir, e.g. "plots.gp"
  std::vector<std::string> pngs;
};

// Runs the script and waits; throws std::runtime_error naming the script, gnuplot's exit status
// and its log (or, when gnuplot cannot be started, the hint to install Debian's gnuplot-nox).
void DrawPlots(const PlotScript& plot);

class GnuplotJobs {
 public:
  GnuplotJobs() = default;
  ~GnuplotJobs();  // waits for the jobs still running (their results are dropped)
  GnuplotJobs(const GnuplotJobs&) = delete;
  GnuplotJobs& operator=(const GnuplotJobs&) = delete;

  // Starts gnuplot on the script. `label`: the summary's name of the figures, padded to the
  // summary's column ("plots           "); `done_line`: a footer line for when they are drawn
  // (empty: none). A process that cannot be started is reported by Finish(), like a failed one.
  void Start(PlotScript plot, std::string label, std::string done_line = "");  // nothing for an empty script
  // Waits for every job, in start order: a drawn one adds its PNGs to summary.files and its
  // done_line to the footer; a failed one adds "<label>not drawn: <why>".
  void Finish(observer::RunSummary& summary);
  size_t running() const { return jobs_.size(); }  // started and not yet finished (or failed to start)

 private:
  struct Job {
    PlotScript plot;
    std::string label, done_line;
    pid_t pid = -1;
    std::string start_error;  // set when posix_spawn failed
  };
  std::vector<Job> jobs_;
};

// Writes a figure's script (and its data) with `write_script`, then with jobs starts it on them;
// without, draws it now and reports it to the summary as Finish() would. A script that cannot be
// written (std::runtime_error) is reported like one that fails to draw: "<label>not drawn: <why>".
// A script with no figure (empty `script`) does nothing.
void WriteAndDraw(GnuplotJobs* jobs, const std::string& label, observer::RunSummary& summary,
                  const std::function<PlotScript()>& write_script, const std::string& done_line = "");

}  // namespace forcesim::scenarios::plots