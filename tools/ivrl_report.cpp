// ivrl-report SWEEP_ROOT --out DIR: the results of a sweep (ivrl-sweep's ROOT/ENV/ALGO[@VARIANT]/seedS run
// directories) as DIR/report.md with PNG figures. Per (env, algo or algo@variant): the final scenario score (the last
// progress row's last-100-episode mean) and the greedy evaluation (eval.json), kills, episode length, health, ammo and
// the share of episodes that reached the goal; across seeds the mean, the interquartile mean and its
// stratified-bootstrap 95% interval (core/score_statistics.h, the rliable recipe), and the probability that each IV
// algorithm improves on its baseline (of the same variant). Figures (gnuplot): score vs agent steps with 95% bands per
// scenario, the paper's 100 x innate return, the needs weights, and a performance profile. The runs are read by
// core/sweep_runs.h (unfinished ones listed, damaged ones named; both left out) and the files written all at once
// through core/staged_output.h.

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/csv_reader.h"
#include "core/error.h"
#include "core/files.h"
#include "core/score_statistics.h"
#include "core/staged_output.h"
#include "core/sweep_grid.h"
#include "core/sweep_runs.h"
#include "core/text.h"
#include "tools/cli.h"
#include "tools/gnuplot.h"
#include "tools/score_references.h"

namespace {

using namespace ivrl;
namespace fs = std::filesystem;

using Run = SweepRun;
using Sweep = SweepRuns;

struct ReportOptions {
  std::string root, out;
  int bootstrap = 10000;
  std::int64_t seed = 0;
};

/// The most points a curve of the figures has (evenly spaced progress rows of its first run, the last kept):
/// each is a bootstrap over the runs.
constexpr std::size_t kMaxCurvePoints = 500;

/// The algorithms in the order the tables list them (a group ALGO@VARIANT by its algorithm); others follow.
int algo_rank(const std::string& group) {
  static const char* const kOrder[] = {"dqn", "double-dqn", "dueling-dqn", "iv-dqn", "a2c", "iv-a2c", "ppo", "iv-ppo"};
  const std::string algo = sweep_algo_of(group);
  for (int i = 0; i < 8; ++i) {
    if (algo == kOrder[i]) return i;
  }
  return 8;
}

std::vector<std::string> ordered_algos(const AlgoRuns& runs) {
  std::vector<std::string> algos;
  for (const auto& [algo, list] : runs) algos.push_back(algo);
  std::stable_sort(algos.begin(), algos.end(),
                   [](const std::string& a, const std::string& b) { return algo_rank(a) < algo_rank(b); });
  return algos;
}

// The utilities whose needs_<utility> columns a run's progress.csv holds (needs_loss is a metric).
std::vector<std::string> needs_columns(const CsvTable& table) {
  std::vector<std::string> names;
  for (const std::string& c : table.columns) {
    if (c.rfind("needs_", 0) == 0 && c != "needs_loss") names.push_back(c);
  }
  return names;
}
/// The sweep's runs; each damaged one is named on stderr as left out. Throws UsageError when none finished.
Sweep read_sweep(const std::string& root) {
  Sweep sweep =
      read_sweep_runs(root, [](const std::string& s) { fmt::print(stderr, "ivrl-report: left out {}\n", s); });
  if (sweep.finished == 0) {
    throw UsageError(
        fmt::format("{}: holds no finished run (ENV/ALGO/seedS with eval.json){}", root,
                    sweep.unfinished.empty() ? "" : fmt::format("; {} unfinished", sweep.unfinished.size())));
  }
  return sweep;
}

/// A metric of every run of a group (non-finite values left out).
std::vector<double> values_of(const std::vector<Run>& runs, const std::function<double(const Run&)>& metric) {
  std::vector<double> values;
  for (const Run& r : runs) {
    const double v = metric(r);
    if (std::isfinite(v)) values.push_back(v);
  }
  return values;
}

double eval_metric(const Run& r, const std::string& name) {
  const auto it = r.eval.find(name);
  return it == r.eval.end() ? std::nan("") : it->second;
}

/// eval.json's `name` of every run of a group that has it.
std::vector<double> eval_values(const std::vector<Run>& runs, const std::string& name) {
  return values_of(runs, [&](const Run& r) { return eval_metric(r, name); });
}

class Report {
 public:
  /// Writes the figures into `figures_dir` (the staging directory of --out).
  Report(const Sweep& sweep, const ReportOptions& options, std::string figures_dir)
      : sweep_(sweep), options_(options), figures_dir_(std::move(figures_dir)) {}

  std::string markdown();
  /// The PNG files markdown() wrote into `figures_dir`.
  const std::vector<std::string>& figures() const { return figures_; }

 private:
  void render(const std::string& script, const std::string& file) {
    tools::render_gnuplot_png(script, (fs::path(figures_dir_) / file).string());
    figures_.push_back(file);
  }
  BootstrapOptions bootstrap(double confidence = 0.95) const {
    return BootstrapOptions{options_.bootstrap, confidence, static_cast<std::uint64_t>(options_.seed)};
  }
  /// "mean · IQM [low, high]" of `values` over the seeds of a group of `runs` runs ("[–]" for one value; "–"
  /// for none; "(k of n runs)" when some runs lack the value).
  std::string summary(const std::vector<double>& values, std::size_t runs) const;
  std::string env_table(const std::string& env, const AlgoRuns& runs) const;
  std::string headline_table() const;
  /// Every group (ALGO or ALGO@VARIANT) of any scenario, in table order; only the IV ones when `iv_only`.
  std::vector<std::string> group_names(bool iv_only) const;
  std::string improvement_table() const;
  std::string needs_table() const;
  std::string curve_figure(const std::string& env, const AlgoRuns& runs, const std::string& column, double scale,
                           const std::string& name, const std::string& ylabel);
  std::string needs_figure(const std::string& env, const AlgoRuns& runs);
  std::string profile_figure();
  std::optional<std::string> datablock(const std::string& name, const std::vector<Run>& runs, int column_of_first,
                                       double scale) const;
  std::map<std::string, TaskScores> normalised_scores() const;
  std::pair<std::vector<std::string>, std::vector<std::string>> referenced_scenarios() const;
  std::string aggregate_table() const;

  const Sweep& sweep_;
  const ReportOptions& options_;
  std::string figures_dir_;
  std::vector<std::string> figures_;  ///< the PNG files written, in order
};

std::string Report::summary(const std::vector<double>& values, std::size_t runs) const {
  if (values.empty()) return "–";
  // Fewer values than runs: some runs lack this one (a missing or non-finite entry); said, not hidden.
  const std::string of = values.size() < runs ? fmt::format(" ({} of {} runs)", values.size(), runs) : "";
  if (values.size() < 2) return fmt::format("{:.2f} · {:.2f} [–]{}", values[0], values[0], of);  // no spread
  const TaskScores table{values};
  const Estimate e = stratified_bootstrap(
      table, [](const TaskScores& t) { return interquartile_mean(flatten(t)); }, bootstrap());
  return fmt::format("{:.2f} · {:.2f} [{:.2f}, {:.2f}]{}", mean_of(values), e.value, e.low, e.high, of);
}

std::string Report::env_table(const std::string& env, const AlgoRuns& runs) const {
  std::string md = fmt::format("### {}\n\n", env);
  md +=
      "| algo | runs | score, last 100 episodes: mean · IQM [95% CI] | greedy score: mean · IQM [95% CI] | kills | "
      "episode tics | final health | final ammo | goal reached |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& algo : ordered_algos(runs)) {
    const std::vector<Run>& list = runs.at(algo);
    const auto mean_eval = [&](const char* name) {
      const std::vector<double> v = eval_values(list, name);
      return v.empty() ? std::string("–") : fmt::format("{:.1f}", mean_of(v));
    };
    const std::vector<double> goal = eval_values(list, "goal_mean");
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", algo, list.size(),
                      summary(values_of(list, [](const Run& r) { return r.train_score; }), list.size()),
                      summary(eval_values(list, "score_mean"), list.size()), mean_eval("kills_mean"),
                      mean_eval("episode_tics_mean"), mean_eval("final_health_mean"), mean_eval("final_ammo_mean"),
                      goal.empty() ? std::string("–") : fmt::format("{:.0f}%", 100 * mean_of(goal)));
  }
  return md + "\n";
}

std::vector<std::string> Report::group_names(bool iv_only) const {
  AlgoRuns groups;
  for (const auto& [env, runs] : sweep_.envs) {
    for (const auto& [group, list] : runs) {
      if (!iv_only || group.rfind("iv-", 0) == 0) groups[group];
    }
  }
  return ordered_algos(groups);
}

std::string Report::headline_table() const {
  std::string md =
      "## Headline: greedy score by scenario\n\nThe mean over seeds of the final greedy evaluation "
      "(runs in brackets).\n\n| algo |";
  std::string rule = "|---|";
  for (const auto& [env, runs] : sweep_.envs) {
    md += fmt::format(" {} |", env);
    rule += "---|";
  }
  md += "\n" + rule + "\n";
  for (const std::string& group : group_names(false)) {
    md += fmt::format("| {} |", group);
    for (const auto& [env, runs] : sweep_.envs) {
      const auto it = runs.find(group);
      const std::vector<double> v = it == runs.end() ? std::vector<double>{} : eval_values(it->second, "score_mean");
      md += v.empty() ? std::string(" – |") : fmt::format(" {:.2f} ({}) |", mean_of(v), v.size());
    }
    md += "\n";
  }
  return md + "\n";
}

std::string Report::needs_table() const {
  std::string md;
  for (const auto& [env, runs] : sweep_.envs) {
    for (const std::string& algo : ordered_algos(runs)) {
      if (algo.rfind("iv-", 0) != 0) continue;
      const std::vector<Run>& list = runs.at(algo);
      const std::vector<std::string> needs = needs_columns(list.front().progress);
      if (needs.empty()) continue;
      std::string cells;
      std::string top;
      double best = -1;
      int runs_on_top = 0;
      for (const std::string& n : needs) {
        const std::vector<double> v = values_of(list, [&](const Run& r) { return last_finite_value(r.progress, n); });
        if (v.empty()) {  // no run logged a finite weight for it
          cells += fmt::format(" {}=–", n.substr(6));
          continue;
        }
        const double m = mean_of(v);
        cells += fmt::format(" {}={:.2f}", n.substr(6), m);
        if (m > best) {
          best = m;
          top = n.substr(6);
        }
      }
      for (const Run& r : list) {
        std::string run_top;
        double run_best = -1;
        for (const std::string& n : needs) {
          const double v = last_finite_value(r.progress, n);
          if (v > run_best) {
            run_best = v;
            run_top = n.substr(6);
          }
        }
        if (!top.empty() && run_top == top) ++runs_on_top;
      }
      if (top.empty()) {  // no finite weight anywhere: nothing to name, nothing to agree on
        md += fmt::format("| {} | {} | {} |{} | – | – |\n", env, algo, list.size(), cells);
        continue;
      }
      md += fmt::format("| {} | {} | {} |{} | {} | {} of {} |\n", env, algo, list.size(), cells, top, runs_on_top,
                        list.size());
    }
  }
  if (md.empty()) return "";
  return "## Where the needs weights go\n\nThe needs weights of the last progress row, the mean over seeds, and the "
         "utility with the largest mean weight (with how many runs put their own largest weight there).\n\n"
         "| scenario | algo | runs | final needs weights | largest | runs agreeing |\n|---|---|---|---|---|---|\n" +
         md + "\n";
}

std::string Report::improvement_table() const {
  std::string md;
  for (const std::string& iv : group_names(true)) {  // IV-ALGO[@VARIANT] against ALGO[@VARIANT]
    const std::string base = iv.substr(3);
    TaskScores x, y;
    std::vector<std::string> envs;
    for (const auto& [env, runs] : sweep_.envs) {
      if (runs.count(iv) == 0 || runs.count(base) == 0) continue;
      std::vector<double> a = eval_values(runs.at(iv), "score_mean");
      std::vector<double> b = eval_values(runs.at(base), "score_mean");
      if (a.empty() || b.empty()) continue;
      x.push_back(std::move(a));
      y.push_back(std::move(b));
      envs.push_back(env);
    }
    if (envs.empty()) continue;
    for (std::size_t t = 0; t <= envs.size(); ++t) {
      if (t == envs.size() && envs.size() < 2) break;
      const TaskScores tx = t < envs.size() ? TaskScores{x[t]} : x;
      const TaskScores ty = t < envs.size() ? TaskScores{y[t]} : y;
      const Estimate e = stratified_bootstrap(tx, ty, probability_of_improvement, bootstrap());
      md += fmt::format("| {} vs {} | {} | {:.2f} [{:.2f}, {:.2f}] | {} × {} |\n", iv, base,
                        t < envs.size() ? envs[t] : fmt::format("all {} scenarios", envs.size()), e.value, e.low,
                        e.high, flatten(tx).size(), flatten(ty).size());
    }
  }
  if (md.empty()) return "";
  return "## Do the innate values help?\n\nP(IV > baseline): the probability that a run of the IV algorithm gets a "
         "higher greedy score than a run of its baseline (Mann-Whitney, ties count half; over several scenarios, "
         "the mean over them), with a stratified-bootstrap 95% interval. 0.5 is no difference; an interval above "
         "0.5 is an improvement at that confidence.\n\n| pair | scenario | P(IV > baseline) [95% CI] | runs |\n"
         "|---|---|---|---|\n" +
         md + "\n";
}

// steps, then per step the mean over the runs of `column` and the bootstrap 95% interval of that mean;
// nothing when no step has a finite value (no episode ended yet).
std::optional<std::string> Report::datablock(const std::string& name, const std::vector<Run>& runs, int column_of_first,
                                             double scale) const {
  const std::string& column = runs.front().progress.columns[static_cast<std::size_t>(column_of_first)];
  std::string text = fmt::format("${} << EOD\n", name);
  bool any = false;
  const std::vector<std::vector<double>>& rows = runs.front().progress.rows;
  const std::size_t points = std::min(rows.size(), kMaxCurvePoints);
  for (std::size_t p = 0; p < points; ++p) {
    const std::vector<double>& row = rows[points == 1 ? rows.size() - 1 : p * (rows.size() - 1) / (points - 1)];
    std::vector<double> values;
    for (const Run& r : runs) {
      const int col = r.progress.column(column);
      if (col < 0) continue;
      const std::vector<double>* at = r.progress.row_at_or_before(row[0]);  // at or before the first run's step
      if (at == nullptr) continue;
      const double v = scale * (*at)[static_cast<std::size_t>(col)];
      if (std::isfinite(v)) values.push_back(v);
    }
    if (values.empty()) continue;
    const Estimate e = stratified_bootstrap(
        TaskScores{values}, [](const TaskScores& t) { return mean_of(flatten(t)); },
        BootstrapOptions{std::min(options_.bootstrap, 1000), 0.95, static_cast<std::uint64_t>(options_.seed)});
    text += fmt::format("{} {} {} {}\n", static_cast<std::int64_t>(row[0]), e.value, e.low, e.high);
    any = true;
  }
  if (!any) return std::nullopt;
  return text + "EOD\n";
}

std::string Report::curve_figure(const std::string& env, const AlgoRuns& runs, const std::string& column, double scale,
                                 const std::string& name, const std::string& ylabel) {
  std::string script =
      "set terminal pngcairo size 1000,560 noenhanced font 'DejaVu Sans,11'\nset output\nset key top left\nset "
      "grid\nset xlabel 'agent steps'\nset style fill transparent solid 0.2 noborder\n";
  std::string plot;
  int index = 0;
  for (const std::string& algo : ordered_algos(runs)) {
    const std::vector<Run>& list = runs.at(algo);
    const int col = list.front().progress.column(column);
    if (col < 0) continue;
    const std::optional<std::string> data = datablock(fmt::format("d{}", index), list, col, scale);
    if (!data) continue;  // no episode has ended in these runs
    script += *data;
    plot +=
        fmt::format("{}$d{} using 1:3:4 with filledcurves lc {} notitle, $d{} using 1:2 with lines lw 2 lc {} title {}",
                    plot.empty() ? "" : ", ", index, index + 1, index, index + 1,
                    tools::gnuplot_quoted(fmt::format("{} ({} runs)", algo, list.size())));
    ++index;
  }
  if (plot.empty()) return "";
  script +=
      fmt::format("set title {}\nset ylabel {}\nplot {}\n", tools::gnuplot_quoted(fmt::format("{}: {}", env, ylabel)),
                  tools::gnuplot_quoted(ylabel + " (mean over runs, 95% band)"), plot);
  const std::string file = fmt::format("{}_{}.png", name, env);
  render(script, file);
  return fmt::format("![{} on {}]({})\n\n", ylabel, env, file);
}

std::string Report::needs_figure(const std::string& env, const AlgoRuns& runs) {
  std::vector<std::string> algos;
  for (const std::string& algo : ordered_algos(runs)) {
    if (algo.rfind("iv-", 0) == 0) algos.push_back(algo);
  }
  if (algos.empty()) return "";
  std::string script =
      "set terminal pngcairo size 1000,560 noenhanced font 'DejaVu Sans,11'\nset output\nset key "
      "top left\nset grid\nset xlabel 'agent steps'\nset yrange [0:1]\nset ylabel 'needs weight'\n";
  std::string panels;
  int index = 0;
  for (const std::string& algo : algos) {
    const std::vector<Run>& list = runs.at(algo);
    std::string plot;
    for (const std::string& name : needs_columns(list.front().progress)) {
      const std::optional<std::string> data =
          datablock(fmt::format("d{}", index), list, list.front().progress.column(name), 1.0);
      if (!data) continue;
      script += *data;
      plot += fmt::format("{}$d{} using 1:2 with lines lw 2 title {}", plot.empty() ? "" : ", ", index,
                          tools::gnuplot_quoted(name.substr(6)));
      ++index;
    }
    if (!plot.empty()) {
      panels += fmt::format("set title {}\nplot {}\n",
                            tools::gnuplot_quoted(fmt::format("{} on {} ({} runs)", algo, env, list.size())), plot);
    }
  }
  if (panels.empty()) return "";
  script += fmt::format("set multiplot layout 1,{}\n{}unset multiplot\n", algos.size(), panels);
  const std::string file = fmt::format("needs_{}.png", env);
  render(script, file);
  return fmt::format("![needs weights on {}]({})\n\n", env, file);
}

// "ENV random R, target T" for each of `envs` (all with a reference).
std::string reference_list(const std::vector<std::string>& envs) {
  std::string list;
  for (const std::string& env : envs) {
    const tools::ScoreReference ref = *tools::score_reference(env);
    list += fmt::format("{}{}: random {:g}, target {:g}", list.empty() ? "" : "; ", env, ref.random, ref.target);
  }
  return list;
}

// Per algorithm, its greedy scores normalised per scenario by fixed references, (s − random) / (target − random)
// (tools/score_references.h); scenarios without a reference are left out.
std::map<std::string, TaskScores> Report::normalised_scores() const {
  std::map<std::string, TaskScores> by_algo;
  for (const auto& [env, runs] : sweep_.envs) {
    const std::optional<tools::ScoreReference> ref = tools::score_reference(env);
    if (!ref) continue;
    for (const auto& [algo, list] : runs) {
      std::vector<double> normalised;
      for (const double v : eval_values(list, "score_mean")) {
        normalised.push_back((v - ref->random) / (ref->target - ref->random));
      }
      if (!normalised.empty()) by_algo[algo].push_back(std::move(normalised));
    }
  }
  return by_algo;
}

/// The scenarios of the sweep that have a fixed reference, and those that do not.
std::pair<std::vector<std::string>, std::vector<std::string>> Report::referenced_scenarios() const {
  std::pair<std::vector<std::string>, std::vector<std::string>> split;
  for (const auto& [env, runs] : sweep_.envs) (tools::score_reference(env) ? split.first : split.second).push_back(env);
  return split;
}

std::string Report::aggregate_table() const {
  const auto [referenced, others] = referenced_scenarios();
  if (referenced.size() < 2) return "";
  const std::map<std::string, TaskScores> by_algo = normalised_scores();
  std::vector<std::string> algos;
  for (const auto& [algo, table] : by_algo) algos.push_back(algo);
  std::stable_sort(algos.begin(), algos.end(),
                   [](const std::string& a, const std::string& b) { return algo_rank(a) < algo_rank(b); });
  std::string md;
  for (const std::string& algo : algos) {
    const TaskScores& table = by_algo.at(algo);
    const Estimate e = stratified_bootstrap(
        table, [](const TaskScores& t) { return interquartile_mean(flatten(t)); }, bootstrap());
    const std::string interval = flatten(table).size() < 2 ? "[–]" : fmt::format("[{:.2f}, {:.2f}]", e.low, e.high);
    md += fmt::format("| {} | {} | {} | {:.2f} | {:.2f} {} |\n", algo, table.size(), flatten(table).size(),
                      mean_of(flatten(table)), e.value, interval);
  }
  if (md.empty()) return "";
  std::string left_out;
  for (const std::string& env : others) left_out += (left_out.empty() ? "" : ", ") + env;
  return "### All scenarios\n\nGreedy scores normalised per scenario by fixed references, (score − random play) / "
         "(target − random play): 0 is random play, 1 meets issue 14's target (" +
         reference_list(referenced) +
         "; tools/score_references.h), so adding runs never moves them. The IQM over all runs and scenarios with a "
         "stratified-bootstrap 95% interval (runs resampled within each scenario). Compare rows over the same "
         "scenarios only." +
         (left_out.empty() ? std::string() : " Without a reference, left out: " + left_out + ".") +
         "\n\n| algo | scenarios | runs | mean | IQM [95% CI] |\n|---|---|---|---|---|\n" + md + "\n";
}

std::string Report::profile_figure() {
  const std::map<std::string, TaskScores> by_algo = normalised_scores();
  if (by_algo.empty()) return "";  // no scenario with a reference
  std::vector<double> taus;
  for (int i = 0; i <= 125; ++i) taus.push_back(-0.5 + i / 50.0);
  std::string script =
      "set terminal pngcairo size 1000,560 noenhanced font 'DejaVu Sans,11'\nset output\nset key "
      "bottom left\nset grid\nset xlabel 'normalised greedy score tau (0: random play, 1: the scenario target)'\nset "
      "xrange [-0.5:2]\nset ylabel 'fraction of runs with score > tau'\nset yrange [0:1]\n";
  std::string plot;
  int index = 0;
  for (const auto& [algo, table] : by_algo) {
    const std::vector<double> profile = performance_profile(table, taus);
    script += fmt::format("$d{} << EOD\n", index);
    for (std::size_t i = 0; i < taus.size(); ++i) script += fmt::format("{} {}\n", taus[i], profile[i]);
    script += "EOD\n";
    plot += fmt::format("{}$d{} using 1:2 with steps lw 2 title {}", plot.empty() ? "" : ", ", index,
                        tools::gnuplot_quoted(fmt::format("{} ({} runs)", algo, flatten(table).size())));
    ++index;
  }
  script += "set title 'performance profile over all scenarios'\nplot " + plot + "\n";
  render(script, "profile.png");
  return "![performance profile](profile.png)\n\n";
}

std::string Report::markdown() {
  std::string md = "# Sweep report\n\n";
  md += fmt::format("Regenerate: `ivrl-report {} --out {} --bootstrap {} --seed {}`.\n\n", options_.root, options_.out,
                    options_.bootstrap, options_.seed);
  md += fmt::format("{} finished runs in {} scenarios", sweep_.finished, sweep_.envs.size());
  if (!sweep_.unfinished.empty()) md += fmt::format("; {} unfinished (left out)", sweep_.unfinished.size());
  if (!sweep_.skipped.empty()) md += fmt::format("; {} damaged (left out)", sweep_.skipped.size());
  md +=
      ".\n\nScores are the scenario's native score. \"Last 100 episodes\" is the training score in the run's "
      "last progress row (exploration on); \"greedy\" is the final greedy evaluation (eval.json). Across seeds: "
      "the mean, the interquartile mean (the 25% trimmed mean: floor(n/4) runs cut at each end, as rliable's; with "
      "fewer than 4 runs, the mean) and its 95% percentile interval over ";
  md += fmt::format(
      "{} stratified-bootstrap resamples (seed {}; Agarwal et al. 2021; none for a single run, \"[–]\"). With 3 "
      "runs the interval is the range of the seeds (each resample repeats one seed with probability 1/27 > 2.5%): "
      "read it as a range, not as 95% coverage. Kills, episode tics, health "
      "and ammo are the greedy evaluation's, averaged over seeds.\n\n",
      options_.bootstrap, options_.seed);
  md += headline_table();
  md += "## Scores\n\n";
  for (const auto& [env, runs] : sweep_.envs) md += env_table(env, runs);
  md += aggregate_table();
  md += improvement_table();
  md += needs_table();
  md += "## Figures\n\n";
  for (const auto& [env, runs] : sweep_.envs) {
    md += curve_figure(env, runs, "score_mean", 1.0, "score", "score, last 100 episodes");
    md += curve_figure(env, runs, "innate_return_mean", 100.0, "innate", "100 x innate return");
    md += needs_figure(env, runs);
  }
  md += profile_figure();
  if (!sweep_.unfinished.empty()) {
    md += "## Unfinished runs (left out)\n\n";
    for (const std::string& u : sweep_.unfinished) md += "- " + printable(u) + "\n";
    md += "\n";
  }
  if (!sweep_.skipped.empty()) {
    md += "## Damaged runs (left out)\n\n";
    for (const std::string& s : sweep_.skipped) md += "- " + printable(s) + "\n";
    md += "\n";
  }
  return md;
}

/// --seed's value: a non-negative integer below 2^63, or UsageError.
std::int64_t parse_seed(const std::string& text) {
  std::int64_t seed = -1;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, seed);
  if (error != std::errc() || stop != end || seed < 0) {
    throw UsageError(fmt::format("--seed {}: expected a non-negative integer below 2^63", printable(text)));
  }
  return seed;
}

int report(const ReportOptions& options) {
  if (fs::exists(options.out) && !fs::is_directory(options.out)) {
    throw UsageError(fmt::format("--out {}: exists and is not a directory; choose a directory", options.out));
  }
  const Sweep sweep = read_sweep(options.root);
  fs::create_directories(options.out);
  const StagedOutput staged(options.out, "report");
  Report report(sweep, options, staged.path());
  const std::string md = report.markdown();
  write_file_atomic((fs::path(staged.path()) / "report.md").string(), md);
  std::vector<std::string> files = report.figures();
  files.push_back("report.md");
  staged.publish(files);
  fmt::print("report: {}/report.md ({} finished runs, {} scenarios{})\n", options.out, sweep.finished,
             sweep.envs.size(),
             sweep.unfinished.empty() ? "" : fmt::format(", {} unfinished", sweep.unfinished.size()));
  return kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) {
  return ivrl::tools::run_tool("ivrl-report", [&] {
    CLI::App app("ivrl-report: a sweep's results with IQM, bootstrap intervals and figures", "ivrl-report");
    ReportOptions options;
    app.add_option("root", options.root, "the sweep root (ivrl-sweep --root)")->required();
    app.add_option("--out", options.out, "the directory for report.md and its figures")->required();
    app.add_option("--bootstrap", options.bootstrap, "bootstrap resamples (default 10000)")
        ->check(CLI::Range(100, 1000000));
    std::string seed = "0";
    app.add_option("--seed", seed, "the bootstrap's seed (default 0)");
    if (const int code = ivrl::tools::parse_command_line(app, argc, argv); code >= 0) return code;
    options.seed = parse_seed(seed);
    return report(options);
  });
}
