#include "core/job_pool.h"

#include <signal.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/test_support.h"

namespace ivrl {
namespace {

using ivrl::testing::ScratchDir;
using ivrl::testing::slurp;

JobSpec shell(const std::string& script, const std::string& log) {
  return JobSpec{{"/bin/sh", "-c", script}, log};
}

// Runs the pool to its end, checking the limit at every step; returns every end, in the order they came,
// and appends to `started` (when given) each job index the first time the pool reports it running.
std::vector<JobEnd> drain(JobPool& pool, std::size_t limit, std::vector<std::size_t>* started = nullptr) {
  std::vector<JobEnd> all;
  for (int i = 0; i < 2000 && !pool.finished(); ++i) {
    for (JobEnd& e : pool.step(0.05)) all.push_back(std::move(e));
    EXPECT_LE(pool.running().size(), limit);
    if (started == nullptr) continue;
    for (std::size_t index : pool.running()) {
      if (std::find(started->begin(), started->end(), index) == started->end()) started->push_back(index);
    }
  }
  EXPECT_TRUE(pool.finished());
  return all;
}

TEST(JobPool, RunsAtMostNAtATimeInListOrderAndAFailureStopsNothing) {
  ScratchDir scratch;
  const std::string order = scratch.file("order");
  std::vector<JobSpec> jobs;
  for (int i = 0; i < 5; ++i) {
    // Each job notes its start, and at its end how many jobs were running then (marker files).
    const std::string mark = scratch.file("running-" + std::to_string(i));
    jobs.push_back(shell("echo start " + std::to_string(i) + " >> " + order + "; touch " + mark + "; sleep 0.3; ls " +
                             scratch.file("") + " | grep -c running- >> " + scratch.file("counts") + "; rm " + mark +
                             "; exit " + (i == 1 ? "3" : "0"),
                         scratch.file("log-" + std::to_string(i))));
  }
  JobPool pool(std::move(jobs), 2);
  std::vector<std::size_t> started;
  const std::vector<JobEnd> ends = drain(pool, 2, &started);
  ASSERT_EQ(ends.size(), 5u);
  // The pool starts them in list order; two started together may reach their first line in either order.
  EXPECT_EQ(started, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  std::istringstream text(slurp(order));
  std::vector<std::string> lines;
  for (std::string line; std::getline(text, line);) lines.push_back(line);
  std::sort(lines.begin(), lines.end());
  EXPECT_EQ(lines, (std::vector<std::string>{"start 0", "start 1", "start 2", "start 3", "start 4"}));
  for (const JobEnd& e : ends) {
    EXPECT_EQ(e.ok(), e.index != 1) << e.index;
    if (e.index == 1) {
      EXPECT_EQ(e.exit.status, 3);
    }
  }
  const std::string counts = slurp(scratch.file("counts"));
  EXPECT_EQ(counts.find('3'), std::string::npos) << counts;  // never three at once
  EXPECT_NE(counts.find('2'), std::string::npos) << counts;  // and two did run together
}

TEST(JobPool, AJobThatCannotStartIsReportedAndTheRestRun) {
  ScratchDir scratch;
  std::vector<JobSpec> jobs{JobSpec{{scratch.file("missing")}, scratch.file("log-0")},
                            shell("exit 0", scratch.file("log-1"))};
  JobPool pool(std::move(jobs), 1);
  const std::vector<JobEnd> ends = drain(pool, 1);
  ASSERT_EQ(ends.size(), 2u);
  EXPECT_EQ(ends[0].index, 0u);
  EXPECT_NE(ends[0].start_error.find("cannot run"), std::string::npos) << ends[0].start_error;
  EXPECT_FALSE(ends[0].ok());
  EXPECT_EQ(ends[1].index, 1u);
  EXPECT_TRUE(ends[1].ok());
}

// The check runs when the job's turn comes (after job 0 made its file), not when the pool is made.
TEST(JobPool, AJobsCheckRunsJustBeforeItStartsAndCanKeepItFromStarting) {
  ScratchDir scratch;
  const std::string made = scratch.file("made-by-job-0");
  std::vector<JobSpec> jobs{shell("touch '" + made + "'", scratch.file("log-0")),
                            shell("touch '" + scratch.file("ran-1") + "'", scratch.file("log-1")),
                            shell("exit 0", scratch.file("log-2"))};
  jobs[1].before_start = [&] { return std::filesystem::exists(made) ? made + ": in the way" : ""; };
  jobs[2].before_start = [] { return std::string(); };
  JobPool pool(std::move(jobs), 1);
  const std::vector<JobEnd> ends = drain(pool, 1);
  ASSERT_EQ(ends.size(), 3u);
  EXPECT_TRUE(ends[0].ok());
  EXPECT_EQ(ends[1].start_error, made + ": in the way");
  EXPECT_FALSE(std::filesystem::exists(scratch.file("ran-1")));
  EXPECT_TRUE(ends[2].ok());
}

// A check that throws something other than ivrl's errors (std::filesystem_error, bad_alloc) was not caught:
// the job was lost unreported and the exception unwound the whole sweep.
TEST(JobPool, AnyExceptionFromAJobsCheckIsItsStartErrorAndTheRestRun) {
  ScratchDir scratch;
  std::vector<JobSpec> jobs{shell("exit 0", scratch.file("log-0")), shell("exit 0", scratch.file("log-1"))};
  jobs[0].before_start = []() -> std::string { throw std::runtime_error("status of x: Permission denied"); };
  JobPool pool(std::move(jobs), 1);
  const std::vector<JobEnd> ends = drain(pool, 1);
  ASSERT_EQ(ends.size(), 2u);
  EXPECT_EQ(ends[0].start_error, "status of x: Permission denied");
  EXPECT_TRUE(ends[1].ok());
}

TEST(JobPool, AJobGetsTheVariablesItsSpecSets) {
  ScratchDir scratch;
  JobSpec job = shell("echo \"$IVRL_TEST_A/$HOME\"", scratch.file("log"));
  job.env = {{"IVRL_TEST_A", "set"}, {"HOME", "/replaced"}};
  std::vector<JobSpec> jobs{job};
  JobPool pool(std::move(jobs), 1);
  ASSERT_EQ(drain(pool, 1).size(), 1u);
  EXPECT_EQ(slurp(scratch.file("log")), "set//replaced\n");
}

TEST(JobPool, StopSignalsTheRunningAndStartsNoMore) {
  ScratchDir scratch;
  std::vector<JobSpec> jobs;
  for (int i = 0; i < 3; ++i) jobs.push_back(shell("exec sleep 30", scratch.file("log-" + std::to_string(i))));
  JobPool pool(std::move(jobs), 2);
  EXPECT_TRUE(pool.step(0).empty());
  EXPECT_EQ(pool.running().size(), 2u);
  EXPECT_EQ(pool.waiting(), 1u);
  pool.stop(SIGTERM);
  const std::vector<JobEnd> ends = drain(pool, 2);
  ASSERT_EQ(ends.size(), 2u);
  for (const JobEnd& e : ends) EXPECT_EQ(e.exit.signal, SIGTERM);
  EXPECT_EQ(pool.waiting(), 1u);  // the third never started
}

}  // namespace
}  // namespace ivrl
