#include "voroswarm/report/metrics_csv.hpp"

#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "voroswarm/geometry/number_text.hpp"
#include "voroswarm/report/internal/csv_fields.hpp"
#include "voroswarm/scenario/scenario.hpp"

namespace voroswarm::report {

namespace {

constexpr const char* kHeader = "t,H,A,E,cvt_error,alive,lag";
constexpr const char* kHemisphereColumns = ",sphere_H,sphere_cvt_error";

std::string optional_number(const std::optional<double>& v) { return v ? format_number(*v) : std::string(); }

}  // namespace

void write_metrics_csv(std::ostream& out, const std::vector<sim::MetricsSample>& metrics, bool hemisphere) {
  out << kHeader << (hemisphere ? kHemisphereColumns : "") << '\n';
  for (const sim::MetricsSample& m : metrics) {
    out << format_number(m.t_s) << ',' << format_number(m.H) << ',' << format_number(m.A) << ',' << optional_number(m.E) << ','
        << format_number(m.cvt_error_m) << ',' << m.alive << ',' << optional_number(m.lag_m);
    if (hemisphere) out << ',' << optional_number(m.sphere_H) << ',' << optional_number(m.sphere_cvt_error_m);
    out << '\n';
  }
}

std::vector<sim::MetricsSample> read_metrics_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw scenario::ScenarioError(path.string() + ": cannot open file");
  std::string line;
  std::getline(in, line);
  // Files from before the lag column have six; a run with a hemisphere phase has nine.
  const bool hemisphere = line == std::string(kHeader) + kHemisphereColumns;
  const bool with_lag = hemisphere || line == kHeader;
  if (!with_lag && line != "t,H,A,E,cvt_error,alive")
    throw scenario::ScenarioError(path.string() + ":1: expected the header " + kHeader + " (and, with a hemisphere, " +
                                  (kHemisphereColumns + 1) + ")");
  const std::size_t fields = hemisphere ? 9 : with_lag ? 7 : 6;
  std::vector<sim::MetricsSample> out;
  std::vector<std::string> f;
  for (std::size_t number = 2; std::getline(in, line); ++number) {
    internal::split_csv_line(line, f);
    try {
      if (f.size() != fields) throw std::invalid_argument("fields");
      sim::MetricsSample m;
      m.t_s = std::stod(f[0]), m.H = std::stod(f[1]), m.A = std::stod(f[2]);
      if (!f[3].empty()) m.E = std::stod(f[3]);
      m.cvt_error_m = std::stod(f[4]), m.alive = std::stoi(f[5]);
      if (with_lag && !f[6].empty()) m.lag_m = std::stod(f[6]);
      if (hemisphere && !f[7].empty()) m.sphere_H = std::stod(f[7]);
      if (hemisphere && !f[8].empty()) m.sphere_cvt_error_m = std::stod(f[8]);
      out.push_back(m);
    } catch (const std::exception&) {
      throw scenario::ScenarioError(path.string() + ":" + std::to_string(number) + ": expected " + std::to_string(fields) + " numeric fields, got '" + line +
                                    "'");
    }
  }
  return out;
}

}  // namespace voroswarm::report
