// Collecting a sweep: the per-run table, the per-grid-point summary, and the thesis-style plots
// (fig. 3.3–3.5: a metric against time, one panel per (area, range), one line per team size).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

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
  for (PointStats& point : points) {
    const auto n = static_cast<double>(point.runs.size());
    for (std::size_t k = 0; k < std::size(kStatNames); ++k) {
      double sum = 0, sum_sq = 0;
      for (const Collected* c : point.runs) sum += c->stats[k];
      const double mean = point.runs.empty() ? std::nan("") : sum / n;
      for (const Collected* c : point.runs) sum_sq += std::pow(c->stats[k] - mean, 2);
      point.mean.push_back(mean);
      point.spread.push_back(point.runs.size() > 1 ? std::sqrt(sum_sq / (n - 1)) : point.runs.empty() ? std::nan("") : 0.0);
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

// One line: the mean over its runs of the metric at each sample time.
report::Series mean_curve(const std::vector<const Collected*>& group, const std::string& metric, std::string label) {
  report::Series s{std::move(label), {}, {}, ""};
  std::size_t samples = group.front()->metrics.size();
  for (const Collected* c : group) samples = std::min(samples, c->metrics.size());
  for (std::size_t k : report::thinned_indices(samples, 300)) {
    double sum = 0;
    for (const Collected* c : group) sum += metric_value(c->metrics[k], metric);
    s.x.push_back(group.front()->metrics[k].t_s);
    s.y.push_back(sum / static_cast<double>(group.size()));
  }
  return s;
}

std::string metric_figure(const SweepPlan& plan, const std::vector<Collected>& runs, const std::string& metric) {
  const std::size_t line_axis = plan.axis_index(plan.line_key);
  std::vector<std::size_t> panel_axes;
  for (const std::string& key : plan.panel_keys) panel_axes.push_back(plan.axis_index(key));
  const std::size_t rows = panel_axes.size() > 0 ? plan.axes[panel_axes[0]].values.size() : 1;
  const std::size_t cols = panel_axes.size() > 1 ? plan.axes[panel_axes[1]].values.size() : 1;
  const double w = 330, h = 240;
  report::SvgDocument doc(w * static_cast<double>(cols), h * static_cast<double>(rows) + 30);
  doc.text(w * static_cast<double>(cols) / 2, 20,
           metric + " against time, mean over " + std::to_string(plan.seeds.size()) + " seeds", 15, "middle");
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < cols; ++c) {
      report::Chart chart{"", "t [s]", metric, {}};
      for (std::size_t k = 0; k < panel_axes.size(); ++k) {
        const SweepAxis& axis = plan.axes[panel_axes[k]];
        append(chart.title, k ? ", " : "", axis.key, " = ", axis.values[k == 0 ? r : c]);
      }
      // Group the panel's runs by their line value; other axes, if any, are averaged over.
      std::map<std::size_t, std::vector<const Collected*>> lines;
      for (const Collected& run : runs) {
        bool in_panel = true;
        for (std::size_t k = 0; k < panel_axes.size(); ++k)
          in_panel = in_panel && run.run.values[panel_axes[k]] == plan.axes[panel_axes[k]].values[k == 0 ? r : c];
        if (!in_panel) continue;
        std::size_t line = 0;
        if (line_axis < plan.axes.size())
          while (plan.axes[line_axis].values[line] != run.run.values[line_axis]) ++line;
        lines[line].push_back(&run);
      }
      for (const auto& [line, group] : lines)
        chart.series.push_back(mean_curve(group, metric, line_axis < plan.axes.size()
                                                             ? plan.axes[line_axis].key + " = " + plan.axes[line_axis].values[line]
                                                             : ""));
      doc.chart(chart, w * static_cast<double>(c), 30 + h * static_cast<double>(r), w, h);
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
