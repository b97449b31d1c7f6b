// run.mat against the CSV files of the same run (output.format: both), read back with matio, the
// MAT-file library MATLAB's users reach for from C: every stream, every column, every sample, bit
// for bit; and a run stopped by an error leaves a run.mat that opens, up to the last tick.
#include <gtest/gtest.h>
#include <matio.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "models/robot_config/data_files.h"
#include "scenarios/app/runner.h"
#include "scenarios/config/scenario.h"
#include "scenarios/observers/recording/csv_reader.h"
#include "scenarios/observers/recording/mat_channels.h"
#include "tests/support/files.h"
#include "tests/support/interrupted_run.h"

namespace forcesim::scenarios::recording {
namespace {

namespace fs = std::filesystem;

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

Csv ReadCsv(const std::string& path) {
  Csv csv;
  ReadCsvRows(path, [&](const std::vector<std::string>& f, long line) {
    (line == 1 ? csv.header : csv.rows.emplace_back()) = f;
  });
  return csv;
}

bool IsNumber(const std::string& text) {
  char* end = nullptr;
  std::strtod(text.c_str(), &end);
  return !text.empty() && *end == '\0';
}

// A MAT-file opened with matio, its root struct read whole.
class MatRun {
 public:
  explicit MatRun(const std::string& path) : mat_(Mat_Open(path.c_str(), MAT_ACC_RDONLY)) {
    if (mat_) root_ = Mat_VarRead(mat_, "robot_logger_device");
  }
  ~MatRun() {
    if (root_) Mat_VarFree(root_);
    if (mat_) Mat_Close(mat_);
  }
  bool ok() const { return mat_ && root_; }
  mat_t* mat() const { return mat_; }
  // a field by its dotted path below the root (nullptr if absent)
  matvar_t* Field(const std::vector<std::string>& path) const {
    matvar_t* v = root_;
    for (const std::string& p : path) {
      if (!v || v->class_type != MAT_C_STRUCT) return nullptr;
      v = Mat_VarGetStructFieldByName(v, p.c_str(), 0);
    }
    return v;
  }

 private:
  mat_t* mat_;
  matvar_t* root_ = nullptr;
};

std::string Text(const matvar_t* v) {
  std::string s;
  if (!v || v->class_type != MAT_C_CHAR) return "<not char>";
  const size_t n = v->dims[0] * v->dims[1];
  for (size_t i = 0; i < n; ++i)
    s += v->data_size == 2 ? static_cast<char>(static_cast<const uint16_t*>(v->data)[i])
                           : static_cast<const char*>(v->data)[i];
  return s;
}

std::vector<std::string> Texts(matvar_t* cell) {
  std::vector<std::string> texts;
  if (!cell || cell->class_type != MAT_C_CELL) return {"<not a cell>"};
  const size_t n = cell->dims[0] * cell->dims[1];
  for (size_t i = 0; i < n; ++i) texts.push_back(Text(Mat_VarGetCell(cell, static_cast<int>(i))));
  return texts;
}

// The doubles of a numeric field, MATLAB's column-major order (elements fastest).
std::vector<double> Numbers(const matvar_t* v, size_t* rows = nullptr, size_t* columns = nullptr) {
  if (!v || v->class_type != MAT_C_DOUBLE || v->rank != 2) return {};
  if (rows) *rows = v->dims[0];
  if (columns) *columns = v->dims[1];
  const double* d = static_cast<const double*>(v->data);
  return std::vector<double>(d, d + v->dims[0] * v->dims[1]);
}

bool SameBits(double mat, const std::string& csv) {
  const double parsed = std::strtod(csv.c_str(), nullptr);
  if (std::isnan(parsed) || std::isnan(mat)) return std::isnan(parsed) && std::isnan(mat);
  return std::memcmp(&mat, &parsed, sizeof mat) == 0;
}

std::vector<std::string> Under(std::vector<std::string> path, const std::string& field) {
  path.push_back(field);
  return path;
}

std::string Joined(const std::vector<std::string>& path) {
  std::string s;
  for (const std::string& p : path) s += (s.empty() ? "" : "::") + p;
  return s;
}

// Every channel of the table `stem` against its CSV file; adds the numbers compared to `compared`.
void CompareTable(const MatRun& run, const std::string& dir, const std::string& stem, long& compared) {
  const Csv csv = ReadCsv(dir + "/" + stem + ".csv");
  std::vector<bool> labels(csv.header.size(), false);
  if (!csv.rows.empty())
    for (size_t c = 0; c < labels.size(); ++c) labels[c] = !IsNumber(csv.rows[0][c]);
  const bool lab = stem == "sensors";
  const std::vector<MatChannel> channels =
      lab ? PlanSensorChannels(csv.header, labels) : PlanChannels(csv.header, labels);
  int covered = 1;  // time
  for (const MatChannel& c : channels) {
    std::vector<std::string> path = lab ? std::vector<std::string>{} : std::vector<std::string>{stem};
    for (const std::string& p : c.path) path.push_back(MatFieldName(p));
    const std::string where = stem + ": " + Joined(c.path);
    matvar_t* data = run.Field(Under(path, "data"));
    matvar_t* time = run.Field(Under(path, "timestamps"));
    size_t rows = 0, samples = 0, time_samples = 0;
    const std::vector<double> values = Numbers(data, &rows, &samples), t = Numbers(time, nullptr, &time_samples);
    EXPECT_EQ(Text(run.Field(Under(path, "name"))), Joined(c.path)) << where;
    if (csv.rows.empty()) {  // an empty stream: its channels, without samples
      EXPECT_TRUE(data) << where;
      covered += c.count;
      continue;
    }
    ASSERT_EQ(rows, static_cast<size_t>(c.count)) << where;
    ASSERT_EQ(samples, csv.rows.size()) << where;
    ASSERT_EQ(time_samples, csv.rows.size()) << where;
    EXPECT_EQ(Texts(run.Field(Under(path, "elements_names"))), c.elements) << where;
    std::vector<std::string> names;
    if (c.labels) names = Texts(run.Field(Under(path, "labels")));
    for (size_t s = 0; s < samples; ++s) {
      ASSERT_TRUE(SameBits(t[s], csv.rows[s][0])) << where << " time, sample " << s;
      for (int e = 0; e < c.count; ++e) {
        const std::string& field = csv.rows[s][c.first_column + e];
        const double v = values[s * c.count + e];
        if (c.labels) {
          ASSERT_GE(v, 1) << where;
          ASSERT_LE(v, names.size()) << where;
          ASSERT_EQ(names[static_cast<size_t>(v) - 1], field) << where << ", sample " << s;
        } else {
          ASSERT_TRUE(SameBits(v, field))
              << where << ", element " << e << ", sample " << s << ": " << v << " vs " << field;
        }
        ++compared;
      }
    }
    covered += c.count;
  }
  EXPECT_EQ(covered, static_cast<int>(csv.header.size())) << stem << ": every column in one channel";
}

TEST(RunLog, RunMatHoldsEveryStreamOfTheCsvFilesBitForBit) {
  config::Scenario s = config::LoadScenarioFile(robot::ShippedScenariosDirectory() + "/stand_push.yaml",
                                                {{"duration", "1.2"}, {"output.format", "both"}});
  s.output.video.enabled = false;
  app::RunOptions options;
  options.output_root = test_support::TestTempDir();
  options.plots = false;
  app::RunScenario(s, options);
  const std::string dir = options.output_root + "/" + s.name;
  MatRun run(dir + "/run.mat");
  ASSERT_TRUE(run.ok()) << "matio cannot read " << dir << "/run.mat";
  EXPECT_EQ(Mat_GetVersion(run.mat()), MAT_FT_MAT73);
  EXPECT_EQ(Text(run.Field({"yarp_robot_name"})), s.robot.name);
  const std::vector<std::string> joints = Texts(run.Field({"description_list"}));
  ASSERT_EQ(joints.size(), 32u);
  EXPECT_EQ(joints, Texts(run.Field({"joints_state", "positions", "elements_names"})));
  EXPECT_NE(Text(run.Field({"description", "scenario"})).find("name: stand_push"), std::string::npos);
  EXPECT_EQ(Text(run.Field({"description", "sensors_yaml"})), test_support::ReadFile(dir + "/sensors.yaml"));

  long numbers = 0;
  int tables = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string file = entry.path().filename();
    if (entry.path().extension() != ".csv" || file == "metrics.csv") continue;
    CompareTable(run, dir, entry.path().stem(), numbers);
    ++tables;
  }
  EXPECT_EQ(tables, 12);  // sensors, skin, truth (5), estimates (3), grading, controllers
  EXPECT_GT(numbers, 1'500'000);
  // spot checks by name, as a user finds them: the left elbow's encoder and the left arm's torque z
  const Csv sensors = ReadCsv(dir + "/sensors.csv");
  size_t elbow = 0, mu_z = 0;
  for (size_t c = 0; c < sensors.header.size(); ++c) {
    if (ColumnQuantity(sensors.header[c]) == "q.l_elbow") elbow = c;
    if (ColumnQuantity(sensors.header[c]) == "ft.l_arm_ft.torque.z") mu_z = c;
  }
  size_t n = 0, count = 0;
  const auto q = Numbers(run.Field({"joints_state", "positions", "data"}), &n, &count);
  const auto names = Texts(run.Field({"joints_state", "positions", "elements_names"}));
  const size_t k = std::find(names.begin(), names.end(), "l_elbow") - names.begin();
  ASSERT_LT(k, names.size());
  EXPECT_TRUE(SameBits(q[700 * n + k], sensors.rows[700][elbow]));
  const auto ft = Numbers(run.Field({"FTs", "l_arm_ft", "data"}), &n, &count);
  EXPECT_EQ(Texts(run.Field({"FTs", "l_arm_ft", "elements_names"}))[5], "mu_z");
  EXPECT_TRUE(SameBits(ft[700 * 6 + 5], sensors.rows[700][mu_z]));
}

TEST(RunLog, MatAloneWritesNoCsvStreams) {
  config::Scenario s =
      config::DefaultScenario({{"duration", "0.05"}, {"output.format", "mat"}, {"output.mat_deflate", "1"}});
  s.output.video.enabled = false;
  app::RunOptions options;
  options.output_root = test_support::TestTempDir();
  options.plots = false;
  const observer::RunSummary summary = app::RunScenario(s, options);
  const std::string dir = options.output_root + "/" + s.name;
  for (const char* stream : {"sensors", "truth", "estimates", "controllers", "truth_motors"})
    EXPECT_FALSE(fs::exists(dir + "/" + stream + ".csv")) << stream;
  EXPECT_TRUE(fs::exists(dir + "/sensors.yaml"));
  MatRun run(dir + "/run.mat");
  ASSERT_TRUE(run.ok());
  size_t rows = 0, samples = 0;
  Numbers(run.Field({"truth", "q", "data"}), &rows, &samples);
  EXPECT_EQ(rows, 32u);
  EXPECT_EQ(samples, 50u);
  EXPECT_EQ(std::count_if(summary.files.begin(), summary.files.end(),
                          [&](const std::string& f) {
                            std::error_code ec;
                            return fs::equivalent(f, dir + "/run.mat", ec);
                          }),
            1);
}

TEST(RunLog, ARunStoppedByAnErrorLeavesARunMatUpToItsLastTick) {
  config::Scenario s =
      config::DefaultScenario({{"duration", "0.5"},
                               {"output.format", "mat"},
                               {"pushes", "[{link: l_hand, force: [0, 0, 1e12], start: 0.1, duration: 1}]"}});
  s.output.video.enabled = false;
  app::RunOptions options;
  options.output_root = test_support::TestTempDir();
  options.plots = false;
  EXPECT_THROW(app::RunScenario(s, options), sim::SimError);
  MatRun run(options.output_root + "/" + s.name + "/run.mat");
  ASSERT_TRUE(run.ok());
  size_t rows = 0, samples = 0;
  const auto t = Numbers(run.Field({"truth", "timestamps"}), &rows, &samples);
  ASSERT_EQ(samples, 100u);  // the tick at 0.1 s diverged: every tick before it
  EXPECT_NEAR(t.back(), 0.099, 1e-9);
  Numbers(run.Field({"estimates", "tau_hat", "data"}), &rows, &samples);
  EXPECT_EQ(samples, 100u);
}

// Through the program: SIGINT after 2 s of a 60 s run with run.mat alone; the file opens and holds
// every tick the summary names.
TEST(RunLog, ASignalLeavesARunMatUpToTheTickTheSummaryNames) {
  const test_support::InterruptedRun stopped =
      test_support::InterruptRun(test_support::TestTempDir() + "signal", 2, "--set output.format=mat");
  const std::string& dir = stopped.dir;
  const long ticks = stopped.ticks;
  ASSERT_GT(ticks, 0);
  MatRun run(dir + "/run.mat");
  ASSERT_TRUE(run.ok());
  for (const char* stream : {"truth", "truth_joint_wrenches", "estimates", "controllers"}) {
    size_t rows = 0, samples = 0;
    const auto t = Numbers(run.Field({stream, "timestamps"}), &rows, &samples);
    ASSERT_EQ(samples, static_cast<size_t>(ticks)) << stream;
    EXPECT_NEAR(t.back(), (ticks - 1) * 1e-3, 1e-9) << stream;
  }
}

TEST(RunLog, ABadFormatIsNamed) {
  try {
    config::DefaultScenario({{"output.format", "hdf5"}});
    FAIL() << "no error";
  } catch (const robot::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("output.format"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("expected csv"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace forcesim::scenarios::recording
