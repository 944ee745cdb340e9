// ivrl-report on a sweep root: the IQM, its bootstrap interval and the probability of improvement checked
// against values computed by hand on fixed scores; the figures; unfinished and damaged runs left out and
// named; bad input one line; and a real CartPole sweep reported end to end.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/test_support.h"
#include "tests/tools/run_command.h"

namespace ivrl::testing {
namespace {

namespace fs = std::filesystem;

class IvrlReport : public ToolTest {
 protected:
  IvrlReport() : ToolTest(IVRL_REPORT_PATH) {}

  std::string root() const { return dir_.file("sweep"); }
  std::string out() const { return dir_.file("report"); }

  // A finished run ENV/GROUP/seedS (GROUP: ALGO or ALGO@VARIANT) whose greedy score is `greedy` and last
  // training score `train`.
  void add_run(const std::string& env, const std::string& group, int seed, double greedy, double train,
               bool finished = true) {
    const std::string dir = fmt::format("{}/{}/{}/seed{}", root(), env, group, seed);
    const std::string algo = group.substr(0, group.find('@'));
    fs::create_directories(dir);
    write_text(dir + "/.ivrl-run", "");
    write_text(dir + "/config.yaml",
               fmt::format("algo: {}\nenv: {{name: {}}}\nsteps: 2000\nseed: {}\n", algo, env, seed));
    write_text(dir + "/progress.csv",
               fmt::format("env_steps,episodes,score_mean,innate_return_mean,needs_health,needs_kills\n"
                           "1000,5,nan,0.1,0.5,0.5\n2000,9,{},0.2,0.3,0.7\n",
                           train));
    if (finished) {
      write_text(dir + "/eval.json",
                 fmt::format("{{\"algo\": \"{}\", \"steps\": 2000, \"score_mean\": {}, \"score_std\": 1, "
                             "\"kills_mean\": {}, \"episode_tics_mean\": 300, \"final_health_mean\": 40, "
                             "\"final_ammo_mean\": 12, \"episodes\": 10}}",
                             algo, greedy, greedy + 1));
    }
  }
  // A finished run ENV/ppo/seedS (greedy 2, training 20) whose `file` then holds `content`.
  void add_run_with(const std::string& env, int seed, const std::string& file, const std::string& content) {
    add_run(env, "ppo", seed, 2, 20);
    write_text(fmt::format("{}/{}/ppo/seed{}/{}", root(), env, seed, file), content);
  }
};

TEST_F(IvrlReport, TablesHoldTheHandComputedIqmIntervalAndProbabilityOfImprovement) {
  // ppo greedy {1, 2, 3}: mean 2, IQM 2 (fewer than 4 runs: the mean); resampling 3 of 3 gives a mean of 1
  // with probability 1/27 > 2.5%, so the 95% interval is [1, 3].
  add_run("cartpole", "ppo", 1, 1, 10);
  add_run("cartpole", "ppo", 2, 2, 20);
  add_run("cartpole", "ppo", 3, 3, 30);
  // iv-ppo greedy {4, 3, 2, 5}: IQM (3 + 4) / 2 = 3.5; the resampled IQM is 2 when three or four draws of
  // four are 2: 13/256 = 5.1% > 2.5%, so the interval is [2, 5].
  add_run("cartpole", "iv-ppo", 1, 4, 1);
  add_run("cartpole", "iv-ppo", 2, 3, 1);
  add_run("cartpole", "iv-ppo", 3, 2, 1);
  add_run("cartpole", "iv-ppo", 4, 5, 1);
  // P(iv-ppo > ppo) on cartpole: 4 beats 3 runs, 3 beats 2 and ties 1, 2 beats 1 and ties 1, 5 beats 3:
  // (3 + 2.5 + 1.5 + 3) / 12 = 0.8333. On arena 1 > 0: 1. Over both scenarios: 0.9167.
  add_run("arena", "ppo", 1, 0, 0);
  add_run("arena", "iv-ppo", 1, 1, 0);
  add_run("arena", "iv-ppo", 2, 9, 0, /*finished=*/false);

  const CommandResult r = run(root() + " --out " + out() + " --bootstrap 20000");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = slurp(out() + "/report.md");
  EXPECT_NE(md.find("| ppo | 3 | 20.00 · 20.00 [10.00, 30.00] | 2.00 · 2.00 [1.00, 3.00] | 3.0 | 300.0 | 40.0 | "
                    "12.0 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| iv-ppo | 4 | 1.00 · 1.00 [1.00, 1.00] | 3.50 · 3.50 [2.00, 5.00] | 4.5 |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| algo | arena | cartpole |\n|---|---|---|\n| ppo | 0.00 (1) | 2.00 (3) |\n"
                    "| iv-ppo | 1.00 (1) | 3.50 (4) |\n"),
            std::string::npos)
      << md;  // the headline table
  EXPECT_NE(md.find("| iv-ppo vs ppo | cartpole | 0.83 ["), std::string::npos) << md;
  EXPECT_NE(md.find("| iv-ppo vs ppo | arena | 1.00 [1.00, 1.00] | 1 × 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| iv-ppo vs ppo | all 2 scenarios | 0.92 ["), std::string::npos) << md;
  // The needs weights of the last row: health 0.3, kills 0.7 in every run.
  EXPECT_NE(md.find("| cartpole | iv-ppo | 4 | health=0.30 kills=0.70 | kills | 4 of 4 |"), std::string::npos) << md;
  EXPECT_NE(md.find("arena/iv-ppo/seed2 (2,000 of 2,000 steps)"), std::string::npos) << md;  // unfinished
  EXPECT_NE(md.find("9 finished runs in 2 scenarios; 1 unfinished (left out)"), std::string::npos) << md;
  // Only arena has a fixed reference: no aggregate over one scenario (the profile draws it).
  EXPECT_EQ(md.find("### All scenarios"), std::string::npos) << md;
  for (const char* png :
       {"score_cartpole.png", "innate_cartpole.png", "needs_cartpole.png", "score_arena.png", "profile.png"}) {
    const std::string data = slurp(out() + "/" + png);
    EXPECT_EQ(data.substr(0, 4), "\x89PNG") << png;
    EXPECT_NE(md.find(std::string("(") + png + ")"), std::string::npos) << png;
  }
  // The same command gives the same report (the bootstrap is seeded).
  const std::string first = md;
  ASSERT_EQ(run(root() + " --out " + out() + " --bootstrap 20000").exit_code, 0);
  EXPECT_EQ(slurp(out() + "/report.md"), first);
}

// Across scenarios a greedy score s is (s − random) / (target − random) by fixed references (Defend the Center:
// random 0.61, target 18; Defend the Line: 13.05, 22), so runs added to the sweep never move another row.
TEST_F(IvrlReport, TheAggregateNormalisesByFixedReferencesThatNewRunsDoNotMove) {
  add_run("defend_the_center", "ppo", 1, 18, 0);        // 1
  add_run("defend_the_center", "ppo", 2, 0.61, 0);      // 0
  add_run("defend_the_line", "ppo", 1, 22, 0);          // 1
  add_run("defend_the_line", "ppo", 2, 13.05, 0);       // 0: ppo {1, 0, 1, 0}, mean 0.5, IQM (0 + 1) / 2
  add_run("defend_the_center", "iv-ppo", 1, 9.305, 0);  // 0.5
  add_run("defend_the_line", "iv-ppo", 1, 31.845, 0);   // 2.1
  add_run("cartpole", "ppo", 1, 100, 0);                // no reference
  ASSERT_EQ(run(root() + " --out " + out()).exit_code, 0);
  const std::string md = slurp(out() + "/report.md");
  EXPECT_NE(md.find("| ppo | 2 | 4 | 0.50 | 0.50 [0.00, 1.00] |"), std::string::npos) << md;
  EXPECT_NE(md.find("| iv-ppo | 2 | 2 | 1.30 | 1.30 [1.30, 1.30] |"), std::string::npos) << md;
  EXPECT_NE(md.find("defend_the_center: random 0.61, target 18; defend_the_line: random 13.05, target 22"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("Without a reference, left out: cartpole."), std::string::npos) << md;
  add_run("defend_the_center", "a2c", 1, 100, 0);  // a new best run there: the others' rows stay as they were
  ASSERT_EQ(run(root() + " --out " + out()).exit_code, 0);
  EXPECT_NE(slurp(out() + "/report.md").find("| ppo | 2 | 4 | 0.50 | 0.50 [0.00, 1.00] |"), std::string::npos);
}

// A value that some runs of a group lack is averaged over the others, and the cell says so.
TEST_F(IvrlReport, ACellOverFewerRunsThanItsGroupSaysHowMany) {
  add_run("cartpole", "ppo", 1, 1, 10);
  add_run("cartpole", "ppo", 2, 3, 20);
  add_run("cartpole", "ppo", 3, 5, std::nan(""));
  ASSERT_EQ(run(root() + " --out " + out()).exit_code, 0);
  const std::string md = slurp(out() + "/report.md");
  EXPECT_NE(md.find("| ppo | 3 | 15.00 · 15.00 [10.00, 20.00] (2 of 3 runs) | 3.00 · 3.00 [1.00, 5.00] |"),
            std::string::npos)
      << md;
}

// Needs weights that are NaN in every row (no finite weight logged): dashes, not "nan", and no run counted as
// agreeing on an empty answer.
TEST_F(IvrlReport, NeedsThatNoRunLoggedAreDashesNotAnAgreement) {
  for (int seed = 1; seed <= 2; ++seed) {
    add_run("cartpole", "iv-ppo", seed, 2, 20);
    write_text(fmt::format("{}/cartpole/iv-ppo/seed{}/progress.csv", root(), seed),
               "env_steps,episodes,score_mean,innate_return_mean,needs_health,needs_kills\n"
               "1000,5,1,0.1,nan,nan\n2000,9,2,0.2,nan,nan\n");
  }
  const CommandResult r = run(root() + " --out " + out());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = slurp(out() + "/report.md");
  EXPECT_NE(md.find("| cartpole | iv-ppo | 2 | health=– kills=– | – | – |"), std::string::npos) << md;
  EXPECT_EQ(md.find("nan"), std::string::npos) << md;
}

TEST_F(IvrlReport, VariantsAreTheirOwnGroupsAndEachIvVariantMeetsItsOwnBaseline) {
  add_run("cartpole", "ppo@a", 1, 1, 0);
  add_run("cartpole", "ppo@a", 2, 2, 0);
  add_run("cartpole", "iv-ppo@a", 1, 3, 0);
  add_run("cartpole", "iv-ppo@a", 2, 4, 0);
  add_run("cartpole", "ppo@b", 1, 5, 0);
  add_run("cartpole", "iv-ppo@b", 1, 0, 0);
  add_run("cartpole", "iv-ppo@c", 1, 9, 0);  // no baseline of its variant: no pair
  add_run("cartpole", "a2c@a", 3, 7, 0);
  write_text(root() + "/cartpole/a2c@a/seed3/config.yaml", "algo: ppo\nenv: {name: cartpole}\nsteps: 2000\nseed: 3\n");
  const CommandResult r = run(root() + " --out " + out());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = slurp(out() + "/report.md");
  EXPECT_NE(md.find("| ppo@a | 2 | 0.00 · 0.00 [0.00, 0.00] | 1.50 · 1.50 [1.00, 2.00] |"), std::string::npos) << md;
  EXPECT_NE(md.find("| iv-ppo@b | 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| iv-ppo@a vs ppo@a | cartpole | 1.00 [1.00, 1.00] | 2 × 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| iv-ppo@b vs ppo@b | cartpole | 0.00 [0.00, 0.00] | 1 × 1 |"), std::string::npos) << md;
  EXPECT_EQ(md.find("iv-ppo@c vs"), std::string::npos) << md;
  EXPECT_EQ(md.find("vs ppo |"), std::string::npos) << md;  // no pairing across variants
  EXPECT_NE(r.err.find("cartpole/a2c@a/seed3/config.yaml: is algo ppo seed 3, which is not where it lies"),
            std::string::npos)
      << r.err;
}

TEST_F(IvrlReport, TheGoalColumnIsTheMeanShareOfGreedyEpisodesThatReachedTheGoal) {
  add_run("deadly_corridor", "ppo", 1, 900, 0);
  add_run("deadly_corridor", "ppo", 2, 1100, 0);
  add_run("deadly_corridor", "a2c", 1, 50, 0);  // an eval.json of before the goal metric: no value
  for (const auto& [seed, goal] : {std::pair{1, "0.7"}, std::pair{2, "0.2"}}) {
    write_text(fmt::format("{}/deadly_corridor/ppo/seed{}/eval.json", root(), seed),
               fmt::format("{{\"steps\": 2000, \"score_mean\": 1000, \"goal_mean\": {}, \"episodes\": 10}}", goal));
  }
  const CommandResult r = run(root() + " --out " + out());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = slurp(out() + "/report.md");
  EXPECT_NE(md.find("| final ammo | goal reached |"), std::string::npos) << md;
  EXPECT_NE(md.find("| – | 45% |"), std::string::npos) << md;   // ppo: (0.7 + 0.2) / 2
  EXPECT_NE(md.find("| 12.0 | – |"), std::string::npos) << md;  // a2c
}

TEST_F(IvrlReport, DamagedMisplacedAndStaleRunsAreNamedAndLeftOut) {
  add_run("cartpole", "ppo", 1, 1, 10);
  add_run_with("cartpole", 2, "progress.csv", "env_steps,score_mean\n1000,abc\n");
  add_run_with("cartpole", 3, "progress.csv", "env_steps,score_mean\n2000,1\n1000,2\n");
  add_run_with("cartpole", 4, "progress.csv", "env_steps,score_mean\nnan,1\n");
  add_run_with("cartpole", 5, "config.yaml", "algo: a2c\nseed: 5\nsteps: 2000\n");
  // Resumed to a larger total: its eval.json is from 2,000 steps, so the run has not finished.
  add_run_with("cartpole", 6, "config.yaml", "algo: ppo\nseed: 6\nsteps: 4000\n");
  const CommandResult r = run(root() + " --out " + out());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("left out cartpole/ppo/seed2:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("left out cartpole/ppo/seed3: cartpole/ppo/seed3/progress.csv:3: env_steps is not increasing"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("left out cartpole/ppo/seed4:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("left out cartpole/ppo/seed5: cartpole/ppo/seed5/config.yaml: is algo a2c seed 5"),
            std::string::npos)
      << r.err;
  const std::string md = slurp(out() + "/report.md");
  EXPECT_NE(md.find("1 finished runs in 1 scenarios; 1 unfinished (left out); 4 damaged (left out)"), std::string::npos)
      << md;
  EXPECT_NE(md.find("cartpole/ppo/seed6 (2,000 of 4,000 steps)"), std::string::npos) << md;
  EXPECT_NE(md.find("| ppo | 1 |"), std::string::npos) << md;
}

TEST_F(IvrlReport, OutOfRangeWrongTypedMissingMisplacedAndLinkedRunsAreNamedAndLeftOut) {
  add_run("cartpole", "ppo", 1, 1, 10);
  add_run("cartpole", "ppo", 2, 2, 1e308);  // finite, but its mean with any other score is not
  add_run_with("cartpole", 3, "eval.json", "{\"steps\": 2000, \"score_mean\": \"high\"}");
  add_run_with("cartpole", 4, "eval.json", "{\"steps\": \"2000\", \"score_mean\": 2}");
  add_run_with("cartpole", 5, "eval.json", "{\"steps\": 2000, \"score_mean\": -1e300}");
  add_run("cartpole", "ppo", 6, 2, 20);
  fs::remove(root() + "/cartpole/ppo/seed6/config.yaml");
  add_run_with("defend_the_center", 7, "config.yaml", "algo: ppo\nenv: {name: cartpole}\nsteps: 2000\nseed: 7\n");
  add_run("elsewhere", "ppo", 8, 2, 20);
  fs::rename(root() + "/elsewhere", dir_.file("elsewhere"));
  fs::create_directory_symlink(dir_.file("elsewhere/ppo/seed8"), root() + "/cartpole/ppo/seed8");
  const CommandResult r = run(root() + " --out " + out());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* line : {"left out cartpole/ppo/seed2: cartpole/ppo/seed2/progress.csv:3: score_mean is 1e+308",
                           "left out cartpole/ppo/seed3: cartpole/ppo/seed3/eval.json: 'score_mean' is not a number",
                           "left out cartpole/ppo/seed4: cartpole/ppo/seed4/eval.json: 'steps' is not a number",
                           "left out cartpole/ppo/seed5: cartpole/ppo/seed5/eval.json: 'score_mean' is -1e+300",
                           "left out cartpole/ppo/seed6: ", "seed6/config.yaml",
                           "left out defend_the_center/ppo/seed7: defend_the_center/ppo/seed7/config.yaml: is a run on "
                           "env cartpole, which is not where it lies; move it to cartpole/ppo/seed7",
                           "left out cartpole/ppo/seed8: is a symbolic link"}) {
    EXPECT_NE(r.err.find(line), std::string::npos) << line << "\n" << r.err;
  }
  const std::string md = slurp(out() + "/report.md");
  EXPECT_NE(md.find("1 finished runs in 1 scenarios; 7 damaged (left out)"), std::string::npos) << md;
  EXPECT_NE(md.find("| ppo | 1 | 10.00 · 10.00 [–] | 1.00 · 1.00 [–] |"), std::string::npos) << md;  // no spread
}

TEST_F(IvrlReport, AReportThatFailsLeavesItsOutputDirectoryAsItWas) {
  add_run("cartpole", "ppo", 1, 1, 10);
  add_run("cartpole", "ppo", 2, 3, 20);
  ASSERT_EQ(run(root() + " --out " + out()).exit_code, 0);
  const std::string md = slurp(out() + "/report.md");
  const std::string png = slurp(out() + "/score_cartpole.png");
  add_run("cartpole", "ppo", 3, 5, 30);
  // A gnuplot that fails (as one does on data it cannot draw): the new report is not half written.
  const std::string bin = dir_.file("bin");
  fs::create_directories(bin);
  write_text(bin + "/gnuplot", "#!/bin/sh\ncat >/dev/null\necho 'line 4: all points y value undefined!' >&2\nexit 1\n");
  fs::permissions(bin + "/gnuplot", fs::perms::owner_all);
  const CommandResult r =
      run_command("PATH=" + bin + ":$PATH " + std::string(IVRL_REPORT_PATH) + " " + root() + " --out " + out(), dir_);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("gnuplot failed (exit 1): line 4: all points y value undefined!"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(out() + "/report.md"), md);
  EXPECT_EQ(slurp(out() + "/score_cartpole.png"), png);
  for (const auto& entry : fs::directory_iterator(out())) {
    EXPECT_EQ(entry.path().filename().string().rfind(".report.tmp-", 0), std::string::npos) << entry.path();
  }
  // A destination that is not a file is refused before anything moves in.
  fs::remove(out() + "/innate_cartpole.png");
  fs::create_directory(out() + "/innate_cartpole.png");
  const CommandResult blocked = run(root() + " --out " + out());
  EXPECT_EQ(blocked.exit_code, 2) << blocked.err;
  EXPECT_NE(blocked.err.find(out() + "/innate_cartpole.png: is not a regular file"), std::string::npos) << blocked.err;
  EXPECT_EQ(slurp(out() + "/report.md"), md);
  EXPECT_EQ(slurp(out() + "/score_cartpole.png"), png);
  fs::remove_all(out() + "/innate_cartpole.png");
  // The next report replaces it whole.
  ASSERT_EQ(run(root() + " --out " + out()).exit_code, 0);
  EXPECT_NE(slurp(out() + "/report.md").find("3 finished runs"), std::string::npos);
}

TEST_F(IvrlReport, AScenarioWithoutAnEndedTrainingEpisodeStillGetsItsTables) {
  add_run("cartpole", "ppo", 1, 1, std::nan(""));
  add_run("cartpole", "ppo", 2, 3, std::nan(""));
  const CommandResult r = run(root() + " --out " + out());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = slurp(out() + "/report.md");
  EXPECT_NE(md.find("| ppo | 2 | – | 2.00 · 2.00 [1.00, 3.00] |"), std::string::npos) << md;
  EXPECT_FALSE(fs::exists(out() + "/score_cartpole.png"));  // nothing to draw
  EXPECT_TRUE(fs::exists(out() + "/innate_cartpole.png"));
}

TEST_F(IvrlReport, BadInputIsOneLine) {
  expect_bad_input(dir_.file("missing") + " --out " + out(), "not a directory");
  fs::create_directories(root());
  expect_bad_input(root() + " --out " + out(), "holds no finished run");
  add_run("cartpole", "ppo", 1, 1, 10);
  write_text(dir_.file("file"), "x");
  expect_bad_input(root() + " --out " + dir_.file("file"), "--out");
  expect_bad_input(root() + " --out " + out() + " --bootstrap 5", "--bootstrap");
  for (const char* seed : {"-1", "99999999999999999999", "1x"}) {
    expect_bad_input(root() + " --out " + out() + " --seed " + seed, std::string("--seed ") + seed);
  }
  EXPECT_FALSE(fs::exists(out()));
}

TEST_F(IvrlReport, ReportsARealCartPoleSweep) {
  const std::string grid = dir_.file("grid.yaml");
  write_text(grid, "algos: [a2c, ppo]\nenvs: [cartpole]\nseeds: [1, 2]\nsteps: 3000\nset: [\"eval_episodes=2\"]\n");
  const CommandResult sweep = run_command(std::string(IVRL_SWEEP_PATH) + " " + grid + " --root " + root(), dir_);
  ASSERT_EQ(sweep.exit_code, 0) << sweep.out << sweep.err;
  const CommandResult r = run(root() + " --out " + out());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("4 finished runs, 1 scenarios"), std::string::npos) << r.out;
  const std::string md = slurp(out() + "/report.md");
  EXPECT_NE(md.find("| a2c | 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| ppo | 2 |"), std::string::npos) << md;
  EXPECT_EQ(slurp(out() + "/score_cartpole.png").substr(0, 4), "\x89PNG");
}

}  // namespace
}  // namespace ivrl::testing
