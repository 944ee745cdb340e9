// ivrl-plot: PNG figures from run directories through gnuplot; bad input is one line and exit 2.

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
}

}  // namespace
}  // namespace ivrl::testing
