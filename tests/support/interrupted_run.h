// The program run for 60 s of the default scenario and stopped by SIGINT after `seconds`, as a
// user's Ctrl-C: its exit status must be 130 and its summary must name the ticks it completed.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include "tests/support/files.h"

namespace forcesim::test_support {

struct InterruptedRun {
  std::string dir;  // <out>/left_arm_push
  long ticks = -1;  // completed ticks the summary names
};

// extra_args: further command-line options (e.g. "--set output.format=mat"). The signal comes
// `seconds` after the run's output folder appears (its set-up done), so that a loaded machine's
// slow start does not leave it no tick to stop after.
inline InterruptedRun InterruptRun(const std::string& out, int seconds, const std::string& extra_args = "") {
  const std::string script = out + ".sh";
  std::ofstream(script) << "\"" << FORCESIM_BINARY_DIR << "/scenarios/icub_forcesim_run\" --set duration=60 "
                        << extra_args << " --no-video --no-plots -q -o '" << out << "' > '" << out
                        << ".log' 2>&1 &\npid=$!\nfor i in $(seq 600); do [ -d '" << out
                        << "/left_arm_push' ] && break; sleep 0.1; done\nsleep " << seconds
                        << "\nkill -INT $pid\nwait $pid\n";
  const std::string command = "bash '" + script + "'";
  InterruptedRun run;
  const int status = std::system(command.c_str());
  EXPECT_TRUE(WIFEXITED(status)) << command;
  EXPECT_EQ(WEXITSTATUS(status), 130) << ReadFile(out + ".log");
  run.dir = out + "/left_arm_push";
  const std::string summary = ReadFile(run.dir + "/summary.txt");
  const size_t at = summary.find("STOPPED         stopped by a signal at t = ");
  EXPECT_NE(at, std::string::npos) << summary;
  if (at != std::string::npos) run.ticks = std::stol(summary.substr(summary.find('(', at) + 1));
  return run;
}

}  // namespace forcesim::test_support
