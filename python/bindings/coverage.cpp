// The batch calls over a whole team: every agent's limited cell summarized (area, mass,
// centroid), and the observer's metrics H, A, E, E_CVT (thesis 3.3, 5.14), for an (n, 2) array
// of positions, with the interpreter's lock released while C++ works.
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <vector>

#include "bindings/common.hpp"
#include "voroswarm/coverage/metrics.hpp"
#include "voroswarm/parallel/thread_pool.hpp"

namespace voroswarm::python {
namespace {

/// The per-agent columns of a batch call, as NumPy arrays.
struct CellSummaries {
  py::array_t<double> area, mass, centroid;
  py::array_t<bool> empty;
};

CellSummaries to_arrays(std::span<const coverage::AgentCellSummary> agents) {
  const std::size_t n = agents.size();
  CellSummaries out{py::array_t<double>(static_cast<py::ssize_t>(n)), py::array_t<double>(static_cast<py::ssize_t>(n)), new_positions(n),
                    py::array_t<bool>(static_cast<py::ssize_t>(n))};
  double *area = out.area.mutable_data(), *mass = out.mass.mutable_data(), *centroid = out.centroid.mutable_data();
  bool* empty = out.empty.mutable_data();
  for (std::size_t i = 0; i < n; ++i) {
    area[i] = agents[i].area_m2, mass[i] = agents[i].mass, empty[i] = agents[i].empty;
    centroid[2 * i] = agents[i].centroid_W.x(), centroid[2 * i + 1] = agents[i].centroid_W.y();
  }
  return out;
}

std::unique_ptr<parallel::ThreadPool> pool_of(std::size_t threads, std::size_t agents) {
  if (parallel::thread_count(threads) > 1 && agents > 1) return std::make_unique<parallel::ThreadPool>(threads);
  return nullptr;
}

struct Metrics {
  double H = 0.0, A = 0.0, cvt_error = 0.0;
  std::optional<double> E;
  CellSummaries cells;
};

}  // namespace

void bind_coverage(py::module_& m) {
  py::class_<CellSummaries>(m, "CellSummaries", "Per agent, in the order of the positions given.")
      .def_readonly("area", &CellSummaries::area, "|V_i|, (n,) [m²]")
      .def_readonly("mass", &CellSummaries::mass, "M_i = ∫_{V_i} φ, (n,) [φ·m²] (eq. 2.7)")
      .def_readonly("centroid", &CellSummaries::centroid, "C_i, (n, 2) [m]: the density centroid, or the area centroid where M_i = 0")
      .def_readonly("empty", &CellSummaries::empty, "(n,) bool: the cell is empty");

  m.def(
      "cell_moments",
      [](const PositionArray& positions, const geometry::ConvexPolygon& domain, const density::Density& density, double range,
         std::size_t threads) {
        const std::span<const Vec2> p = as_positions(positions, "positions");
        std::vector<coverage::AgentCellSummary> agents(p.size());
        {
          py::gil_scoped_release release;
          const std::unique_ptr<parallel::ThreadPool> pool = pool_of(threads, p.size());
          geometry::TeamCellsWorkspace workspace;
          coverage::summarize_team_cells(domain, density, p, range, workspace, agents, pool.get());
        }
        return to_arrays(agents);
      },
      py::arg("positions"), py::arg("domain"), py::arg("density"), py::arg("range") = geometry::kUnlimitedRange, py::arg("threads") = 1,
      "Every agent's limited cell V_i ∩ Q ∩ B(p_i, r), its area, mass and centroid, exact (1e-10), from an (n, 2) array of "
      "positions [m]; threads: 0 for every core. The same numbers as the agents' own steps.");

  py::class_<Metrics>(m, "Metrics", "The observer's metrics of a configuration (thesis 3.3, 5.14).")
      .def_readonly("H", &Metrics::H, "eq. 3.1, <= 0, over the range-unlimited cells [φ·m⁴]")
      .def_readonly("A", &Metrics::A, "eq. 3.2: the share of ∫_Q φ the limited cells cover, in [0, 1]")
      .def_readonly("E", &Metrics::E, "eq. 3.3, in [0, 1]; None for an unlimited range")
      .def_readonly("cvt_error", &Metrics::cvt_error, "E_CVT, eq. 5.14: Σ ‖p_i − C_i‖ [m]")
      .def_readonly("cells", &Metrics::cells, "The limited cells' CellSummaries");

  m.def(
      "metrics",
      [](const PositionArray& positions, const geometry::ConvexPolygon& domain, const density::Density& density, double range,
         std::size_t threads) {
        const std::span<const Vec2> p = as_positions(positions, "positions");
        coverage::CoverageMetrics c;
        {
          py::gil_scoped_release release;
          const std::unique_ptr<parallel::ThreadPool> pool = pool_of(threads, p.size());
          coverage::CoverageObserver observer(domain, density, range);
          c = observer.evaluate(p, pool.get());
        }
        return Metrics{c.H, c.A, c.cvt_error_m, c.E, to_arrays(c.agents)};
      },
      py::arg("positions"), py::arg("domain"), py::arg("density"), py::arg("range") = geometry::kUnlimitedRange, py::arg("threads") = 1,
      "H, A, E and E_CVT of the team at an (n, 2) array of positions [m] under φ, with sensing range r [m].");
}

}  // namespace voroswarm::python
