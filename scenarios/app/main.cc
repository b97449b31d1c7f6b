// icub_forcesim_run: runs a scenario headless and writes its streams, summary, plots and video;
// estimates offline from a recorded log; expands and collects sweeps (command_line.h).
#include <atomic>
#include <csignal>

#include "scenarios/app/command_line.h"

namespace {

// Ctrl-C or a scheduler's SIGTERM: the run ends after the current tick, its files complete and its
// summary saying so.
std::atomic<bool> stop_requested{false};
extern "C" void RequestStop(int) { stop_requested = true; }

}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGINT, RequestStop);  // from the start: a signal while loading stops before the first tick
  std::signal(SIGTERM, RequestStop);
  return forcesim::scenarios::app::RunCommandLine(argc, argv, stop_requested);
}
