// The command line of icub_forcesim_run, one subcommand per job:
//   run [scenario.yaml]   simulate a scenario (the built-in default without a file) and record it
//   offline <log>         the estimator alone on a recorded sensor log (sensors.csv or yarpdatadumper)
//   sweep <sweep.yaml>    print one `run` command per point of a sweep's grid
//   collect <sweep.yaml>  gather a sweep's runs into sweep.csv and its plots
//   schema [--markdown]   the scenario files' JSON Schema (for an editor's YAML support), or their reference
// The one-flag forms of earlier versions (`icub_forcesim_run scenario.yaml`, `--offline <log>`,
// `--sweep <file>`, `--collect <file>`) are read as the subcommands they stand for.
//
// Exit statuses: 0 done; 1 an error without a more specific status; 2 a bad input file or value
// (InputError: the file, the field and what was expected); 3 the simulation diverged
// (sim::SimError); 4 a collected sweep has points without results; 130 stopped by SIGINT or
// SIGTERM (the outputs complete to the last tick or row); CLI11's own statuses (100-114) for
// options it rejects.
#pragma once

#include <atomic>
#include <string>
#include <vector>

namespace forcesim::scenarios::app {

// Arguments (without the program name) in the subcommand form: the earlier one-flag forms
// rewritten, no subcommand read as `run`.
std::vector<std::string> SubcommandArguments(const std::vector<std::string>& arguments);

// Parses the command line and runs its job; returns the exit status. `stop` is set from outside
// (a signal handler) to end a run or an offline estimation after its current tick or row.
int RunCommandLine(int argc, char** argv, const std::atomic<bool>& stop);

}  // namespace forcesim::scenarios::app