// Collecting a sweep: the per-run table, the per-grid-point summary, and the thesis-style plots
// (fig. 3.3–3.5: a metric against time, one panel per (area, range), one line per team size).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>

#include "voroswarm/batch/statistics.hpp"
#include "voroswarm/batch/sweep.hpp"
#include "voroswarm/geometry/number_text.hpp"
#include "voroswarm/report/metrics_csv.hpp"
#include "voroswarm/report/run_folder.hpp"
#include "voroswarm/report/run_output.hpp"
#include "voroswarm/report/svg.hpp"

namespace voroswarm::batch {
namespace {

// Appends every part (GCC 12 warns falsely on chains of `"literal" + string` temporaries).
template <class... Parts>
void append(std::string& out, const Parts&... parts) {
  (out.append(parts), ...);
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string quoted;
  append(quoted, "\"", s, "\"");
  return quoted;
}

std::string number_or_empty(double v) { return std::isfinite(v) ? format_number(v) : ""; }

constexpr const char* kStatNames[] = {"final_H", "final_A", "final_E", "final_cvt_error",
                                      "mean_H", "mean_A", "mean_E", "mean_cvt_error", "convergence_time"};

std::vector<double> stat_values(const RunStats& s) {
  const sim::MetricsSample& f = s.final_sample;
  return {f.H, f.A, f.E.value_or(std::nan("")), f.cvt_error_m, s.mean_H, s.mean_A, s.mean_E, s.mean_cvt_error_m,
          s.convergence_time_s};
}

struct Collected {
  SweepRun run;
  std::vector<sim::MetricsSample> metrics;
  std::vector<double> stats;  ///< stat_values of the run, in kStatNames order
};

double metric_value(const sim::MetricsSample& m, const std::string& name) {
  if (name == "H") return m.H;
  if (name == "A") return m.A;
  if (name == "E") return m.E.value_or(std::nan(""));
  if (name == "sphere_H") return m.sphere_H.value_or(std::nan(""));  // outside the hemisphere phase: a gap
  if (name == "sphere_cvt_error") return m.sphere_cvt_error_m.value_or(std::nan(""));
  return m.cvt_error_m;
}

std::string runs_table(const SweepPlan& plan, const std::vector<Collected>& runs) {
  std::string out = "index";
  for (const SweepAxis& a : plan.axes) append(out, ",", csv_field(a.key));
  out += ",seed";
  for (const char* name : kStatNames) append(out, ",", name);
  out += "\n";
  for (const Collected& c : runs) {
    out += std::to_string(c.run.index);
    for (const std::string& v : c.run.values) append(out, ",", csv_field(v));
    append(out, ",", std::to_string(c.run.seed));
    for (double v : c.stats) append(out, ",", number_or_empty(v));
    out += "\n";
  }
  return out;
}

// Mean and sample standard deviation over the seeds of each grid point's collected runs, per
// statistic (kStatNames order); NaN for a point without runs, spread 0 for a single run.
struct PointStats {
  std::vector<const Collected*> runs;
  std::vector<double> mean, spread;
};

std::vector<PointStats> point_stats(const SweepPlan& plan, const std::vector<Collected>& runs) {
  std::vector<PointStats> points(plan.point_count());
  for (const Collected& c : runs) points[c.run.point].runs.push_back(&c);
  std::vector<double> values;
  for (PointStats& point : points) {
    for (std::size_t k = 0; k < std::size(kStatNames); ++k) {
      values.clear();
      for (const Collected* c : point.runs) values.push_back(c->stats[k]);
      const MeanSpread m = mean_and_spread(values);
      point.mean.push_back(m.mean);
      point.spread.push_back(m.spread);
    }
  }
  return points;
}

std::string points_table(const SweepPlan& plan, const std::vector<PointStats>& points) {
  std::string out = "point";
  for (const SweepAxis& a : plan.axes) append(out, ",", csv_field(a.key));
  out += ",runs";
  for (const char* name : kStatNames) append(out, ",", name, "_mean,", name, "_std");
  out += "\n";
  for (std::size_t p = 0; p < points.size(); ++p) {
    out += std::to_string(p);
    for (const std::string& v : sweep_run(plan, p * plan.seeds.size()).values) append(out, ",", csv_field(v));
    append(out, ",", std::to_string(points[p].runs.size()));
    for (std::size_t k = 0; k < std::size(kStatNames); ++k)
      append(out, ",", number_or_empty(points[p].mean[k]), ",", number_or_empty(points[p].spread[k]));
    out += "\n";
  }
  return out;
}

// How a figure names a grid value: "side 50 m", "range ∞", "8 drones"; keys without words of
// their own read "key = value".
std::string in_words(const std::string& key, const std::string& value) {
  struct Words {
    const char* key;
    const char* before;
    const char* unit;
  };
  static const Words words[] = {
      {"domain.square", "side ", " m"},          {"sensing.range", "range ", " m"},
      {"team.count", "", " drones"},             {"controller.max_speed", "speed cap ", " m/s"},
      {"vehicle.max_speed", "speed cap ", " m/s"}, {"controller.gain", "gain ", ""},
      {"controller.smoothness", "smoothness ", ""}, {"controller.law", "", " law"},
      {"controller.rate", "control at ", " Hz"}, {"radio.range", "radio range ", " m"},
      {"radio.loss", "beacon loss ", ""},        {"radio.latency", "latency ", " s"},
      {"radio.rate", "beacons at ", " Hz"},      {"noise.position", "GPS noise ", " m"},
  };
  const bool infinite = value == ".inf" || value == "inf";
  for (const Words& w : words)
    if (key == w.key) {
      if (infinite && std::string(w.before).starts_with("speed cap")) return "no speed cap";
      return std::string(w.before).append(infinite ? "∞" : value).append(infinite ? "" : w.unit);
    }
  return std::string(key).append(" = ").append(value);
}

// One line: the mean over its runs of the metric at each sample time, and with more than one
// run a band of ± one sample standard deviation.
report::Series mean_curve(const std::vector<const Collected*>& group, const std::string& metric, std::string label) {
  report::Series s;
  s.label = std::move(label);
  std::size_t samples = group.front()->metrics.size();
  for (const Collected* c : group) samples = std::min(samples, c->metrics.size());
  const auto n = static_cast<double>(group.size());
  for (std::size_t k : report::thinned_indices(samples, 300)) {
    double sum = 0, sum_sq = 0;
    for (const Collected* c : group) sum += metric_value(c->metrics[k], metric);
    const double mean = sum / n;
    for (const Collected* c : group) sum_sq += std::pow(metric_value(c->metrics[k], metric) - mean, 2);
    s.x.push_back(group.front()->metrics[k].t_s);
    s.y.push_back(mean);
    if (group.size() > 1) {
      const double std_dev = std::sqrt(sum_sq / (n - 1));
      s.band_lo.push_back(mean - std_dev);
      s.band_hi.push_back(mean + std_dev);
    }
  }
  return s;
}

std::string metric_label(const std::string& metric) {
  if (metric == "H") return "H [φ·m⁴]";
  if (metric == "cvt_error") return "CVT error [m]";
  if (metric == "sphere_H") return "hemisphere H [φ·m⁴]";
  if (metric == "sphere_cvt_error") return "hemisphere E_CVT [m]";
  return metric;
}

// The charts of a figure, row by row: panel (r, c) holds the runs at the r-th value of the
// first panel key and the c-th of the second, one line per value of the line key.
std::vector<std::vector<report::Chart>> panel_charts(const SweepPlan& plan, const std::vector<Collected>& runs,
                                                     const std::string& metric) {
  const std::size_t line_axis = plan.axis_index(plan.line_key);
  const bool has_lines = line_axis < plan.axes.size();
  std::vector<std::size_t> panel_axes;
  for (const std::string& key : plan.panel_keys) panel_axes.push_back(plan.axis_index(key));
  const std::size_t rows = panel_axes.size() > 0 ? plan.axes[panel_axes[0]].values.size() : 1;
  const std::size_t cols = panel_axes.size() > 1 ? plan.axes[panel_axes[1]].values.size() : 1;
  std::vector<std::vector<report::Chart>> charts(rows, std::vector<report::Chart>(cols));
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < cols; ++c) {
      report::Chart& chart = charts[r][c];
      chart.x_label = "t [s]", chart.y_label = metric_label(metric), chart.legend = false;
      for (std::size_t k = 0; k < panel_axes.size(); ++k) {
        const SweepAxis& axis = plan.axes[panel_axes[k]];
        append(chart.title, k ? ", " : "", in_words(axis.key, axis.values[k == 0 ? r : c]));
      }
      // Group the panel's runs by their line value; other axes, if any, are averaged over.
      std::map<std::size_t, std::vector<const Collected*>> lines;
      for (const Collected& run : runs) {
        bool in_panel = true;
        for (std::size_t k = 0; k < panel_axes.size(); ++k)
          in_panel = in_panel && run.run.values[panel_axes[k]] == plan.axes[panel_axes[k]].values[k == 0 ? r : c];
        if (!in_panel) continue;
        std::size_t line = 0;
        if (has_lines)
          while (plan.axes[line_axis].values[line] != run.run.values[line_axis]) ++line;
        lines[line].push_back(&run);
      }
      for (const auto& [line, group] : lines)
        chart.series.push_back(
            mean_curve(group, metric, has_lines ? in_words(plan.line_key, plan.axes[line_axis].values[line]) : ""));
    }
  return charts;
}

std::string metric_figure(const SweepPlan& plan, const std::vector<Collected>& runs, const std::string& metric) {
  std::vector<std::vector<report::Chart>> charts = panel_charts(plan, runs, metric);
  const std::size_t rows = charts.size(), cols = charts.front().size();
  const bool single = rows == 1 && cols == 1;
  // Panels 330 px wide, a figure at least 520 px so that its title and legend fit.
  const double w = single ? 520 : std::max(330.0, 520.0 / static_cast<double>(cols)), h = single ? 340 : 240;
  const double width = w * static_cast<double>(cols);
  // One legend for the figure: every line value, in its colour, dash and marker.
  std::vector<report::Series> legend;
  const std::size_t line_axis = plan.axis_index(plan.line_key);
  if (line_axis < plan.axes.size())
    for (const std::string& v : plan.axes[line_axis].values) legend.push_back(report::Series{in_words(plan.line_key, v), {}, {}, "", {}, {}});
  if (legend.size() == 1) legend.clear();  // one line needs no legend
  const double top = 30 + report::legend_height(legend, width - 40) + 4;
  report::SvgDocument doc(width, top + h * static_cast<double>(rows));
  std::string title = metric_label(metric);
  append(title, " against time, mean", plan.seeds.size() > 1 ? " ± std" : "", " over ", std::to_string(plan.seeds.size()),
         plan.seeds.size() > 1 ? " seeds" : " seed");
  doc.text(width / 2, 20, title, 15, "middle");
  if (!legend.empty()) doc.legend(legend, 20, 26, width - 40);
  for (std::size_t r = 0; r < rows; ++r) {
    // One y-scale per row: the panels of a row compare across the second panel key.
    std::pair<double, double> range{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (const report::Chart& chart : charts[r]) {
      const auto [lo, hi] = report::fitted_y_range(chart);
      range = {std::min(range.first, lo), std::max(range.second, hi)};
    }
    for (std::size_t c = 0; c < cols; ++c) {
      charts[r][c].y_range = range;
      doc.chart(charts[r][c], w * static_cast<double>(c), top + h * static_cast<double>(r), w, h);
    }
  }
  return doc.str();
}

}  // namespace

CollectReport collect_sweep(const SweepPlan& plan, const std::filesystem::path& dir) {
  CollectReport found;
  std::vector<Collected> runs;
  for (std::size_t k = 0; k < plan.run_count(); ++k) {
    const std::filesystem::path run_dir = dir / "runs" / std::to_string(k);
    if (!std::filesystem::is_directory(run_dir)) {
      found.missing.push_back(k);
      continue;
    }
    const SweepRun run = sweep_run(plan, k);
    const std::string difference = report::scenario_difference(run_dir, scenario::to_yaml(sweep_scenario(plan, run)));
    if (!difference.empty())
      throw scenario::ScenarioError("sweep: " + run_dir.string() + " holds a run of another scenario than run " +
                                    std::to_string(k) + " of this sweep (" + difference +
                                    "); run the sweep again with --overwrite, or collect into its own folder");
    if (report::run_status(run_dir) != "complete") {
      found.incomplete.push_back(k);
      continue;
    }
    Collected c{run, report::read_metrics_csv(run_dir / "metrics.csv"), {}};
    c.stats = stat_values(run_stats(c.metrics, plan.convergence_tolerance));
    runs.push_back(std::move(c));
  }
  found.foreign = foreign_run_folders(plan, dir);
  found.collected = runs.size();
  if (runs.empty())
    throw scenario::ScenarioError("sweep: none of the " + std::to_string(plan.run_count()) + " runs in " + (dir / "runs").string() +
                                  " is complete; run them first (or one at a time with --index)");
  report::write_text_file(dir / "runs.csv", runs_table(plan, runs));
  const std::vector<PointStats> points = point_stats(plan, runs);
  report::write_text_file(dir / "points.csv", points_table(plan, points));
  for (std::size_t p = 0; p < points.size(); ++p)  // kStatNames: final_H, final_A, final_E first
    found.points.push_back(PointSummary{sweep_run(plan, p * plan.seeds.size()).values, points[p].runs.size(), points[p].mean[0],
                                        points[p].mean[1], points[p].mean[2]});
  for (const std::string& metric : plan.plot_metrics)
    report::write_text_file(dir / (metric + ".svg"), metric_figure(plan, runs, metric));
  return found;
}

}  // namespace voroswarm::batch
