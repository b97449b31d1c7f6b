// The CSV writer (rows formatted on a thread of its own) against libcsv reading its files back:
// every double to the bit, texts, rows across many blocks; and its errors.
#include "scenarios/observers/recording/csv_writer.h"

#include <gtest/gtest.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>

#include "scenarios/observers/recording/csv_reader.h"
#include "tests/support/files.h"

namespace forcesim::scenarios::recording {
namespace {

uint64_t Bits(double x) {
  uint64_t b;
  std::memcpy(&b, &x, sizeof(b));
  return b;
}

TEST(CsvWriter, RowsReadBackBitForBitAcrossBlocks) {
  const std::string path = test_support::TestTempDir() + "numbers.csv";
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uniform(-1e3, 1e3);
  const std::vector<double> special = {
      0.0, -0.0,    1e-310, -4.9e-324,     std::numeric_limits<double>::max(), std::numeric_limits<double>::min(),
      0.1, 1.0 / 3, 2.5e-7, -123456789.125};
  constexpr int kRows = 20000;  // 100000 fields: several of the writer's blocks
  std::vector<std::vector<double>> rows;
  {
    CsvWriter csv(path, {"time [s]", "label", "a", "b", "c"});
    for (int r = 0; r < kRows; ++r) {
      std::vector<double> row = {1e-3 * r, uniform(rng) * std::pow(10.0, static_cast<int>(rng() % 20) - 10),
                                 special[r % special.size()], uniform(rng)};
      csv.Add(row[0]).Add("link_" + std::to_string(r % 7)).Add(row[1]).Add(row[2]).Add(row[3]).EndRow();
      rows.push_back(row);
    }
    EXPECT_EQ(csv.rows(), static_cast<size_t>(kRows));
    csv.Close();
    csv.Close();  // a second call does nothing
  }
  long read = 0;
  ReadCsvRows(path, [&](const std::vector<std::string>& f, long line) {
    ASSERT_EQ(f.size(), 5u) << "line " << line;
    if (line == 1) {
      EXPECT_EQ(f[0], "time [s]");
      EXPECT_EQ(f[4], "c");
      return;
    }
    const auto& expected = rows[line - 2];
    EXPECT_EQ(f[1], "link_" + std::to_string((line - 2) % 7));
    for (int c : {0, 2, 3, 4}) {
      double value = 0;
      const auto result = std::from_chars(f[c].data(), f[c].data() + f[c].size(), value);
      ASSERT_TRUE(result.ec == std::errc() && result.ptr == f[c].data() + f[c].size()) << f[c];
      const double want = expected[c == 0 ? 0 : c - 1];
      EXPECT_EQ(Bits(value), Bits(want)) << "line " << line << " column " << c << ": " << f[c];
    }
    ++read;
  });
  EXPECT_EQ(read, kRows);
}

// Texts in the first and the last column (and an empty one), rows across blocks: the writer finds
// each text by its field's index and ends every row where the columns end.
TEST(CsvWriter, TextsAtTheEdgesOfRowsAcrossBlocks) {
  const std::string path = test_support::TestTempDir() + "texts.csv";
  constexpr int kRows = 9000;  // 27000 fields: two of the writer's blocks
  {
    CsvWriter csv(path, {"link", "x", "other"});
    for (int r = 0; r < kRows; ++r)
      csv.Add("l" + std::to_string(r)).Add(r * 0.25).Add(r % 3 == 0 ? std::string() : "o" + std::to_string(r)).EndRow();
  }
  long read = 0;
  ReadCsvRows(path, [&](const std::vector<std::string>& f, long line) {
    ASSERT_EQ(f.size(), 3u) << "line " << line;
    if (line == 1) return;
    const int r = static_cast<int>(line - 2);
    EXPECT_EQ(f[0], "l" + std::to_string(r));
    EXPECT_EQ(std::stod(f[1]), r * 0.25) << "line " << line;
    EXPECT_EQ(f[2], r % 3 == 0 ? std::string() : "o" + std::to_string(r));
    ++read;
  });
  EXPECT_EQ(read, kRows);
}

// The plot files' rounding: every number within half a unit of its 7th significant digit (checked
// against the value written), with at most 7 significant digits printed; NaN stays NaN.
TEST(CsvWriter, SignificantDigitsRoundEachNumber) {
  const std::string path = test_support::TestTempDir() + "rounded.csv";
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uniform(-1, 1);
  std::vector<double> values;
  {
    CsvWriter csv(path, {"x"}, 7);
    for (int r = 0; r < 5000; ++r) {
      values.push_back(r == 17 ? std::nan("") : uniform(rng) * std::pow(10.0, static_cast<int>(rng() % 12) - 6));
      csv.Add(values.back()).EndRow();
    }
  }
  long read = 0;
  ReadCsvRows(path, [&](const std::vector<std::string>& f, long line) {
    if (line == 1) return;
    const double want = values[line - 2];
    double value = 0;
    const auto result = std::from_chars(f[0].data(), f[0].data() + f[0].size(), value);
    ASSERT_TRUE(result.ec == std::errc()) << f[0];
    if (std::isnan(want)) {
      EXPECT_TRUE(std::isnan(value)) << f[0];
    } else {
      EXPECT_LE(std::abs(value - want), 0.5e-6 * std::abs(want) * (1 + 1e-9)) << f[0];
      std::string digits;  // the mantissa's digits without the leading zeros
      for (char c : f[0].substr(0, f[0].find('e')))
        if (std::isdigit(static_cast<unsigned char>(c)) && !(digits.empty() && c == '0')) digits.push_back(c);
      EXPECT_LE(digits.size(), 7u) << f[0];
    }
    ++read;
  });
  EXPECT_EQ(read, 5000);
}

TEST(CsvWriter, ErrorsNameTheFile) {
  EXPECT_THROW(CsvWriter("/nonexistent-forcesim-dir/x.csv", {"a"}), std::runtime_error);
  EXPECT_THROW(CsvWriter(test_support::TestTempDir() + "comma.csv", {"a,b"}), std::logic_error);
  // more digits than a double has: refused before the file is made
  EXPECT_THROW(CsvWriter(test_support::TestTempDir() + "digits.csv", {"a"}, 18), std::logic_error);
  EXPECT_FALSE(std::filesystem::exists(test_support::TestTempDir() + "digits.csv"));
  {
    CsvWriter csv(test_support::TestTempDir() + "short_row.csv", {"a", "b"});
    csv.Add(1.0);
    EXPECT_THROW(csv.EndRow(), std::logic_error);
  }
  {
    CsvWriter csv(test_support::TestTempDir() + "closed.csv", {"a"});
    csv.Add(1.0).EndRow();
    csv.Close();
    EXPECT_THROW(csv.Add(2.0), std::logic_error);  // not a hang waiting for the stopped writer
    EXPECT_THROW(csv.Add("x"), std::logic_error);
  }
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full to fill";
  CsvWriter full("/dev/full", {"a", "b"});
  for (int r = 0; r < 50000; ++r) full.Add(r * 0.5).Add(-r * 0.25).EndRow();
  try {
    full.Close();
    ADD_FAILURE() << "expected a write error on /dev/full";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/full"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("writing failed"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace forcesim::scenarios::recording