// Small file helpers for tests.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace forcesim::test_support {

// The whole file as text ("" when it cannot be read).
inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Removes the folders TestTempDir() made when their test (or, for a suite's folder, the suite)
// ends without a failure; a failed test's folder stays for a look. Registered with gtest's
// listeners on the first TestTempDir() of the process.
class TempDirCleaner : public ::testing::EmptyTestEventListener {
 public:
  static TempDirCleaner& Registered() {
    static TempDirCleaner* cleaner = [] {
      auto* made = new TempDirCleaner;
      ::testing::UnitTest::GetInstance()->listeners().Append(made);  // gtest owns it
      return made;
    }();
    return *cleaner;
  }
  void Add(const std::string& dir, bool of_suite) { (of_suite ? suite_dirs_ : test_dirs_).push_back(dir); }
  void OnTestEnd(const ::testing::TestInfo& info) override { Remove(test_dirs_, info.result()->Failed()); }
  void OnTestSuiteEnd(const ::testing::TestSuite& suite) override { Remove(suite_dirs_, suite.Failed()); }

 private:
  static void Remove(std::vector<std::string>& dirs, bool failed) {
    std::error_code ignored;
    if (!failed)
      for (const std::string& dir : dirs) std::filesystem::remove_all(dir, ignored);
    dirs.clear();
  }
  std::vector<std::string> test_dirs_, suite_dirs_;
};

// A folder of this test alone, ending in '/': ctest runs tests in parallel processes, so
// fixed names under ::testing::TempDir() would race. Removed when the test passes (above).
inline std::string TestTempDir() {
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const ::testing::TestSuite* suite = ::testing::UnitTest::GetInstance()->current_test_suite();
  std::string name =
      test ? std::string(test->test_suite_name()) + "." + test->name() : std::string(suite ? suite->name() : "suite");
  for (char& c : name)
    if (c == '/') c = '_';
  const std::string dir = ::testing::TempDir() + "forcesim_" + std::to_string(getpid()) + "_" + name + "/";
  std::filesystem::create_directories(dir);
  TempDirCleaner::Registered().Add(dir, test == nullptr);
  return dir;
}

}  // namespace forcesim::test_support
