// Small file helpers for tests.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace forcesim::test_support {

// The whole file as text ("" when it cannot be read).
inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A folder of this test alone, ending in '/': ctest runs tests in parallel processes, so
// fixed names under ::testing::TempDir() would race.
inline std::string TestTempDir() {
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const ::testing::TestSuite* suite = ::testing::UnitTest::GetInstance()->current_test_suite();
  std::string name =
      test ? std::string(test->test_suite_name()) + "." + test->name() : std::string(suite ? suite->name() : "suite");
  for (char& c : name)
    if (c == '/') c = '_';
  const std::string dir = ::testing::TempDir() + "forcesim_" + std::to_string(getpid()) + "_" + name + "/";
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace forcesim::test_support
