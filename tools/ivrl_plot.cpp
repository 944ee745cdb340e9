// ivrl-plot: the paper's figure types from one or more run directories, drawn by gnuplot (pngcairo):
//   --metric score    the scenario score (score_mean, last 100 episodes) per algorithm, the mean over the
//                     runs (seeds) of each algorithm with a band of ± one standard deviation;
//   --metric innate   the paper's own y-axis: 100 × the moving mean of the per-episode innate return;
//   --metric needs    the needs-weight trajectories per utility, one panel per algorithm.
// Runs are grouped by the algo in their config.yaml; rows are aligned on the first run's env_steps.

#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "agents/train_config.h"
#include "core/config.h"
#include "core/files.h"
#include "tools/cli.h"

namespace {

using namespace ivrl;
namespace fs = std::filesystem;

/// One run's progress.csv, by column.
struct Curve {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;

  int column(const std::string& name) const {
    const auto it = std::find(columns.begin(), columns.end(), name);
    return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
  }
  /// The value of `col` in the last row at or before `steps` (the first row if none).
  double at(std::int64_t steps, int col) const {
    // Rows are in step order.
    const auto after = std::upper_bound(rows.begin(), rows.end(), static_cast<double>(steps),
                                        [](double s, const std::vector<double>& row) { return s < row[0]; });
    const auto& row = after == rows.begin() ? rows.front() : *(after - 1);
    return row[static_cast<std::size_t>(col)];
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  return fields;
}

Curve read_curve(const std::string& run) {
  const std::string path = (fs::path(run) / "progress.csv").string();
  if (!fs::exists(path)) throw UsageError(fmt::format("{}: no progress.csv; is {} a run directory?", path, run));
  std::istringstream in(read_file(path));
  Curve curve;
  std::string line;
  std::getline(in, line);
  curve.columns = split(line);
  if (curve.columns.empty() || curve.columns[0] != "env_steps") {
    throw UsageError(fmt::format("{}: not a progress.csv (its first column is not env_steps)", path));
  }
  for (int number = 2; std::getline(in, line); ++number) {
    const std::vector<std::string> fields = split(line);
    if (fields.size() != curve.columns.size()) {
      throw UsageError(
          fmt::format("{}:{}: {} fields where the header has {}", path, number, fields.size(), curve.columns.size()));
    }
    std::vector<double> row;
    for (const std::string& f : fields) row.push_back(std::strtod(f.c_str(), nullptr));
    curve.rows.push_back(row);
  }
  if (curve.rows.empty()) throw UsageError(fmt::format("{}: holds no rows yet", path));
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

/// Writes one data file per group: steps, then per series its mean and std over the group's runs.
std::string write_data(const std::string& dir, const Group& group, const std::vector<std::string>& series,
                       double scale) {
  const Curve& first = group.runs.front();
  std::string text;
  for (const auto& row : first.rows) {
    const auto steps = static_cast<std::int64_t>(row[0]);
    text += fmt::format("{}", steps);
    for (const std::string& name : series) {
      double sum = 0;
      double sq = 0;
      for (const Curve& run : group.runs) {
        const int col = run.column(name);
        if (col < 0) throw UsageError(fmt::format("a {} run has no column '{}' in its progress.csv", group.algo, name));
        const double v = scale * run.at(steps, col);
        sum += v;
        sq += v * v;
      }
      const double n = static_cast<double>(group.runs.size());
      const double mean = sum / n;
      text += fmt::format(" {} {}", mean, std::sqrt(std::max(0.0, sq / n - mean * mean)));
    }
    text += "\n";
  }
  const std::string path = fmt::format("{}/{}.dat", dir, group.algo);
  write_file_atomic(path, text);
  return path;
}

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

int plot(const std::vector<std::string>& runs, const std::string& out, const std::string& metric,
         const std::string& title) {
  std::map<std::string, Group> groups;
  for (const std::string& run : runs) {
    Curve curve = read_curve(run);
    const std::string algo = algo_of(run);
    Group& g = groups[algo];
    g.algo = algo;
    g.runs.push_back(std::move(curve));
  }
  const fs::path out_dir = fs::absolute(out).parent_path();
  if (!fs::is_directory(out_dir)) {
    throw UsageError(fmt::format("--out {}: directory {} does not exist", out, out_dir.string()));
  }
  const std::string work = (fs::temp_directory_path() / fmt::format("ivrl-plot-{}", ::getpid())).string();
  fs::create_directories(work);
  const Curve& first = groups.begin()->second.runs.front();
  // The needs weights are the needs_<utility> columns; needs_loss is an actor-critic metric.
  std::vector<std::string> needs;
  for (const std::string& c : first.columns) {
    if (c.rfind("needs_", 0) == 0 && c != "needs_loss") needs.push_back(c);
  }

  std::string script = "set terminal pngcairo size 1000,560 noenhanced font 'DejaVu Sans,11'\n";
  script += fmt::format("set output {}\nset key top left\nset grid\nset xlabel 'agent steps'\n", quoted(out));
  if (metric == "needs") {
    const int n = static_cast<int>(groups.size());
    script += fmt::format("set multiplot layout 1,{} title {}\nset yrange [0:1]\nset ylabel 'needs weight'\n", n,
                          quoted(title.empty() ? "needs weights per utility" : title));
    for (const auto& [algo, group] : groups) {
      const std::string data = write_data(work, group, needs, 1.0);
      script += fmt::format("set title {}\nplot ", quoted(fmt::format("{} ({} runs)", algo, group.runs.size())));
      for (std::size_t k = 0; k < needs.size(); ++k) {
        script += fmt::format("{}{} using 1:{} with lines lw 2 title {}", k > 0 ? ", " : "", quoted(data), 2 + 2 * k,
                              quoted(needs[k].substr(6)));
      }
      script += "\n";
    }
    script += "unset multiplot\n";
  } else {
    const bool innate = metric == "innate";
    const std::string column = innate ? "innate_return_mean" : "score_mean";
    script += fmt::format("set title {}\nset ylabel {}\nset style fill transparent solid 0.2 noborder\nplot ",
                          quoted(title.empty() ? (innate ? "innate return" : "scenario score") : title),
                          quoted(innate ? "100 x moving mean of the innate return (last 100 episodes)"
                                        : "score, mean of the last 100 episodes"));
    int colour = 1;
    for (const auto& [algo, group] : groups) {
      const std::string data = write_data(work, group, {column}, innate ? 100.0 : 1.0);
      script += fmt::format(
          "{}{} using 1:($2-$3):($2+$3) with filledcurves lc {} notitle, {} using 1:2 with lines lw 2 lc {} title {}",
          colour > 1 ? ", " : "", quoted(data), colour, quoted(data), colour,
          quoted(fmt::format("{} ({} runs)", algo, group.runs.size())));
      ++colour;
    }
    script += "\n";
  }
  const std::string script_path = work + "/plot.gp";
  write_file_atomic(script_path, script);
  const int status = std::system(fmt::format("gnuplot {} 2>{}/gnuplot.err", quoted(script_path), quoted(work)).c_str());
  std::string err;
  if (fs::exists(work + "/gnuplot.err")) err = read_file(work + "/gnuplot.err");
  std::error_code ignored;
  fs::remove_all(work, ignored);
  if (status != 0) {
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
      throw Error("gnuplot is not installed; install it with 'apt-get install gnuplot-nox' (scripts/setup.sh does)",
                  kExitFailure);
    }
    throw Error(fmt::format("gnuplot failed: {}", err.substr(0, err.find('\n'))), kExitFailure);
  }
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
