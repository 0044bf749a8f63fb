// Simulations: a whole run with its time series as NumPy arrays, or a Simulation stepped from
// Python, where each agent's command can be read after its control tick and replaced.
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <string>
#include <optional>
#include <vector>

#include "bindings/common.hpp"
#include "voroswarm/coverage/metrics.hpp"
#include "voroswarm/report/run_replay.hpp"
#include "voroswarm/sim/run.hpp"
#include "voroswarm/sim/simulation.hpp"

namespace voroswarm::python {
namespace {


py::array_t<double> column(const std::vector<sim::MetricsSample>& samples, auto&& value) {
  py::array_t<double> out(static_cast<py::ssize_t>(samples.size()));
  double* data = out.mutable_data();
  for (std::size_t k = 0; k < samples.size(); ++k) data[k] = value(samples[k]);
  return out;
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

py::dict metrics_columns(const std::vector<sim::MetricsSample>& m) {
  py::dict out;
  out["t"] = column(m, [](const sim::MetricsSample& s) { return s.t_s; });
  out["H"] = column(m, [](const sim::MetricsSample& s) { return s.H; });
  out["A"] = column(m, [](const sim::MetricsSample& s) { return s.A; });
  out["E"] = column(m, [](const sim::MetricsSample& s) { return s.E.value_or(kNaN); });
  out["cvt_error"] = column(m, [](const sim::MetricsSample& s) { return s.cvt_error_m; });
  out["alive"] = column(m, [](const sim::MetricsSample& s) { return static_cast<double>(s.alive); });
  out["lag"] = column(m, [](const sim::MetricsSample& s) { return s.lag_m.value_or(kNaN); });
  out["sphere_H"] = column(m, [](const sim::MetricsSample& s) { return s.sphere_H.value_or(kNaN); });
  out["sphere_cvt_error"] = column(m, [](const sim::MetricsSample& s) { return s.sphere_cvt_error_m.value_or(kNaN); });
  return out;
}

py::dict run_summary(const sim::RunResult& r) {
  py::dict out;
  out["metrics"] = metrics_columns(r.metrics);
  out["initial_positions"] = positions_array(r.initial_W);
  out["final_positions"] = positions_array(r.final_W);
  py::list tracks;
  for (const std::vector<Vec2>& track : r.tracks_W) tracks.append(positions_array(track));
  out["tracks"] = tracks;
  py::array_t<double> log_t(static_cast<py::ssize_t>(r.command_t_s.size()));
  std::copy(r.command_t_s.begin(), r.command_t_s.end(), log_t.mutable_data());
  out["log_t"] = log_t;
  py::list crashes;
  for (const sim::Crash& c : r.crashes) crashes.append(py::make_tuple(c.id, c.t_s, c.reason));
  out["crashes"] = crashes;
  out["simulated_time"] = r.simulated_s;
  out["wall_time"] = r.wall_s;
  out["beacons_sent"] = r.beacons_sent;
  out["beacons_delivered"] = r.beacons_delivered;
  out["interrupted"] = r.interrupted;
  if (!r.perception_t_s.empty()) {  // with perception: the estimates against the truth
    const std::size_t k = r.perception_t_s.size(), n = r.estimates.empty() ? 0 : r.estimates.back().size();
    py::array_t<double> t(static_cast<py::ssize_t>(k)), target = new_positions(k);
    py::array_t<double> estimates({static_cast<py::ssize_t>(k), static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(3)});
    auto e = estimates.mutable_unchecked<3>();
    for (std::size_t j = 0; j < k; ++j) {
      t.mutable_data()[j] = r.perception_t_s[j];
      target.mutable_data()[2 * j] = r.target_W[j].x(), target.mutable_data()[2 * j + 1] = r.target_W[j].y();
      for (std::size_t i = 0; i < n; ++i) {
        const bool known = i < r.estimates[j].size();
        const sim::PerceptionSample p = known ? r.estimates[j][i] : sim::PerceptionSample{std::nanf(""), std::nanf(""), std::nanf("")};
        e(j, i, 0) = p.x_m, e(j, i, 1) = p.y_m, e(j, i, 2) = p.spread_m;
      }
    }
    py::dict perception;
    perception["t"] = t, perception["target"] = target, perception["estimates"] = estimates;
    perception["estimated_fraction"] = r.perception.estimated_fraction;
    perception["median_error"] = r.perception.median_error_m, perception["p95_error"] = r.perception.p95_error_m;
    out["perception"] = perception;
  }
  return out;
}

// Runs to the next step with a control tick and through its thinking half: the agents have
// ticked, their set-points are not flown yet (the step flies at the next call).
void step_control(sim::Simulation& sim) {
  if (sim.between_halves()) sim.fly();  // the step the last call stopped in
  while (!sim.finished() && !sim::Simulation::on_tick(sim.step_index(), sim.control_period())) sim.step();
  sim.think();
}

}  // namespace

void bind_simulation(py::module_& m) {
  m.def(
      "run",
      [](const scenario::Scenario& s, std::size_t threads) {
        sim::RunOptions options;
        options.threads = threads;
        sim::RunResult r;
        {
          py::gil_scoped_release release;
          r = sim::run_scenario(s, options);
        }
        return run_summary(r);
      },
      py::arg("scenario"), py::arg("threads") = 1,
      "Runs the scenario to its end, as `voroswarm run` does without files. Returns a dict: 'metrics' (columns t [s], H, A, E, "
      "cvt_error [m], alive, lag [m], sphere_H, sphere_cvt_error [m] in a hemisphere phase, NaN where undefined), 'initial_positions' and 'final_positions' (n, 2) [m], 'tracks' "
      "(per drone, (k, 2) at the log rate, for teams up to 256), 'log_t' [s], 'crashes' [(id, t, reason)], 'simulated_time', "
      "'wall_time' [s], 'beacons_sent', 'beacons_delivered', 'interrupted'; with perception 'perception': t [s], target (k, 2) [m], "
      "estimates (k, n, 3) rows [x, y, spread] [m] (NaN without one), estimated_fraction, median_error, p95_error [m].");

  m.def(
      "view",
      [](const std::string& run_dir, std::optional<std::string> page) {
        return report::write_replay_page(run_dir, page.value_or("")).string();
      },
      py::arg("run_dir"), py::arg("page") = std::nullopt,
      "Writes the replay page of a recorded run folder (as `voroswarm view`; default run_dir/run.html) and returns its path: "
      "drones, cells and the density over time, the metrics linked to the time shown (docs/viewer.md).");

  py::class_<sim::Simulation>(m, "Simulation",
                              "The world of a scenario stepped from Python (thesis 3.2). step_control() stops where every agent in "
                              "the mission has just ticked and nothing has flown yet: set_points() is what each commanded, and "
                              "set_velocities() replaces it until its next tick, so a controller written in Python can fly the team.")
      .def(py::init([](const scenario::Scenario& s) { return sim::Simulation(s); }), py::arg("scenario"))
      .def("step", [](sim::Simulation& sim, int steps) {
             py::gil_scoped_release release;
             for (int k = 0; k < steps && !sim.finished(); ++k) sim.step();
           }, py::arg("steps") = 1, "Advances the world by this many integration steps (time_step each).")
      .def("step_control", [](sim::Simulation& sim) {
             py::gil_scoped_release release;
             step_control(sim);
           }, "Advances to the next control tick: the agents have ticked, their set-points are about to be flown.")
      .def_property_readonly("time", &sim::Simulation::time_s, "[s]")
      .def_property_readonly("finished", &sim::Simulation::finished)
      .def_property_readonly("control_period", [](const sim::Simulation& sim) { return static_cast<double>(sim.control_period()) * sim.scenario().time_step_s; },
                             "[s]")
      .def_property_readonly("size", &sim::Simulation::size, "slots: the team, then the drones that joined")
      .def_property_readonly("ids", [](const sim::Simulation& sim) {
             std::vector<std::int32_t> ids;
             for (std::size_t i = 0; i < sim.size(); ++i) ids.push_back(sim.agent(i).id());
             return ids;
           })
      .def_property_readonly("positions", [](const sim::Simulation& sim) { return positions_array(sim.true_positions_W()); },
                             "true horizontal positions, (n, 2) [m] (the observer's view)")
      .def_property_readonly("in_mission", [](const sim::Simulation& sim) {
             return std::vector<bool>(sim.in_mission().begin(), sim.in_mission().end());
           }, "per slot: its software runs (not failed, not crashed)")
      .def("set_points", [](const sim::Simulation& sim) {
             py::array_t<double> out({static_cast<py::ssize_t>(sim.size()), static_cast<py::ssize_t>(3)});
             auto v = out.mutable_unchecked<2>();
             for (std::size_t i = 0; i < sim.size(); ++i)
               for (int k = 0; k < 3; ++k) v(i, k) = sim.set_point(i).velocity_W[k];
             return out;
           }, "each agent's velocity set-point of its last tick, (n, 3) [m/s]")
      .def("targets", [](const sim::Simulation& sim) {
             std::vector<Vec2> t;
             for (std::size_t i = 0; i < sim.size(); ++i) t.push_back(sim.agent(i).coverage_command().target_W);
             return positions_array(t);
           }, "the point each agent steered to at its last tick (its cell's centroid), (n, 2) [m]")
      .def("cells", [](const sim::Simulation& sim) {
             std::vector<geometry::Cell> cells;
             for (std::size_t i = 0; i < sim.size(); ++i) cells.push_back(sim.agent(i).cell());
             return cells;
           }, "the cell each agent built at its last tick from what it heard (bisector labels are agent ids)")
      .def("estimates", [](const sim::Simulation& sim) {
             std::vector<Vec2> e;
             for (std::size_t i = 0; i < sim.size(); ++i) {
               const auto& estimate = sim.agent(i).tracker().estimate();
               e.push_back(estimate ? estimate->q_W : Vec2::Constant(kNaN));
             }
             return positions_array(e);
           }, "with perception: each agent's estimate of the target, (n, 2) [m], NaN without one")
      .def("set_velocities", [](sim::Simulation& sim, const py::array_t<double, py::array::c_style | py::array::forcecast>& v) {
             const auto n = static_cast<py::ssize_t>(sim.size());
             if (v.ndim() != 2 || v.shape(0) != n || (v.shape(1) != 2 && v.shape(1) != 3))
               throw py::value_error("velocities: expected an array of shape (" + std::to_string(n) + ", 2) or (" + std::to_string(n) +
                                     ", 3), one row per slot");
             const auto u = v.unchecked<2>();
             for (py::ssize_t i = 0; i < n; ++i) {
               if (std::isnan(u(i, 0)) || std::isnan(u(i, 1))) continue;  // a NaN row keeps the agent's own command
               const auto slot = static_cast<std::size_t>(i);
               const double vz = v.shape(1) == 3 ? u(i, 2) : sim.set_point(slot).velocity_W.z();
               sim.override_velocity(slot, Vec3(u(i, 0), u(i, 1), vz));
             }
           }, py::arg("velocities"),
           "Replaces each slot's velocity set-point until its agent's next tick, (n, 2) [m/s] (the altitude hold kept) or "
           "(n, 3); a row of NaN keeps the agent's own command. The agents' beacons still carry their own commands.")
      .def("metrics", [](const sim::Simulation& sim) {
             std::vector<Vec2> live;
             for (std::size_t i = 0; i < sim.size(); ++i)
               if (sim.in_mission()[i]) live.push_back(sim.true_positions_W()[i]);
             const scenario::Scenario& s = sim.scenario();
             coverage::CoverageObserver observer(s.coverage.domain, sim.true_density(), s.coverage.range_m);
             const coverage::CoverageMetrics& c = observer.evaluate(live);
             py::dict out;
             out["H"] = c.H, out["A"] = c.A, out["E"] = c.E ? py::object(py::float_(*c.E)) : py::object(py::none()), out["cvt_error"] = c.cvt_error_m;
             return out;
           }, "the observer's H, A, E, E_CVT of the drones in the mission now, under the true density");
}

}  // namespace voroswarm::python
