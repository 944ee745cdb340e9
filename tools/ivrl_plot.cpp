// ivrl-plot: the paper's figure types from one or more run directories, drawn by gnuplot (pngcairo):
//   --metric score    the scenario score (score_mean, last 100 episodes) per algorithm, the mean over the
//                     runs (seeds) of each algorithm with a band of ± one standard deviation;
//   --metric innate   the paper's own y-axis: 100 × the moving mean of the per-episode innate return;
//   --metric needs    the needs-weight trajectories per utility, one panel per algorithm.
// Runs are grouped by the algo in their config.yaml; rows are aligned on the first run's env_steps.
// gnuplot runs without a shell and without temporary files: the script (data inline as datablocks) goes to
// its stdin and the PNG comes back on its stdout, then is written atomically to --out.

#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "agents/train_config.h"
#include "core/config.h"
#include "core/csv_reader.h"
#include "core/files.h"
#include "core/sweep_runs.h"
#include "core/text.h"
#include "tools/cli.h"
#include "tools/gnuplot.h"

namespace {

using namespace ivrl;
namespace fs = std::filesystem;

/// One run's progress.csv.
struct Curve {
  CsvTable table;

  /// The value of `col` in the last row at or before `steps` (the first row if none).
  double at(std::int64_t steps, int col) const {
    const std::vector<double>* row = table.row_at_or_before(static_cast<double>(steps));
    return (row ? *row : table.rows.front())[static_cast<std::size_t>(col)];
  }
};

Curve read_curve(const std::string& run) {
  const std::string path = (fs::path(run) / "progress.csv").string();
  if (!fs::exists(path)) throw UsageError(fmt::format("{}: no progress.csv; is {} a run directory?", path, run));
  Curve curve{read_csv_numbers(path, kMaxRunProgressBytes)};  // what ivrl-report reads of one run
  check_progress(curve.table, run);  // env_steps increasing and within 1e15, scores of a sane magnitude
  if (curve.table.rows.empty()) throw UsageError(fmt::format("{}: holds no rows yet", path));
  return curve;
}

std::string algo_of(const std::string& run) {
  agents::TrainConfig config;
  ConfigSchema schema;
  config.describe(schema);
  load_yaml_file((fs::path(run) / "config.yaml").string(), schema);
  return config.algo;
}

struct Group {
  std::string algo;
  std::vector<Curve> runs;
};

/// A gnuplot datablock named `name`: steps, then per series its mean and std over the group's runs. Throws
/// UsageError when a series has no finite value at all (nothing to draw).
std::string datablock(const std::string& name, const Group& group, const std::vector<std::string>& series,
                      double scale) {
  const Curve& first = group.runs.front();
  std::string text = fmt::format("${} << EOD\n", name);
  std::vector<bool> finite(series.size(), false);
  for (const auto& row : first.table.rows) {
    const auto steps = static_cast<std::int64_t>(row[0]);
    text += fmt::format("{}", steps);
    for (std::size_t s = 0; s < series.size(); ++s) {
      double sum = 0;
      double sq = 0;
      for (const Curve& run : group.runs) {
        const int col = run.table.column(series[s]);
        if (col < 0) {
          throw UsageError(fmt::format("a {} run has no column '{}' in its progress.csv", group.algo, series[s]));
        }
        const double v = scale * run.at(steps, col);
        sum += v;
        sq += v * v;
      }
      const double n = static_cast<double>(group.runs.size());
      const double mean = sum / n;
      const double std = std::sqrt(std::max(0.0, sq / n - mean * mean));
      if (std::isfinite(mean)) {
        finite[s] = true;
        text += fmt::format(" {} {}", mean, std::isfinite(std) ? std : 0.0);
      } else {
        text += " NaN NaN";  // gnuplot leaves the point out
      }
    }
    text += "\n";
  }
  for (std::size_t s = 0; s < series.size(); ++s) {
    if (!finite[s]) {
      throw UsageError(fmt::format("the {} runs have no finite '{}' value yet (no episode has ended?); nothing to plot",
                                   group.algo, series[s]));
    }
  }
  return text + "EOD\n";
}

/// The gnuplot script drawing `metric` for `groups`; the data go inline as datablocks, the PNG to stdout.
std::string plot_script(const std::map<std::string, Group>& groups, const std::string& metric, const std::string& title,
                        const std::vector<std::string>& needs) {
  std::string script = "set terminal pngcairo size 1000,560 noenhanced font 'DejaVu Sans,11'\nset output\n";
  script += "set key top left\nset grid\nset xlabel 'agent steps'\n";
  int index = 0;
  if (metric == "needs") {
    for (const auto& [algo, group] : groups) script += datablock(fmt::format("d{}", index++), group, needs, 1.0);
    const int n = static_cast<int>(groups.size());
    script += fmt::format("set multiplot layout 1,{} title {}\nset yrange [0:1]\nset ylabel 'needs weight'\n", n,
                          tools::gnuplot_quoted(title.empty() ? "needs weights per utility" : title));
    index = 0;
    for (const auto& [algo, group] : groups) {
      script += fmt::format("set title {}\nplot ",
                            tools::gnuplot_quoted(fmt::format("{} ({} runs)", algo, group.runs.size())));
      for (std::size_t k = 0; k < needs.size(); ++k) {
        script += fmt::format("{}$d{} using 1:{} with lines lw 2 title {}", k > 0 ? ", " : "", index, 2 + 2 * k,
                              tools::gnuplot_quoted(needs[k].substr(6)));
      }
      script += "\n";
      ++index;
    }
    return script + "unset multiplot\n";
  }
  const bool innate = metric == "innate";
  const std::string column = innate ? "innate_return_mean" : "score_mean";
  for (const auto& [algo, group] : groups) {
    script += datablock(fmt::format("d{}", index++), group, {column}, innate ? 100.0 : 1.0);
  }
  script += fmt::format("set title {}\nset ylabel {}\nset style fill transparent solid 0.2 noborder\nplot ",
                        tools::gnuplot_quoted(title.empty() ? (innate ? "innate return" : "scenario score") : title),
                        tools::gnuplot_quoted(innate ? "100 x moving mean of the innate return (last 100 episodes)"
                                                     : "score, mean of the last 100 episodes"));
  index = 0;
  for (const auto& [algo, group] : groups) {
    const int colour = index + 1;
    script += fmt::format(
        "{}$d{} using 1:($2-$3):($2+$3) with filledcurves lc {} notitle, $d{} using 1:2 with lines lw 2 lc {} title {}",
        index > 0 ? ", " : "", index, colour, index, colour,
        tools::gnuplot_quoted(fmt::format("{} ({} runs)", algo, group.runs.size())));
    ++index;
  }
  return script + "\n";
}

int plot(const std::vector<std::string>& runs, const std::string& out, const std::string& metric,
         const std::string& title) {
  check_output_path(out, "--out");
  std::vector<std::string> inputs;
  for (const std::string& run : runs) {
    for (const char* file : {"progress.csv", "config.yaml"}) inputs.push_back((fs::path(run) / file).string());
  }
  check_not_an_input(out, "--out", inputs);
  for (std::size_t i = 0; i < runs.size(); ++i) {  // a run given twice would count as two seeds in the bands
    for (std::size_t j = 0; j < i; ++j) {
      std::error_code error;
      if (fs::equivalent(runs[i], runs[j], error)) {
        throw UsageError(fmt::format("{}: is given twice; give each run once", printable(runs[i])));
      }
    }
  }
  std::map<std::string, Group> groups;
  for (const std::string& run : runs) {
    Curve curve = read_curve(run);
    const std::string algo = algo_of(run);
    Group& g = groups[algo];
    g.algo = algo;
    g.runs.push_back(std::move(curve));
  }
  const Curve& first = groups.begin()->second.runs.front();
  // The needs weights are the needs_<utility> columns; needs_loss is an actor-critic metric.
  std::vector<std::string> needs;
  for (const std::string& c : first.table.columns) {
    if (c.rfind("needs_", 0) == 0 && c != "needs_loss") needs.push_back(c);
  }
  if (metric == "needs" && needs.empty()) {
    throw UsageError(fmt::format("{}: progress.csv has no needs_<utility> columns", runs.front()));
  }

  // No shell, no script or data file: the script goes to gnuplot's stdin, the PNG comes back on its stdout.
  tools::render_gnuplot_png(plot_script(groups, metric, title, needs), out);
  std::vector<std::string> utilities;
  for (const std::string& n : needs) utilities.push_back(n.substr(6));
  fmt::print("plot: {} ({}{}, {} runs in {} groups)\n", out, metric,
             metric == "needs" ? fmt::format(": {}", fmt::join(utilities, ", ")) : std::string(), runs.size(),
             groups.size());
  return kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) {
  return ivrl::tools::run_tool("ivrl-plot", [&] {
    CLI::App app("ivrl-plot: the paper's figures from run directories (gnuplot)", "ivrl-plot");
    std::vector<std::string> runs;
    std::string out, metric = "score", title;
    app.add_option("runs", runs, "run directories (grouped by their algo; seeds form the band)")->required();
    app.add_option("--out", out, "the PNG to write")->required();
    app.add_option("--metric", metric, "score (default), innate (the paper's 100 x innate return) or needs")
        ->check(CLI::IsMember({"score", "innate", "needs"}));
    app.add_option("--title", title, "the figure's title");
    if (const int code = ivrl::tools::parse_command_line(app, argc, argv); code >= 0) return code;
    return plot(runs, out, metric, title);
  });
}
