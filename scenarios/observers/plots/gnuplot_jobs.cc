#include "scenarios/observers/plots/gnuplot_jobs.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "scenarios/observers/run_observer.h"

extern char** environ;

namespace forcesim::scenarios::plots {
namespace {

std::string LogName(const std::string& script) {
  const bool gp = script.size() > 3 && script.compare(script.size() - 3, 3, ".gp") == 0;
  return (gp ? script.substr(0, script.size() - 3) : script) + ".log";
}

std::string Where(const PlotScript& plot) { return plot.run_dir + "/" + plot.script; }

// Starts `gnuplot <script>` in run_dir with stdin and stdout on /dev/null and stderr in the log.
// Returns the error text, empty when started.
std::string Spawn(const PlotScript& plot, pid_t* pid) {
  // posix_spawn reports a failed chdir with the same errno as a missing program
  std::error_code error;
  if (!std::filesystem::is_directory(plot.run_dir, error)) return "the run folder does not exist";
  const std::string log = LogName(plot.script);
  posix_spawn_file_actions_t actions;
  if (posix_spawn_file_actions_init(&actions) != 0) return "cannot start gnuplot (out of memory)";
  // (addchdir_np: glibc 2.29 and later; Debian 12 has 2.36) before the relative open of the log
  int rc = posix_spawn_file_actions_addchdir_np(&actions, plot.run_dir.c_str());
  if (rc == 0) rc = posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  if (rc == 0) rc = posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  if (rc == 0) rc = posix_spawn_file_actions_addopen(&actions, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::string program = "gnuplot", script = plot.script;
  char* argv[] = {program.data(), script.data(), nullptr};
  if (rc == 0) rc = posix_spawnp(pid, "gnuplot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc == 0) return "";
  if (rc == ENOENT) return "gnuplot not found on the PATH; install Debian's gnuplot-nox";
  return std::string("cannot start gnuplot: ") + std::strerror(rc);
}

// Waits for the process; returns the error text, empty when gnuplot exited with status 0.
std::string Wait(const PlotScript& plot, pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return std::string("waiting for gnuplot: ") + std::strerror(errno);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  const std::string how = WIFEXITED(status)     ? "exit status " + std::to_string(WEXITSTATUS(status))
                          : WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status))
                                                : "wait status " + std::to_string(status);
  return "gnuplot failed (" + how + ", see " + plot.run_dir + "/" + LogName(plot.script) + ")";
}

}  // namespace

void DrawPlots(const PlotScript& plot) {
  if (plot.script.empty()) return;
  pid_t pid = -1;
  std::string error = Spawn(plot, &pid);
  if (error.empty()) error = Wait(plot, pid);
  if (!error.empty()) throw std::runtime_error(Where(plot) + ": " + error);
}

GnuplotJobs::~GnuplotJobs() {
  for (const Job& job : jobs_)
    if (job.pid > 0) Wait(job.plot, job.pid);
}

void GnuplotJobs::Start(PlotScript plot, std::string label, std::string done_line) {
  if (plot.script.empty()) return;
  Job job{std::move(plot), std::move(label), std::move(done_line), -1, ""};
  job.start_error = Spawn(job.plot, &job.pid);
  if (!job.start_error.empty()) job.pid = -1;
  jobs_.push_back(std::move(job));
}

void GnuplotJobs::Finish(observer::RunSummary& summary) {
  for (Job& job : jobs_) {  // a job waited for here has pid -1: the destructor waits for the rest
    std::string error = job.start_error;
    if (job.pid > 0) error = Wait(job.plot, job.pid);
    job.pid = -1;
    if (!error.empty()) {
      summary.footer_lines += job.label + "not drawn: " + Where(job.plot) + ": " + error + "\n";
      continue;
    }
    summary.files.insert(summary.files.end(), job.plot.pngs.begin(), job.plot.pngs.end());
    summary.footer_lines += job.done_line;
  }
  jobs_.clear();
}

void WriteAndDraw(GnuplotJobs* jobs, const std::string& label, observer::RunSummary& summary,
                  const std::function<PlotScript()>& write_script, const std::string& done_line) {
  PlotScript plot;
  try {
    plot = write_script();
  } catch (const std::runtime_error& e) {
    summary.footer_lines += label + "not drawn: " + e.what() + "\n";
    return;
  }
  if (jobs) {
    jobs->Start(std::move(plot), label, done_line);
    return;
  }
  GnuplotJobs now;
  now.Start(std::move(plot), label, done_line);
  now.Finish(summary);
}

}  // namespace forcesim::scenarios::plots