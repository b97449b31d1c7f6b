// gnuplot in the background: jobs started together all draw, a failed script and a missing
// gnuplot are reported in the summary (not thrown, not silent), and the results come in start
// order whatever order the processes end in.
#include "scenarios/observers/plots/gnuplot_jobs.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "scenarios/observers/run_observer.h"
#include "tests/support/files.h"

namespace forcesim::scenarios::plots {
namespace {

namespace fs = std::filesystem;

// A script drawing one 200 x 150 PNG from a data file of its own, in `dir`.
PlotScript OnePlot(const std::string& dir, const std::string& name, const std::string& body) {
  fs::create_directories(dir);
  std::ofstream(dir + "/" + name + ".csv") << "t,v\n0,1\n1,3\n2,2\n";
  std::ofstream(dir + "/" + name + ".gp") << "set datafile separator ','\nset terminal pngcairo size 200,150\n"
                                          << "set output '" << name << ".png'\n"
                                          << body << "\n";
  return {dir, name + ".gp", {dir + "/" + name + ".png"}};
}

bool IsPng(const std::string& path) { return test_support::ReadFile(path).substr(1, 3) == "PNG"; }

TEST(GnuplotJobs, JobsStartedTogetherAllDrawAndReportInStartOrder) {
  const std::string dir = test_support::TestTempDir() + "together";
  GnuplotJobs jobs;
  // the first job takes longest (gnuplot samples a function 60 000 times), so it ends last
  jobs.Start(OnePlot(dir, "slow", "set samples 60000\nplot sin(x) * cos(3 * x)"), "slow plots      ", "slow drawn\n");
  jobs.Start(OnePlot(dir, "a", "plot 'a.csv' skip 1 using 1:2 with lines"), "a plots         ", "a drawn\n");
  jobs.Start(OnePlot(dir, "b", "plot 'b.csv' skip 1 using 1:2 with lines"), "b plots         ");
  EXPECT_EQ(jobs.running(), 3u);
  observer::RunSummary summary;
  jobs.Finish(summary);
  EXPECT_EQ(jobs.running(), 0u);
  ASSERT_EQ(summary.files.size(), 3u);
  EXPECT_EQ(summary.files[0], dir + "/slow.png");
  EXPECT_EQ(summary.files[1], dir + "/a.png");
  EXPECT_EQ(summary.files[2], dir + "/b.png");
  for (const std::string& png : summary.files) EXPECT_TRUE(IsPng(png)) << png;
  EXPECT_EQ(summary.footer_lines, "slow drawn\na drawn\n");
}

TEST(GnuplotJobs, AFailedScriptIsReportedWithItsLogAndTheOthersStillDraw) {
  const std::string dir = test_support::TestTempDir() + "failed";
  GnuplotJobs jobs;
  jobs.Start(OnePlot(dir, "broken", "plot 'no_such_file.csv' using 1:2"), "broken plots    ", "never\n");
  jobs.Start(OnePlot(dir, "fine", "plot 'fine.csv' skip 1 using 1:2 with lines"), "fine plots      ");
  observer::RunSummary summary;
  jobs.Finish(summary);
  ASSERT_EQ(summary.files.size(), 1u);
  EXPECT_TRUE(IsPng(summary.files[0]));
  EXPECT_EQ(summary.footer_lines.rfind("broken plots    not drawn: " + dir +
                                           "/broken.gp: gnuplot failed (exit status 1, see " + dir + "/broken.log)",
                                       0),
            0u)
      << summary.footer_lines;
  EXPECT_NE(test_support::ReadFile(dir + "/broken.log").find("no_such_file.csv"), std::string::npos);
  EXPECT_EQ(summary.footer_lines.find("never"), std::string::npos);
}

TEST(GnuplotJobs, WithoutGnuplotTheSummarySaysWhatToInstall) {
  const std::string dir = test_support::TestTempDir() + "missing";
  const PlotScript plot = OnePlot(dir, "p", "plot x");
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  setenv("PATH", (dir + "/empty_bin").c_str(), 1);
  observer::RunSummary summary;
  WriteAndDraw(
      nullptr, "plots           ", summary, [&] { return plot; }, "drawn\n");
  std::string thrown;
  try {
    DrawPlots(plot);
  } catch (const std::runtime_error& e) {
    thrown = e.what();
  }
  setenv("PATH", path.c_str(), 1);
  EXPECT_TRUE(summary.files.empty());
  EXPECT_EQ(summary.footer_lines, "plots           not drawn: " + dir +
                                      "/p.gp: gnuplot not found on the PATH; install "
                                      "Debian's gnuplot-nox\n");
  EXPECT_EQ(thrown, dir + "/p.gp: gnuplot not found on the PATH; install Debian's gnuplot-nox");
  EXPECT_FALSE(fs::exists(dir + "/p.png"));
}

// posix_spawn reports a failed chdir like a missing program: the folder is checked first.
TEST(GnuplotJobs, AMissingRunFolderIsNamedAsSuch) {
  const std::string dir = test_support::TestTempDir() + "no such folder";
  observer::RunSummary summary;
  WriteAndDraw(nullptr, "plots           ", summary, [&] { return PlotScript{dir, "p.gp", {dir + "/p.png"}}; });
  EXPECT_EQ(summary.footer_lines, "plots           not drawn: " + dir + "/p.gp: the run folder does not exist\n");
}

// No shell between the runner and gnuplot: a run folder with a space and a quote is drawn in.
TEST(GnuplotJobs, ARunFolderWithASpaceAndAQuoteIsDrawnIn) {
  const std::string dir = test_support::TestTempDir() + "it's a run";
  observer::RunSummary summary;
  WriteAndDraw(nullptr, "plots           ", summary,
               [&] { return OnePlot(dir, "q", "plot 'q.csv' skip 1 using 1:2 with lines"); });
  ASSERT_EQ(summary.files.size(), 1u) << summary.footer_lines;
  EXPECT_TRUE(IsPng(dir + "/q.png"));
}

TEST(GnuplotJobs, WriteAndDrawWithoutJobsDrawsBeforeReturning) {
  const std::string dir = test_support::TestTempDir() + "now";
  observer::RunSummary summary;
  WriteAndDraw(
      nullptr, "plots           ", summary,
      [&] { return OnePlot(dir, "now", "plot 'now.csv' skip 1 using 1:2 with lines"); }, "drawn\n");
  ASSERT_EQ(summary.files.size(), 1u);
  EXPECT_TRUE(IsPng(summary.files[0]));
  EXPECT_EQ(summary.footer_lines, "drawn\n");
  WriteAndDraw(nullptr, "nothing         ", summary, [] { return PlotScript{}; });  // no figure: nothing to do
  EXPECT_EQ(summary.files.size(), 1u);
  EXPECT_EQ(summary.footer_lines, "drawn\n");
}

// A script that cannot be written is a "not drawn" line, like one gnuplot fails on, and the
// jobs go on with the next figure: nothing is started for it.
TEST(GnuplotJobs, AScriptThatCannotBeWrittenIsReportedAndNothingStarts) {
  const std::string dir = test_support::TestTempDir() + "unwritten";
  GnuplotJobs jobs;
  observer::RunSummary summary;
  WriteAndDraw(
      &jobs, "broken plots    ", summary,
      []() -> PlotScript { throw std::runtime_error("/x/plots.gp: file: cannot be written"); }, "never\n");
  EXPECT_EQ(jobs.running(), 0u);
  WriteAndDraw(
      &jobs, "fine plots      ", summary,
      [&] { return OnePlot(dir, "fine", "plot 'fine.csv' skip 1 using 1:2 with lines"); }, "fine drawn\n");
  EXPECT_EQ(jobs.running(), 1u);
  jobs.Finish(summary);
  EXPECT_EQ(summary.footer_lines, "broken plots    not drawn: /x/plots.gp: file: cannot be written\nfine drawn\n");
  ASSERT_EQ(summary.files.size(), 1u);
  EXPECT_TRUE(IsPng(summary.files[0]));
}

// Jobs a caller never finishes (an exception between Start and Finish) are waited for by the
// destructor: their PNGs are complete once it returns.
TEST(GnuplotJobs, TheDestructorWaitsForUnfinishedJobs) {
  const std::string dir = test_support::TestTempDir() + "destructor";
  {
    GnuplotJobs jobs;
    jobs.Start(OnePlot(dir, "left", "set samples 30000\nplot sin(x)"), "plots           ");
  }
  EXPECT_TRUE(IsPng(dir + "/left.png"));
}

}  // namespace
}  // namespace forcesim::scenarios::plots