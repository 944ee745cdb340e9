// ivrl-plot: PNG figures from run directories through gnuplot; bad input is one line and exit 2.

#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/test_support.h"
#include "tests/tools/run_command.h"

namespace ivrl::testing {
namespace {

namespace fs = std::filesystem;

class IvrlPlot : public ToolTest {
 protected:
  IvrlPlot() : ToolTest(IVRL_PLOT_PATH) {}
  // A run directory of `algo` whose score rises by `slope` per 1000 steps.
  std::string fake_run(const std::string& name, const std::string& algo, double slope) {
    const std::string run = dir_.file(name);
    fs::create_directories(run);
    write_text(run + "/config.yaml", "algo: \"" + algo + "\"\n");
    std::string csv =
        "env_steps,frames,episodes,score_mean,innate_return_mean,episode_tics_mean,agent_steps_per_s,needs_loss,"
        "needs_health,needs_kills\n";
    for (int i = 1; i <= 20; ++i) {
      csv += std::to_string(i * 1000) + ",0," + std::to_string(i) + "," + std::to_string(slope * i) + "," +
             std::to_string(0.01 * i) + ",100,1000,0.5," + std::to_string(0.5 - 0.01 * i) + "," +
             std::to_string(0.5 + 0.01 * i) + "\n";
    }
    write_text(run + "/progress.csv", csv);
    return run;
  }
  void expect_png(const std::string& path) {
    ASSERT_TRUE(fs::exists(path)) << path;
    EXPECT_GT(fs::file_size(path), 5000U);
    EXPECT_EQ(slurp(path).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  }
};

TEST_F(IvrlPlot, DrawsScoreBandsInnateReturnAndNeedsTrajectories) {
  const std::string runs =
      fake_run("a1", "ppo", 1.0) + " " + fake_run("a2", "ppo", 1.5) + " " + fake_run("b1", "iv-ppo", 0.5);
  for (const char* metric : {"score", "innate", "needs"}) {
    const std::string out = dir_.file(std::string(metric) + ".png");
    const CommandResult result = run(runs + " --metric " + metric + " --out " + out);
    ASSERT_EQ(result.exit_code, 0) << result.err;
    EXPECT_NE(result.out.find("3 runs in 2 groups"), std::string::npos) << result.out;
    if (std::string(metric) == "needs") {
      EXPECT_NE(result.out.find("needs: health, kills,"), std::string::npos) << result.out;  // not needs_loss
    }
    expect_png(out);
  }
}

TEST_F(IvrlPlot, BadInputIsOneLine) {
  expect_bad_input(dir_.file("nope") + " --out " + dir_.file("x.png"), "no progress.csv");
  const std::string run = fake_run("a", "ppo", 1.0);
  expect_bad_input(run + " --metric loss --out " + dir_.file("x.png"), "--metric");
  expect_bad_input(run + " --out " + dir_.file("missing/x.png"), "does not exist");
  expect_bad_input(run + " --out " + dir_.path().string(), "is a directory");
  expect_bad_input(run + " --out ''", "--out: the value is empty");
  fs::create_directories(dir_.file("ro"));
  write_text(dir_.file("ro/x.png"), "old");
  fs::permissions(dir_.file("ro/x.png"), fs::perms::owner_read);
  if (::geteuid() != 0) expect_bad_input(run + " --out " + dir_.file("ro/x.png"), "read-only");
}

TEST_F(IvrlPlot, RunsWithNoFiniteScoreAndDamagedCsvAreOneLine) {
  const std::string run = fake_run("nan", "ppo", 1.0);
  write_text(run + "/progress.csv",
             "env_steps,frames,episodes,score_mean,innate_return_mean,episode_tics_mean,agent_steps_per_s\n"
             "1000,0,0,nan,nan,nan,1000\n2000,0,0,nan,nan,nan,1000\n");
  expect_bad_input(run + " --out " + dir_.file("x.png"), "no finite 'score_mean'");
  write_text(run + "/progress.csv", "env_steps,frames\n1000,x\n");
  expect_bad_input(run + " --out " + dir_.file("x.png"), "progress.csv:2: frames = 'x' is not a number");
  write_text(run + "/progress.csv", "env_steps,env_steps\n1,1\n");
  expect_bad_input(run + " --out " + dir_.file("x.png"), "appears twice");
  // A score gnuplot could not draw (1e308 averages to infinity) is named, not handed to gnuplot.
  write_text(run + "/progress.csv", "env_steps,score_mean\n1000,1e308\n2000,1\n");
  expect_bad_input(run + " --out " + dir_.file("x.png"), "progress.csv:2: score_mean is 1e+308, beyond any score");
  // Steps past any run's (they were cast to int64 and wrapped) or going back.
  write_text(run + "/progress.csv", "env_steps,score_mean\n5,1\n1e300,2\n");
  expect_bad_input(run + " --out " + dir_.file("x.png"), "progress.csv:3: env_steps is not increasing");
  write_text(run + "/progress.csv", "env_steps,score_mean\n2000,1\n1000,2\n");
  expect_bad_input(run + " --out " + dir_.file("x.png"), "progress.csv:3: env_steps is not increasing");
  EXPECT_FALSE(fs::exists(dir_.file("x.png")));
  // The output is never the input.
  const std::string good = fake_run("good", "ppo", 1.0);
  const std::string csv = slurp(good + "/progress.csv");
  expect_bad_input(good + " --out " + good + "/progress.csv", "which this command reads");
  const std::string config = slurp(good + "/config.yaml");
  expect_bad_input(good + " --out " + good + "/config.yaml", "which this command reads");
  EXPECT_EQ(slurp(good + "/config.yaml"), config);
  expect_bad_input(good + " " + good + "/ --out " + dir_.file("x.png"), "is given twice");
  EXPECT_EQ(slurp(good + "/progress.csv"), csv);
}

// The title and the output path cannot break out of gnuplot's quotes: a newline, a double quote or a
// backquote in them never reaches gnuplot as a command.
TEST_F(IvrlPlot, TitlesCannotInjectGnuplotCommands) {
  const std::string r = fake_run("a", "ppo", 1.0);
  const std::string owned = dir_.file("owned");
  // sh's printf turns \n into newlines: the title holds real line breaks.
  const std::string title = "\"$(printf 'x\"\\nsystem \"touch " + owned + "\"\\nset title \"y')\"";
  const CommandResult result = run(r + " --title " + title + " --out " + dir_.file("t.png"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  expect_png(dir_.file("t.png"));
  const CommandResult quoted = run(r + " --title \"a'\\`touch " + owned + "\\`'b\" --out " + dir_.file("q.png"));
  ASSERT_EQ(quoted.exit_code, 0) << quoted.err;
  EXPECT_FALSE(fs::exists(owned));
  // The output name never reaches gnuplot ('set output "|cmd"' would run cmd): a leading pipe is a file name.
  const CommandResult piped = run(r + " --out '" + dir_.file("|touch") + "'");
  EXPECT_EQ(piped.exit_code, 0) << piped.err;
  expect_png(dir_.file("|touch"));
}

// Nothing is read from or written to the temp directory, so another user who plants a script there (the old
// $TMPDIR/ivrl-plot-<pid>/plot.gp) gets nothing run; a missing or unwritable TMPDIR does not matter.
TEST_F(IvrlPlot, UsesNoTemporaryFiles) {
  const std::string run = fake_run("a", "ppo", 1.0);
  const std::string tmp = dir_.file("tmp");
  const std::string owned = dir_.file("owned");
  for (int pid = 1; pid < 400; ++pid) {
    fs::create_directories(tmp + "/ivrl-plot-" + std::to_string(pid));
    write_text(tmp + "/ivrl-plot-" + std::to_string(pid) + "/plot.gp", "system 'touch " + owned + "'\n");
  }
  const auto before = std::distance(fs::recursive_directory_iterator(tmp), fs::recursive_directory_iterator());
  const CommandResult result =
      run_command("TMPDIR=" + tmp + " " + binary_ + " " + run + " --out " + dir_.file("p.png"), dir_);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_FALSE(fs::exists(owned));
  EXPECT_EQ(std::distance(fs::recursive_directory_iterator(tmp), fs::recursive_directory_iterator()), before);
  const CommandResult no_tmp =
      run_command("TMPDIR=/nonexistent " + binary_ + " " + run + " --out " + dir_.file("n.png"), dir_);
  EXPECT_EQ(no_tmp.exit_code, 0) << no_tmp.err;
  expect_png(dir_.file("n.png"));
}

}  // namespace
}  // namespace ivrl::testing
