// ivrl-sweep as a user runs it: a CartPole grid of 2 algos x 2 seeds, run, rerun (skipped), a failing run
// isolated, a SIGKILLed sweep resumed by rerunning it, and bad grids refused before anything is written.

#include <signal.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>

#include "core/child_process.h"
#include "core/csv_reader.h"
#include "core/lock_file.h"
#include "tests/test_support.h"
#include "tests/tools/run_command.h"

namespace ivrl::testing {
namespace {

namespace fs = std::filesystem;

const char* const kCells[] = {"cartpole/a2c/seed1", "cartpole/a2c/seed2", "cartpole/ppo/seed1", "cartpole/ppo/seed2"};

class IvrlSweep : public ToolTest {
 protected:
  IvrlSweep() : ToolTest(IVRL_SWEEP_PATH) {}

  // A grid file of a2c and ppo on CartPole, seeds 1 and 2, `steps` each.
  std::string grid(std::int64_t steps, const std::string& extra = "") {
    const std::string path = dir_.file("grid.yaml");
    write_text(path, "algos: [a2c, ppo]\nenvs: [cartpole]\nseeds: [1, 2]\nsteps: " + std::to_string(steps) +
                         "\nset: [\"eval_episodes=2\", \"log_interval=500\", \"checkpoint_interval=1000\"" + extra +
                         "]\n");
    return path;
  }
  std::string root() const { return dir_.file("sweep"); }
  std::string cell(const char* name) const { return root() + "/" + name; }

  // Checks that a cell's progress.csv never goes back and ends at `steps` or at most one rollout later (an
  // actor-critic run ends on a rollout boundary).
  void expect_trained_to(const char* name, std::int64_t steps) {
    const std::int64_t last = last_logged_step(name);
    EXPECT_GE(last, steps) << name;
    EXPECT_LT(last, steps + 1024) << name;
  }
  // The last env_steps a cell's progress.csv holds, checking that rows never go back.
  std::int64_t last_logged_step(const char* name) {
    const CsvTable table = read_csv_numbers(cell(name) + "/progress.csv");
    double last = -1;
    for (const auto& row : table.rows) {
      EXPECT_GT(row[0], last) << name;
      last = row[0];
    }
    return static_cast<std::int64_t>(last);
  }
};

TEST_F(IvrlSweep, DryRunListsEveryRunWithItsCommandAndWritesNothing) {
  const CommandResult r = run(grid(3000) + " --root " + root() + " --jobs 2 --dry-run");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("4 runs (0 done, 0 to resume, 4 new), 2 at a time"), std::string::npos) << r.out;
  for (const char* c : kCells) EXPECT_NE(r.out.find("--run-dir " + cell(c)), std::string::npos) << c;
  EXPECT_NE(r.out.find("--algo ppo --env=cartpole --steps 3000 --seed 2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--set=eval_episodes=2"), std::string::npos) << r.out;
  // Two at a time share the cores: each run waits passively at OpenMP barriers (unless a policy is set).
  const std::string dry = grid(3000) + " --root " + root() + " --jobs 2 --dry-run";
  const CommandResult unset = run_command("env -u OMP_WAIT_POLICY " + binary_ + " " + dry, dir_);
  EXPECT_NE(unset.out.find("new    OMP_WAIT_POLICY=PASSIVE /"), std::string::npos) << unset.out;
  const CommandResult set = run_command("OMP_WAIT_POLICY=ACTIVE " + binary_ + " " + dry, dir_);
  EXPECT_EQ(set.out.find("OMP_WAIT_POLICY"), std::string::npos) << set.out;
  EXPECT_FALSE(fs::exists(root()));
}

TEST_F(IvrlSweep, ADryRunThatCannotBeWrittenIsOneLineAndExitOne) {
  if (!fs::is_character_file("/dev/full")) GTEST_SKIP() << "no /dev/full here";  // a bare chroot has none
  // 40 seeds list ~9 kB, more than standard output's buffer: the write fails mid-way, not at the final flush.
  const std::string path = dir_.file("big.yaml");
  std::string seeds;
  for (int seed = 1; seed <= 40; ++seed) seeds += (seed == 1 ? "" : ", ") + std::to_string(seed);
  write_text(path, "algos: [a2c]\nenvs: [cartpole]\nseeds: [" + seeds + "]\nsteps: 1000\n");
  ASSERT_GT(run(path + " --root " + root() + " --dry-run").out.size(), 8192U);
  const CommandResult full =
      run_command("{ " + binary_ + " " + path + " --root " + root() + " --dry-run >/dev/full; }", dir_);
  EXPECT_EQ(full.exit_code, 1) << full.err;
  EXPECT_EQ(full.err,
            "ivrl-sweep: error: cannot write to standard output: No space left on device (free some disk space and "
            "rerun)\n");
  EXPECT_FALSE(fs::exists(root()));
}

TEST_F(IvrlSweep, VariantsGetTheirOwnRunDirectoriesAndTheirOverridesLast) {
  const std::string path = dir_.file("variants.yaml");
  write_text(path,
             "algos: [a2c]\nenvs: [cartpole]\nseeds: [1]\nsteps: 3000\nset: [\"ac.lr=0.001\"]\n"
             "variants:\n  base: []\n  slow: [\"ac.lr=0.0001\", \"ac.ent_coef=0.05\"]\n");
  const CommandResult r = run(path + " --root " + root() + " --dry-run");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("2 runs (0 done, 0 to resume, 2 new)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--run-dir " + cell("cartpole/a2c@base/seed1") + " --set=torch_threads="), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("--set=ac.lr=0.001\n"), std::string::npos) << r.out;  // base: the grid's set only
  EXPECT_NE(r.out.find("--run-dir " + cell("cartpole/a2c@slow/seed1")), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--set=ac.lr=0.001 --set=ac.lr=0.0001 --set=ac.ent_coef=0.05"), std::string::npos) << r.out;
  // A variant's override is resolved before anything runs: a bad one is one line naming the run.
  write_text(path, "algos: [a2c]\nenvs: [cartpole]\nseeds: [1]\nsteps: 3000\nvariants:\n  bad: [\"ac.lr=-1\"]\n");
  const CommandResult bad = run(path + " --root " + root());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("run cartpole/a2c@bad/seed1"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(root()));
}

TEST_F(IvrlSweep, RunsEveryCellInItsOwnRunDirectoryAndARerunSkipsThem) {
  const std::string g = grid(3000);
  const CommandResult r = run(g + " --root " + root() + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  for (const char* c : kCells) {
    EXPECT_TRUE(fs::exists(cell(c) + "/eval.json")) << c;
    EXPECT_TRUE(fs::exists(cell(c) + "/config.yaml")) << c;
    expect_trained_to(c, 3000);
    EXPECT_NE(r.out.find(std::string("done  ") + c), std::string::npos) << r.out;
    // Two jobs on this machine's cores: each job's threads are capped at its share.
    const std::string config = slurp(cell(c) + "/config.yaml");
    EXPECT_NE(config.find("seed: " + std::string(c).substr(std::string(c).size() - 1)), std::string::npos);
  }
  EXPECT_EQ(slurp(root() + "/grid.yaml"), slurp(g));
  EXPECT_NE(r.out.find("4 runs: 4 done, 0 running, 0 failed, 0 waiting"), std::string::npos) << r.out;

  const std::string log_before = slurp(cell(kCells[0]) + ".log");
  const CommandResult again = run(g + " --root " + root() + " --jobs 2 --export " + dir_.file("export"));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("4 runs (4 done, 0 to resume, 0 new)"), std::string::npos) << again.out;
  EXPECT_EQ(slurp(cell(kCells[0]) + ".log"), log_before);  // not started again
  // --export copies the small outputs of every finished run, and only those.
  for (const char* c : kCells) {
    for (const char* name : {"config.yaml", "progress.csv", "eval.json"}) {
      EXPECT_EQ(slurp(dir_.file("export") + "/" + c + "/" + name), slurp(cell(c) + "/" + name)) << c << name;
    }
    EXPECT_FALSE(fs::exists(dir_.file("export") + "/" + c + "/checkpoints")) << c;
  }
  // On a fresh machine (a new root), runs finished in the export are not run again.
  const CommandResult fresh = run(g + " --root " + dir_.file("fresh") + " --export " + dir_.file("export"));
  ASSERT_EQ(fresh.exit_code, 0) << fresh.err;
  EXPECT_NE(fresh.out.find("4 runs (4 done, 0 to resume, 0 new)"), std::string::npos) << fresh.out;
  EXPECT_FALSE(fs::exists(dir_.file("fresh/cartpole"))) << fresh.out;

  // A larger budget continues every run to the new total.
  const CommandResult longer = run(grid(4000) + " --root " + root() + " --jobs 2");
  ASSERT_EQ(longer.exit_code, 0) << longer.err;
  EXPECT_NE(longer.out.find("4 runs (0 done, 4 to resume, 0 new)"), std::string::npos) << longer.out;
  for (const char* c : kCells) expect_trained_to(c, 4000);

  // The same root with other settings is refused before anything runs: a grid never mixes settings.
  expect_bad_input(grid(5000, ", \"ac.lr=0.001\"") + " --root " + root(),
                   "cartpole/a2c/seed1: holds a run made with other settings than the grid's");
  expect_trained_to(kCells[0], 4000);
}

TEST_F(IvrlSweep, AFailingRunIsReportedAndTheOthersFinish) {
  // Something that is not a run directory stands where one run would go: ivrl-train refuses it (exit 2).
  fs::create_directories(cell("cartpole/ppo/seed1"));
  write_text(cell("cartpole/ppo/seed1") + "/notes.txt", "mine\n");
  fs::create_directories(root());
  write_text(root() + "/.ivrl-sweep", "");
  const CommandResult r = run(grid(2000) + " --root " + root() + " --jobs 1");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("failed: cartpole/ppo/seed1: exit 2: ivrl-train: error:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("is not an ivrl run directory"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(cell("cartpole/ppo/seed1") + "/notes.txt"), "mine\n");
  for (const char* c : {"cartpole/a2c/seed1", "cartpole/a2c/seed2", "cartpole/ppo/seed2"}) {
    EXPECT_TRUE(fs::exists(cell(c) + "/eval.json")) << c;
  }
  EXPECT_NE(r.out.find("3 done, 0 running, 1 failed"), std::string::npos) << r.out;
}

TEST_F(IvrlSweep, ASweepKilledWithSigkillResumesWhenRerun) {
  const std::string g = grid(60000);
  const std::string log = dir_.file("first.log");
  {
    ChildProcess sweep = ChildProcess::start({IVRL_SWEEP_PATH, g, "--root", root(), "--jobs", "1"}, log);
    // Kill it once the first run has written a checkpoint and is past it.
    const std::string latest = cell(kCells[0]) + "/checkpoints/latest";
    for (int i = 0; i < 1200 && !fs::exists(latest + "/meta.yaml"); ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    ASSERT_TRUE(fs::exists(latest)) << slurp(log);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    sweep.signal(SIGKILL);
    const ExitStatus exit = sweep.wait();
    EXPECT_EQ(exit.signal, SIGKILL);
  }
  EXPECT_FALSE(fs::exists(cell(kCells[0]) + "/eval.json"));
  // The rerun waits for the orphaned run (SIGTERM from its dead parent) to write latest and exit, then resumes.
  const CommandResult r = run(grid(60000) + " --root " + root() + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("(0 done, 1 to resume, 3 new)"), std::string::npos) << r.out;
  const std::string first_log = slurp(cell(kCells[0]) + ".log");
  EXPECT_NE(first_log.find("interrupted at step"), std::string::npos) << first_log;
  EXPECT_NE(first_log.find("(resuming at step"), std::string::npos) << first_log;
  for (const char* c : kCells) expect_trained_to(c, 60000);
}

TEST_F(IvrlSweep, BadInputIsOneLineAndWritesNothing) {
  write_text(dir_.file("bad-algo.yaml"), "algos: [ppo, dqx]\nenvs: [cartpole]\nseeds: [1]\nsteps: 100\n");
  expect_bad_input(dir_.file("bad-algo.yaml") + " --root " + root(), "bad-algo.yaml: run cartpole/dqx/seed1:");
  write_text(dir_.file("bad-set.yaml"),
             "algos: [ppo]\nenvs: [cartpole]\nseeds: [1]\nsteps: 100\nset: [\"ac.lr=fast\"]\n");
  expect_bad_input(dir_.file("bad-set.yaml") + " --root " + root(), "ac.lr");
  write_text(dir_.file("bad-env.yaml"), "algos: [ppo]\nenvs: [missing/scenario.yaml]\nseeds: [1]\nsteps: 100\n");
  expect_bad_input(dir_.file("bad-env.yaml") + " --root " + root(), "missing/scenario.yaml");
  // An env with a typo, or a scenario file that does not parse, is refused before the good cells run.
  write_text(dir_.file("typo-env.yaml"), "algos: [ppo]\nenvs: [cartpole, defend_the_centre]\nseeds: [1]\nsteps: 100\n");
  expect_bad_input(dir_.file("typo-env.yaml") + " --root " + root(),
                   "typo-env.yaml: run defend_the_centre/ppo/seed1: env 'defend_the_centre' is unknown; did you mean "
                   "'defend_the_center'?");
  write_text(dir_.file("broken.yaml"), "this: is: not a scenario\n");
  write_text(dir_.file("broken-env.yaml"),
             "algos: [ppo]\nenvs: [cartpole, " + dir_.file("broken.yaml") + "]\nseeds: [1]\nsteps: 100\n");
  expect_bad_input(dir_.file("broken-env.yaml") + " --root " + root() + " --dry-run", "broken.yaml:1: YAML syntax");
  write_text(dir_.file("no-steps.yaml"), "algos: [ppo]\nenvs: [cartpole]\nseeds: [1]\n");
  expect_bad_input(dir_.file("no-steps.yaml") + " --root " + root(), "'steps' is missing");
  expect_bad_input(dir_.file("absent.yaml"), "absent.yaml");
  expect_bad_input(grid(100) + " --jobs 0", "--jobs");
  expect_bad_input(grid(100) + " --stop-grace nan", "--stop-grace");  // was accepted: SIGKILL at once
  write_text(dir_.file("a-file"), "x");
  expect_bad_input(grid(100) + " --root " + root() + " --export " + dir_.file("a-file"), "--export");
  // torchrun's variables would make every run wait for ranks that never come.
  testing::expect_bad_input(run_command("WORLD_SIZE=2 RANK=0 " + binary_ + " " + grid(100) + " --root " + root(), dir_),
                            "WORLD_SIZE", "environment variable WORLD_SIZE=2 is set (a torchrun world)");
  // A world of one is harmless, but not with another rank in it: every run would fail its own check.
  testing::expect_bad_input(run_command("WORLD_SIZE=1 RANK=1 " + binary_ + " " + grid(100) + " --root " + root(), dir_),
                            "RANK", "environment variable RANK=1 is set (a torchrun world)");
  testing::expect_bad_input(
      run_command("env -u WORLD_SIZE LOCAL_RANK=3 " + binary_ + " " + grid(100) + " --root " + root(), dir_),
      "LOCAL_RANK", "environment variable LOCAL_RANK=3 is set");
  EXPECT_FALSE(fs::exists(root()));
  // (libgomp warns about it on its own before main: the exit code and ivrl-sweep's line are the sweep's.)
  const CommandResult omp =
      run_command("OMP_WAIT_POLICY=bogus " + binary_ + " " + grid(100) + " --root " + root(), dir_);
  EXPECT_EQ(omp.exit_code, 2) << omp.err;
  EXPECT_NE(omp.err.find("ivrl-sweep: error: environment variable OMP_WAIT_POLICY='bogus'"), std::string::npos)
      << omp.err;
  EXPECT_FALSE(fs::exists(root()));

  // A root that holds someone else's files is refused; so is a root another sweep holds.
  fs::create_directories(root());
  write_text(root() + "/thesis.tex", "x");
  expect_bad_input(grid(100) + " --root " + root(), "is not a sweep root");
  EXPECT_EQ(slurp(root() + "/thesis.tex"), "x");
  const std::string busy = dir_.file("busy");
  fs::create_directories(busy);
  const std::optional<LockFile> other = LockFile::try_lock(busy + "/.ivrl-sweep", "ivrl sweep root", "marker");
  ASSERT_TRUE(other.has_value());
  expect_bad_input(grid(100) + " --root " + busy, "another ivrl-sweep (pid " + std::to_string(::getpid()) + ")");
}

TEST_F(IvrlSweep, WritesOnlyIntoDirectoriesOfItsOwnNeverThroughALink) {
  fs::create_directories(cell("cartpole/ppo"));
  write_text(root() + "/.ivrl-sweep", "");
  const std::string elsewhere = dir_.file("elsewhere");
  fs::create_directories(elsewhere);
  fs::create_directory_symlink(elsewhere, cell("cartpole/ppo/seed1"));
  expect_bad_input(grid(1000) + " --root " + root() + " --dry-run", "cartpole/ppo/seed1: is a symbolic link");
  expect_bad_input(grid(1000) + " --root " + root(), "cartpole/ppo/seed1: is a symbolic link");
  EXPECT_TRUE(fs::is_empty(elsewhere));
  fs::remove(cell("cartpole/ppo/seed1"));
  write_text(cell("cartpole/ppo/seed1"), "x");
  expect_bad_input(grid(1000) + " --root " + root(), "cartpole/ppo/seed1: is not a directory");
  fs::remove(cell("cartpole/ppo/seed1"));
  fs::create_directory_symlink(elsewhere, cell("cartpole/ppo/seed1.log"));
  expect_bad_input(grid(1000) + " --root " + root(), "cartpole/ppo/seed1.log: is a symbolic link");
  fs::remove(cell("cartpole/ppo/seed1.log"));
  fs::remove(cell("cartpole/ppo"));
  fs::create_directory_symlink(elsewhere, cell("cartpole/ppo"));
  expect_bad_input(grid(1000) + " --root " + root(), "cartpole/ppo: is a symbolic link");
  // Refused before the root's grid.yaml or any run was written.
  EXPECT_FALSE(fs::exists(root() + "/grid.yaml"));
  EXPECT_FALSE(fs::exists(cell("cartpole/a2c")));
  EXPECT_TRUE(fs::is_empty(elsewhere));
}

TEST_F(IvrlSweep, AnExportIsNeverOverwrittenByARunWithOtherSettingsOrReplacedOnceFinished) {
  const std::string one = dir_.file("one.yaml");
  write_text(one, "algos: [ppo]\nenvs: [cartpole]\nseeds: [1]\nsteps: 1000\nset: [\"eval_episodes=2\"]\n");
  const std::string exported = dir_.file("export");
  const std::string run_files = exported + "/cartpole/ppo/seed1";
  ASSERT_EQ(run(one + " --root " + root() + " --export " + exported).exit_code, 0);
  // A finished export (here edited, as a committed one may be) is kept as it is, not copied over again.
  const std::string eval = slurp(run_files + "/eval.json") + "\n";
  write_text(run_files + "/eval.json", eval);
  const CommandResult again = run(one + " --root " + root() + " --export " + exported);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(slurp(run_files + "/eval.json"), eval);
  // The same cell finished with other settings on another root: refused, the export untouched.
  const std::string other = dir_.file("other.yaml");
  write_text(other,
             "algos: [ppo]\nenvs: [cartpole]\nseeds: [1]\nsteps: 1000\nset: [\"eval_episodes=2\", "
             "\"ac.lr=0.002\"]\n");
  ASSERT_EQ(run(other + " --root " + dir_.file("other-root")).exit_code, 0);
  const std::string config = slurp(run_files + "/config.yaml");
  expect_bad_input(other + " --root " + dir_.file("other-root") + " --export " + exported,
                   "cartpole/ppo/seed1: holds a run made with other settings than the grid's");
  EXPECT_EQ(slurp(run_files + "/config.yaml"), config);
  EXPECT_EQ(slurp(run_files + "/eval.json"), eval);
}

// Another sweep may export a cell while this one trains it (two grids exporting to one folder): at export
// time a finished export of the same settings is kept as it is, and one of other settings is refused, never
// copied over.
TEST_F(IvrlSweep, AnExportMadeByAnotherSweepMeanwhileIsKeptOrRefusedNotOverwritten) {
  const std::string one = dir_.file("one.yaml");
  write_text(one, "algos: [ppo]\nenvs: [cartpole]\nseeds: [1]\nsteps: 30000\nset: [\"eval_episodes=2\"]\n");
  const std::string exported = dir_.file("export");
  const std::string run_files = exported + "/cartpole/ppo/seed1";
  // Runs the sweep on a new root; once its run has started (its plan is made), puts an export in its way.
  const auto sweep_with_export = [&](const std::string& name, const std::string& eval_episodes) {
    const std::string sweep_root = dir_.file(name);
    fs::remove_all(run_files);  // the plan sees no export
    ChildProcess sweep = ChildProcess::start({IVRL_SWEEP_PATH, one, "--root", sweep_root, "--export", exported},
                                             dir_.file(name + ".log"));
    const std::string config = sweep_root + "/cartpole/ppo/seed1/config.yaml";
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!fs::exists(config) && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    EXPECT_FALSE(sweep.poll().has_value()) << "the run ended before the export was put in its way";
    fs::remove_all(run_files);
    fs::create_directories(run_files);
    std::string settings = slurp(config);
    const std::size_t at = settings.find("eval_episodes: 2");
    EXPECT_NE(at, std::string::npos) << settings;
    if (at != std::string::npos) settings.replace(at, 16, "eval_episodes: " + eval_episodes);
    write_text(run_files + "/config.yaml", settings);
    write_text(run_files + "/progress.csv", "env_steps,score_mean\n30000,1\n");
    write_text(run_files + "/eval.json", "{\"steps\": 30000, \"score_mean\": 1}");
    return sweep.wait();
  };
  const ExitStatus same = sweep_with_export("same", "2");
  EXPECT_TRUE(same.ok()) << slurp(dir_.file("same.log"));
  EXPECT_EQ(slurp(run_files + "/eval.json"), "{\"steps\": 30000, \"score_mean\": 1}");  // kept

  const ExitStatus other = sweep_with_export("other", "3");
  EXPECT_TRUE(other.exited && other.status == 1) << slurp(dir_.file("other.log"));
  EXPECT_NE(slurp(dir_.file("other.log"))
                .find("cartpole/ppo/seed1: export to " + exported + " failed: " + run_files +
                      ": holds a run made with other settings than the grid's"),
            std::string::npos)
      << slurp(dir_.file("other.log"));
  EXPECT_EQ(slurp(run_files + "/eval.json"), "{\"steps\": 30000, \"score_mean\": 1}");
  EXPECT_NE(slurp(run_files + "/config.yaml").find("eval_episodes: 3"), std::string::npos);
}

// Waits up to a minute for `path` to exist; false if it never does.
bool wait_for(const std::string& path) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(fs::symlink_status(path)) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return fs::exists(fs::symlink_status(path));
}

// Files in an export's cell directory that no sweep exported (no config.yaml) are never written over, and an
// export that cannot be written, or that lies inside the root, is refused before any run starts.
TEST_F(IvrlSweep, AnExportDirectoryIsCheckedBeforeAnyRunAndForeignFilesAreKept) {
  const std::string one = dir_.file("one.yaml");
  write_text(one, "algos: [ppo]\nenvs: [cartpole]\nseeds: [1]\nsteps: 1000\nset: [\"eval_episodes=2\"]\n");
  const std::string exported = dir_.file("export");
  fs::create_directories(exported + "/cartpole/ppo/seed1");
  write_text(exported + "/cartpole/ppo/seed1/eval.json", "my results\n");
  expect_bad_input(one + " --root " + root() + " --export " + exported,
                   exported + "/cartpole/ppo/seed1: holds files but no config.yaml");
  EXPECT_EQ(slurp(exported + "/cartpole/ppo/seed1/eval.json"), "my results\n");
  expect_bad_input(one + " --root " + root() + " --export /proc/self/missing/export",
                   "--export /proc/self/missing/export: /proc/self is not a writable directory");
  expect_bad_input(one + " --root " + root() + " --export \"$(printf 'x\\033[2Jy')\"",
                   "--export x\\x1b[2Jy: contains a control character");
  expect_bad_input(one + " --root " + root() + " --export " + root() + "/cartpole", "one lies inside the other");
  expect_bad_input(one + " --root " + exported + "/runs --export " + exported, "one lies inside the other");
  EXPECT_FALSE(fs::exists(root()));
}

// A quote in a path survives --dry-run's command line: pasted into a shell it is one argument, not a command.
TEST_F(IvrlSweep, ADryRunQuotesEveryArgumentForTheShell) {
  const std::string quoted_root = dir_.file("it's");
  const CommandResult r = run(grid(100) + " --root \"" + quoted_root + "\" --dry-run");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::size_t at = r.out.find("--run-dir '");
  ASSERT_NE(at, std::string::npos) << r.out;
  const std::string line = r.out.substr(r.out.rfind('\n', at) + 1, r.out.find('\n', at) - r.out.rfind('\n', at) - 1);
  const std::string cmd = line.substr(line.find(' ') + 1);  // without the state column
  write_text(dir_.file("args.sh"), "printf '%s\\n' " + cmd.substr(cmd.find(" --")) + "\n");
  const CommandResult args = run_command("sh " + dir_.file("args.sh"), dir_);
  EXPECT_NE(args.out.find("\n" + quoted_root + "/cartpole/a2c/seed1\n"), std::string::npos) << args.out << cmd;
}

// A resumed run keeps the threads it started with; a grid that now sets others is refused at the plan, before
// grid.yaml is replaced, rather than failing the run when its turn comes.
TEST_F(IvrlSweep, AGridThatChangesAResumedRunsThreadsIsRefusedAtThePlan) {
  ASSERT_EQ(run(grid(1000) + " --root " + root()).exit_code, 0);
  const std::string stored_grid = slurp(root() + "/grid.yaml");
  expect_bad_input(grid(2000, ", \"torch_threads=2\"") + " --root " + root(),
                   cell(kCells[0]) + ": was started with torch_threads=1 and the grid sets 2");
  EXPECT_EQ(slurp(root() + "/grid.yaml"), stored_grid);
}

// A link put below the root after the plan (for a cell not started yet) keeps that cell from starting, and one
// put below --export before the copy keeps the export from writing through it; the target stays untouched.
TEST_F(IvrlSweep, ALinkPutInAfterThePlanIsNeverWrittenThrough) {
  const std::string victim = dir_.file("victim");
  fs::create_directories(victim);
  const std::string exported = dir_.file("export");
  const std::string log = dir_.file("sweep.log");
  ChildProcess sweep =
      ChildProcess::start({IVRL_SWEEP_PATH, grid(30000), "--root", root(), "--jobs", "1", "--export", exported}, log);
  ASSERT_TRUE(wait_for(cell(kCells[0]) + "/config.yaml")) << slurp(log);
  fs::remove_all(cell("cartpole/ppo"));
  fs::create_directory_symlink(victim, cell("cartpole/ppo"));
  fs::create_directories(exported);
  fs::create_directory_symlink(victim, exported + "/cartpole");
  const ExitStatus exit = sweep.wait();
  EXPECT_TRUE(exit.exited && exit.status == 1) << slurp(log);
  const std::string out = slurp(log);
  EXPECT_NE(out.find("cartpole/ppo/seed1: " + root() + "/cartpole/ppo: is a symbolic link"), std::string::npos) << out;
  EXPECT_NE(
      out.find("cartpole/a2c/seed1: export to " + exported + " failed: " + exported + "/cartpole: is a symbolic link"),
      std::string::npos)
      << out;
  EXPECT_TRUE(fs::is_empty(victim));
}

// A run that does not stop (here SIGSTOPped) is killed once the grace has passed, so a stop always ends the sweep.
TEST_F(IvrlSweep, ARunThatIgnoresTheStopIsKilledAfterTheGrace) {
  const std::string log = dir_.file("sweep.log");
  ChildProcess sweep =
      ChildProcess::start({IVRL_SWEEP_PATH, grid(10000000), "--root", root(), "--jobs", "1", "--stop-grace", "1"}, log);
  ASSERT_TRUE(wait_for(cell(kCells[0]) + "/config.yaml")) << slurp(log);
  std::string holder;
  ASSERT_FALSE(LockFile::try_lock(cell(kCells[0]) + "/.ivrl-run", "x", "marker", &holder).has_value());
  ASSERT_FALSE(holder.empty());
  const pid_t run_pid = static_cast<pid_t>(std::stol(holder));
  ASSERT_EQ(::kill(run_pid, SIGSTOP), 0);
  sweep.signal(SIGTERM);
  const ExitStatus exit = sweep.wait();
  EXPECT_TRUE(exit.exited && exit.status == 130) << slurp(log);
  EXPECT_NE(slurp(log).find("still running 1 s after the stop: cartpole/a2c/seed1; killing (SIGKILL)"),
            std::string::npos)
      << slurp(log);
  EXPECT_NE(::kill(run_pid, 0), 0);  // gone
}

}  // namespace
}  // namespace ivrl::testing
