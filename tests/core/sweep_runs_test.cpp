#include "core/sweep_runs.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/sweep_grid.h"
#include "tests/test_support.h"

namespace ivrl {
namespace {

namespace fs = std::filesystem;
using ivrl::testing::ScratchDir;
using ivrl::testing::write_text;

// ROOT/ENV/GROUP/seedS with a config.yaml for `algo` (default: GROUP's), two progress rows (the last score
// `train`) and, when `greedy` is finite, an eval.json of 2,000 steps.
void add_run(const std::string& root, const std::string& env, const std::string& group, int seed, double greedy,
             const std::string& train, std::string algo = "") {
  const std::string dir = fmt::format("{}/{}/{}/seed{}", root, env, group, seed);
  if (algo.empty()) algo = group.substr(0, group.find('@'));
  fs::create_directories(dir);
  write_text(dir + "/config.yaml",
             fmt::format("algo: {}\nenv: {{name: {}}}\nsteps: 2000\nseed: {}\n", algo, env, seed));
  write_text(dir + "/progress.csv",
             fmt::format("env_steps,score_mean,needs_kills\n1000,3.5,0.5\n1500,{},0.7\n", train));
  if (std::isfinite(greedy)) {
    write_text(dir + "/eval.json",
               fmt::format("{{\"steps\": 2000, \"score_mean\": {}, \"algo\": \"{}\"}}", greedy, algo));
  }
}

TEST(SweepRuns, FinishedRunsAreReadUnfinishedListedAndDamagedOnesNamed) {
  ScratchDir dir;
  const std::string root = dir.file("sweep");
  add_run(root, "cartpole", "ppo", 1, 7.5, "nan");         // finished; the last finite training score is 3.5
  add_run(root, "cartpole", "ppo@short", 2, 1, "4.25");    // a variant
  add_run(root, "cartpole", "ppo", 3, std::nan(""), "2");  // no eval.json yet
  add_run(root, "cartpole", "a2c", 4, 1, "2", "ppo");      // a ppo run under a2c/
  fs::create_directories(root + "/cartpole/ppo/notes");    // no run files: not a run
  fs::create_directory_symlink(root + "/cartpole/ppo/seed1", root + "/cartpole/ppo/seed9");

  const SweepRuns sweep = read_sweep_runs(root);
  EXPECT_EQ(sweep.finished, 2U);
  ASSERT_EQ(sweep.envs.size(), 1U);
  const AlgoRuns& runs = sweep.envs.at("cartpole");
  ASSERT_EQ(runs.size(), 2U);
  ASSERT_EQ(runs.at("ppo").size(), 1U);
  const SweepRun& run = runs.at("ppo")[0];
  EXPECT_EQ(run.dir, "cartpole/ppo/seed1");
  EXPECT_EQ(run.train_score, 3.5);
  EXPECT_EQ(run.eval.at("score_mean"), 7.5);
  EXPECT_EQ(run.eval.at("steps"), 2000);
  EXPECT_EQ(run.eval.count("algo"), 0U);  // not a number
  ASSERT_EQ(run.progress.rows.size(), 2U);
  EXPECT_EQ(runs.at("ppo@short")[0].train_score, 4.25);
  EXPECT_EQ(sweep.unfinished, std::vector<std::string>{"cartpole/ppo/seed3 (1,500 of 2,000 steps)"});
  ASSERT_EQ(sweep.skipped.size(), 2U);
  EXPECT_EQ(sweep.skipped[0],
            "cartpole/a2c/seed4: cartpole/a2c/seed4/config.yaml: is algo ppo seed 4, which is not where it lies; "
            "move it to ENV/ppo[@VARIANT]/seed4");
  EXPECT_EQ(sweep.skipped[1],
            "cartpole/ppo/seed9: is a symbolic link (a report reads only the sweep's own directories)");
}

// A config whose steps no run trains (0, negative) would count as finished at any step: it is damaged.
TEST(SweepRuns, AConfigWithoutAStepToTrainIsLeftOut) {
  ScratchDir dir;
  const std::string root = dir.file("sweep");
  add_run(root, "cartpole", "ppo", 1, 7.5, "1");
  add_run(root, "cartpole", "ppo", 2, 7.5, "1");
  write_text(root + "/cartpole/ppo/seed2/config.yaml",
             "algo: ppo\nenv: {name: cartpole}\nsteps: -9223372036854775808\nseed: 2\n");
  const SweepRuns sweep = read_sweep_runs(root);
  EXPECT_EQ(sweep.finished, 1U);
  ASSERT_EQ(sweep.skipped.size(), 1U);
  EXPECT_EQ(sweep.skipped[0],
            "cartpole/ppo/seed2: cartpole/ppo/seed2/config.yaml: steps is -9223372036854775808; a "
            "run trains at least 1 step");
}

TEST(SweepRuns, OutOfRangeAndOversizedRunsAreLeftOutAndARootMustBeADirectory) {
  ScratchDir dir;
  const std::string root = dir.file("sweep");
  add_run(root, "arena", "dqn", 1, 1e13, "1");
  add_run(root, "arena", "dqn", 2, 1, "2e12");
  add_run(root, "arena", "dqn", 3, 1, "1");
  fs::resize_file(root + "/arena/dqn/seed3/progress.csv", kMaxRunProgressBytes + 1);
  const SweepRuns sweep = read_sweep_runs(root);
  EXPECT_EQ(sweep.finished, 0U);
  ASSERT_EQ(sweep.skipped.size(), 3U);
  EXPECT_NE(sweep.skipped[0].find("arena/dqn/seed1: arena/dqn/seed1/eval.json: 'score_mean' is "), std::string::npos)
      << sweep.skipped[0];
  EXPECT_NE(sweep.skipped[1].find("arena/dqn/seed2: arena/dqn/seed2/progress.csv:3: score_mean is "), std::string::npos)
      << sweep.skipped[1];
  EXPECT_NE(sweep.skipped[2].find("arena/dqn/seed3: arena/dqn/seed3/progress.csv: is larger than 67 MB"),
            std::string::npos)
      << sweep.skipped[2];
  EXPECT_THROW(read_sweep_runs(root + "/arena/dqn/seed1/eval.json"), UsageError);
}

// A run file that is a link would put its target (any file this user reads) into report.md; directory names
// a sweep never makes (a newline, 240 characters) went raw into the Markdown and figure names; a damaged
// file's megabyte-long first line went whole into the report.
TEST(SweepRuns, LinkedRunFilesOddDirectoryNamesAndLongReasonsAreLeftOutShort) {
  ScratchDir dir;
  const std::string root = dir.file("sweep");
  add_run(root, "arena", "dqn", 1, 1, "1");
  add_run(root, "arena", "dqn", 2, 1, "1");
  add_run(root, "arena", "dqn", 3, 1, "1");
  write_text(dir.file("secret"), "SECRET_TOKEN=hunter2\nsecond line\n");
  fs::remove(root + "/arena/dqn/seed1/progress.csv");
  fs::create_symlink(dir.file("secret"), root + "/arena/dqn/seed1/progress.csv");
  fs::remove(root + "/arena/dqn/seed2/eval.json");
  fs::create_symlink(dir.file("secret"), root + "/arena/dqn/seed2/eval.json");
  write_text(root + "/arena/dqn/seed3/config.yaml", "algo: " + std::string(1 << 19, 'p') + "\nsteps: 2000\nseed: 3\n");
  add_run(root, "x\n# Injected", "dqn", 1, 1, "1");
  add_run(root, std::string(240, 'e'), "dqn", 1, 1, "1");
  add_run(root, "arena", "dqn@a b", 1, 1, "1");
  const SweepRuns sweep = read_sweep_runs(root);
  EXPECT_EQ(sweep.finished, 0U);
  ASSERT_EQ(sweep.skipped.size(), 6U);
  const std::string odd = ": is not a directory name a sweep makes (letters, digits, '_', '.', '-')";
  EXPECT_EQ(sweep.skipped[0],
            "arena/dqn/seed1: arena/dqn/seed1/progress.csv: is a symbolic link; a run's files are its own");
  EXPECT_EQ(sweep.skipped[1],
            "arena/dqn/seed2: arena/dqn/seed2/eval.json: is a symbolic link; a run's files are its own");
  EXPECT_EQ(sweep.skipped[2].rfind("arena/dqn/seed3: arena/dqn/seed3/config.yaml: is algo ppp", 0), 0U);
  EXPECT_EQ(sweep.skipped[2].size(), std::string("arena/dqn/seed3: ").size() + 300);
  EXPECT_EQ(sweep.skipped[3], "arena/dqn@a b" + odd);
  EXPECT_EQ(sweep.skipped[4], std::string(100, 'e') + odd);
  EXPECT_EQ(sweep.skipped[5], "x\\n# Injected" + odd);
  for (const std::string& line : sweep.skipped) EXPECT_EQ(line.find("SECRET_TOKEN"), std::string::npos) << line;
}

// A table's memory is bounded from its text before it is parsed: 8 bytes per value (each takes 2 bytes of
// text or more) and 64 per row (a row's vector and its end offset), so a damaged file of short rows, ~30x its
// size in memory, counts as such against kMaxSweepTableBytes.
TEST(SweepRuns, ATablesMemoryIsBoundedFromItsText) {
  EXPECT_EQ(csv_table_bytes("env_steps,score\n1,2\n"), 4U * 20 + 64U * 3);
  const std::string short_rows = "env_steps\n" + [] {
    std::string rows;
    for (int i = 0; i < 1000; ++i) rows += "0\n";
    return rows;
  }();
  const CsvTable table = parse_csv_numbers(short_rows, "p.csv");
  const std::uintmax_t used = table.rows.size() * (sizeof(std::vector<double>) + 16 + sizeof(double)) +
                              table.row_ends.size() * sizeof(std::size_t);
  EXPECT_GE(csv_table_bytes(short_rows), used);
  EXPECT_LT(kMaxSweepProgressBytes * 4, kMaxSweepTableBytes);  // valid tables of long rows fit both bounds
}

// The bounds hold before anything is read, and what was found before a refusal is still said.
TEST(SweepRuns, TooManyRunsOrProgressBytesAreRefusedAfterNamingWhatWasFound) {
  ScratchDir dir;
  const std::string root = dir.file("sweep");
  add_run(root, "arena", "a2c", 1, 1, "1", "ppo");  // damaged: a ppo run under a2c/
  for (int seed = 1; seed <= 5; ++seed) {
    add_run(root, "arena", "dqn", seed, 1, "1");
    fs::resize_file(fmt::format("{}/arena/dqn/seed{}/progress.csv", root, seed), 60 << 20);  // sparse
  }
  std::vector<std::string> told;
  const auto tell = [&](const std::string& s) { told.push_back(s); };
  try {
    read_sweep_runs(root, tell);
    ADD_FAILURE() << "five 60 MiB progress files were read";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find(": its progress.csv files exceed 268 MB in all"), std::string::npos)
        << e.what();
  }
  // The misplaced run, then the four padded progress files read before the fifth broke the budget (their NUL
  // bytes make them damaged too).
  ASSERT_EQ(told.size(), 5U);
  EXPECT_EQ(told[0].rfind("arena/a2c/seed1: ", 0), 0U) << told[0];
  EXPECT_EQ(told[4].rfind("arena/dqn/seed4: " + root + "/arena/dqn/seed4/progress.csv:4: ", 0), 0U) << told[4];

  const std::string many = dir.file("many");
  for (std::size_t seed = 0; seed <= kMaxSweepCells; ++seed) {
    fs::create_directories(fmt::format("{}/cartpole/ppo/seed{}", many, seed));
    write_text(fmt::format("{}/cartpole/ppo/seed{}/config.yaml", many, seed), "");
  }
  try {
    read_sweep_runs(many);
    ADD_FAILURE() << "more than kMaxSweepCells runs were read";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find(fmt::format(": holds more than {} runs", kMaxSweepCells)), std::string::npos)
        << e.what();
  }
}

TEST(SweepRuns, LastFiniteValueSkipsTrailingNansAndMissingColumns) {
  CsvTable table;
  table.columns = {"env_steps", "score_mean"};
  table.rows = {{1, 2.5}, {2, std::nan("")}};
  EXPECT_EQ(last_finite_value(table, "score_mean"), 2.5);
  EXPECT_TRUE(std::isnan(last_finite_value(table, "kills_mean")));
  table.rows.clear();
  EXPECT_TRUE(std::isnan(last_finite_value(table, "score_mean")));
}

}  // namespace
}  // namespace ivrl
