// The program's command line as a user meets it: options that cannot go together, values an
// option cannot take, and what a shortened run says of the parts of its scenario it cut off,
// each checked through the program's exit status and its own words.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>

#include "tests/support/files.h"

namespace forcesim {
namespace {

struct Result {
  int status = -1;     // exit status
  std::string output;  // standard output and error
};

// The program (default: the build tree's) with `arguments`, from the source folder; `environment`
// is put before the command (e.g. "ICUB_FORCESIM_DATA_DIR=/x").
Result RunProgram(const std::string& arguments, const std::string& program = "", const std::string& environment = "") {
  const std::string path =
      program.empty() ? std::string(FORCESIM_BINARY_DIR) + "/scenarios/icub_forcesim_run" : program;
  const std::string command =
      "cd '" + std::string(FORCESIM_SOURCE_DIR) + "' && " + environment + " '" + path + "' " + arguments + " 2>&1";
  Result r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  char buffer[4096];
  for (size_t n; (n = fread(buffer, 1, sizeof(buffer), pipe)) > 0;) r.output.append(buffer, n);
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

TEST(CommandLine, ADurationMustBeAPositiveFiniteNumber) {
  for (const char* value : {"nan", "inf", "-1", "0", "soon"}) {
    const Result r =
        RunProgram(std::string("--duration ") + value + " --no-video -q -o '" + test_support::TestTempDir() + "'");
    EXPECT_NE(r.status, 0) << value;
    EXPECT_NE(
        r.output.find(std::string("--duration: expected a positive, finite number of seconds, got '") + value + "'"),
        std::string::npos)
        << r.output;
  }
  const Result plus = RunProgram("--duration +0.01 --no-video -q -o '" + test_support::TestTempDir() + "'");
  EXPECT_EQ(plus.status, 0) << plus.output;
  EXPECT_NE(plus.output.find("simulated       0.010 s in 10 ticks"), std::string::npos) << plus.output;
}

// One job per call: a second job or a run's argument given to another job is named as unexpected,
// in the subcommand form and in the earlier one-flag form alike.
TEST(CommandLine, OneJobPerCall) {
  const std::string log = std::string(FORCESIM_SOURCE_DIR) + "/tests/fuzz/corpus/sensor_log/header_only.csv";
  const std::string sweep = "scenarios/sweeps/impedance_stiffness.yaml";
  const std::pair<std::string, std::string> cases[] = {
      {"--offline '" + log + "' scenarios/default.yaml", "scenarios/default.yaml"},
      {"offline '" + log + "' scenarios/default.yaml", "scenarios/default.yaml"},
      {"--offline '" + log + "' --set duration=1", "--set"},
      {"--sweep " + sweep + " --collect " + sweep, "--collect"},
      {"sweep " + sweep + " scenarios/default.yaml", "scenarios/default.yaml"},
      {"run scenarios/default.yaml scenarios/crawl.yaml", "scenarios/crawl.yaml"}};
  for (const auto& [arguments, unexpected] : cases) {
    const Result r = RunProgram(arguments);
    EXPECT_NE(r.status, 0) << arguments;
    const size_t at = r.output.find("not expected: ");
    ASSERT_NE(at, std::string::npos) << arguments << ": " << r.output;
    EXPECT_NE(r.output.find(unexpected, at), std::string::npos) << arguments << ": " << r.output;
  }
}

// Offline options that take a form of their own are refused with the option and the form expected
// (exit status 2): a link switch without its time, window contacts without a window.
TEST(CommandLine, OfflineOptionFormsAreChecked) {
  const std::string log = std::string(FORCESIM_SOURCE_DIR) + "/tests/fuzz/corpus/sensor_log/header_only.csv";
  const std::pair<std::string, std::string> cases[] = {
      {"--base-link-switch r_sole", "--base-link-switch: r_sole: expected T:LINK, e.g. 12.5:r_sole"},
      {"--base-link-switch 1.5:", "--base-link-switch: 1.5:: expected T:LINK"},
      {"--base-link-switch soon:r_sole", "--base-link-switch: soon:r_sole: expected T:LINK"},
      {"--window-contacts l_sole", "--window-contacts: expected only with --ft-offsets-window"}};
  for (const auto& [option, expected] : cases) {
    const Result r = RunProgram("offline '" + log + "' " + option + " -o '" + test_support::TestTempDir() + "'");
    EXPECT_EQ(r.status, 2) << option << ": " << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << option << ": " << r.output;
  }
}

// The subcommand form and the one-flag form of each job do the same.
TEST(CommandLine, SubcommandsAndTheEarlierFormsAgree) {
  const std::string sweep = "scenarios/sweeps/impedance_stiffness.yaml";
  const Result by_flag = RunProgram("--sweep " + sweep);
  const Result by_subcommand = RunProgram("sweep " + sweep);
  ASSERT_EQ(by_flag.status, 0) << by_flag.output;
  EXPECT_EQ(by_flag.output, by_subcommand.output);
  EXPECT_NE(by_subcommand.output.find("icub_forcesim_run' run '"), std::string::npos) << by_subcommand.output;
  const std::string out = test_support::TestTempDir() + "forms";
  const Result run = RunProgram("run --duration 0.01 --no-video --no-plots -q -o '" + out + "/a'");
  const Result bare = RunProgram("--duration 0.01 --no-video --no-plots -q -o '" + out + "/b'");
  ASSERT_EQ(run.status, 0) << run.output;
  ASSERT_EQ(bare.status, 0) << bare.output;
  EXPECT_EQ(test_support::ReadFile(out + "/a/left_arm_push/sensors.csv"),
            test_support::ReadFile(out + "/b/left_arm_push/sensors.csv"));
  const Result top = RunProgram("--help");
  EXPECT_EQ(top.status, 0);
  for (const char* subcommand : {"run", "offline", "sweep", "collect"})
    EXPECT_NE(top.output.find(std::string("\n  ") + subcommand + " "), std::string::npos) << subcommand;
}

TEST(CommandLine, TheSweepsCommandsWriteWhereOutputSays) {
  const std::string out = test_support::TestTempDir() + "sweep_runs";
  const Result r = RunProgram("--sweep scenarios/sweeps/impedance_stiffness.yaml -o '" + out + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("-o '" + out + "' -q"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("-o 'runs/"), std::string::npos) << r.output;
}

// The help's own example of --set works on the built-in scenario; a field set below a text says
// how to set the whole field instead.
TEST(CommandLine, TheHelpsExampleRunsAndSettingBelowATextExplains) {
  const Result help = RunProgram("run --help");
  ASSERT_EQ(help.status, 0);
  ASSERT_NE(help.output.find("--set 'noise={preset: realistic, seed: 3}'"), std::string::npos) << help.output;
  const Result run = RunProgram("--set 'noise={preset: realistic, seed: 3}' --duration 0.01 --no-video -q -o '" +
                                test_support::TestTempDir() + "'");
  EXPECT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("noise           realistic (seed 3)"), std::string::npos) << run.output;
  const Result below =
      RunProgram("--set noise.seed=3 --duration 0.01 --no-video -q -o '" + test_support::TestTempDir() + "'");
  EXPECT_EQ(below.status, 2) << below.output;
  EXPECT_NE(below.output.find("noise is 'ideal', not a map; expected no field 'seed' below it (set the whole field "
                              "instead, e.g. noise={..., seed: ...})"),
            std::string::npos)
      << below.output;
}

// The built-in scenario shortened to 0.05 s: its push at 2 s is not applied and nothing is
// graded, and the summary says both instead of printing zeros.
TEST(CommandLine, AShortenedRunSaysWhatItCutOff) {
  const std::string out = test_support::TestTempDir() + "short";
  const Result r = RunProgram("--duration 0.05 --no-video -q -o '" + out + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("pushes          1 (1 starting after the end of the run: not applied)"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("joint torque error [N m]   not graded"), std::string::npos) << r.output;
  const size_t limb = r.output.find("left arm mean");
  ASSERT_NE(limb, std::string::npos) << r.output;
  EXPECT_NE(r.output.substr(limb, r.output.find('\n', limb) - limb).find("not graded"), std::string::npos) << r.output;
  const std::string metrics = test_support::ReadFile(out + "/left_arm_push/metrics.csv");
  EXPECT_NE(metrics.find("run.completed,1"), std::string::npos) << metrics;
  EXPECT_EQ(metrics.find("estimator.joint_torque_rms"), std::string::npos) << metrics;  // not a perfect 0
  // a contact detector whose calibration window (1 s) the run does not reach: no threshold, no grade
  const Result table =
      RunProgram("scenarios/table_contact.yaml --duration 0.2 --no-video --no-plots -q -o '" + out + "'");
  ASSERT_EQ(table.status, 0) << table.output;
  EXPECT_NE(table.output.find("not calibrated: the run ended within the calibration time (1.000 s"), std::string::npos)
      << table.output;
  EXPECT_EQ(table.output.find("l_arm_ft               0.000"), std::string::npos) << table.output;
  EXPECT_EQ(test_support::ReadFile(out + "/table_contact/metrics.csv").find("contact.l_arm_ft.threshold"),
            std::string::npos);
}

// The program finds its models and scenarios beside itself (share/icub_forcesim/ in its folder
// or a parent), else through ICUB_FORCESIM_DATA_DIR, never through the source path: a copy with
// neither says where it looked; the variable, or an installation's layout, makes it run.
TEST(CommandLine, TheDataAreFoundBesideTheProgramOrThroughTheEnvironment) {
  namespace fs = std::filesystem;
  const fs::path dir = test_support::TestTempDir();
  const fs::path alone = dir / "alone" / "bin", installed = dir / "prefix" / "bin";
  fs::create_directories(alone);
  fs::create_directories(installed);
  fs::create_directories(dir / "prefix" / "share" / "icub_forcesim");
  const fs::path built = fs::path(FORCESIM_BINARY_DIR) / "scenarios" / "icub_forcesim_run";
  fs::copy_file(built, alone / "icub_forcesim_run");
  fs::copy_file(built, installed / "icub_forcesim_run");
  for (const char* data : {"models", "scenarios"})
    fs::create_directory_symlink(fs::path(FORCESIM_SOURCE_DIR) / data,
                                 dir / "prefix" / "share" / "icub_forcesim" / data);
  const std::string run = "run --duration 0.01 --no-video --no-plots -q -o '" + (dir / "out").string() + "'";

  const Result lost = RunProgram(run, (alone / "icub_forcesim_run").string(), "env -u ICUB_FORCESIM_DATA_DIR");
  EXPECT_EQ(lost.status, 1) << lost.output;
  EXPECT_NE(
      lost.output.find("no share/icub_forcesim/ in " + alone.string() + " or its parents; set ICUB_FORCESIM_DATA_DIR"),
      std::string::npos)
      << lost.output;
  const Result by_variable = RunProgram(run, (alone / "icub_forcesim_run").string(),
                                        "ICUB_FORCESIM_DATA_DIR='" + std::string(FORCESIM_SOURCE_DIR) + "'");
  EXPECT_EQ(by_variable.status, 0) << by_variable.output;
  const Result wrong_variable =
      RunProgram(run, (alone / "icub_forcesim_run").string(), "ICUB_FORCESIM_DATA_DIR=/nonexistent");
  EXPECT_EQ(wrong_variable.status, 1) << wrong_variable.output;
  EXPECT_NE(wrong_variable.output.find("ICUB_FORCESIM_DATA_DIR=/nonexistent: expected the folder that holds"),
            std::string::npos)
      << wrong_variable.output;
  const Result beside = RunProgram(run, (installed / "icub_forcesim_run").string(), "env -u ICUB_FORCESIM_DATA_DIR");
  EXPECT_EQ(beside.status, 0) << beside.output;
  EXPECT_EQ(test_support::ReadFile((dir / "out" / "left_arm_push" / "sensors.csv").string()).substr(0, 4), "time");
}

}  // namespace
}  // namespace forcesim
