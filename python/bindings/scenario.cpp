// Scenarios as the command line reads them: from YAML text or a file, with `key=value` overrides,
// checked by the same rules; errors raise voroswarm.ScenarioError naming the file, line and key.
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "bindings/common.hpp"
#include "voroswarm/scenario/scenario.hpp"

namespace voroswarm::python {

void bind_scenario(py::module_& m) {
  py::register_exception<scenario::ScenarioError>(m, "ScenarioError", PyExc_ValueError);

  py::class_<scenario::Scenario>(m, "Scenario",
                                 "A whole mission: Q, φ, r, the team, the radio, the vehicles (docs/scenario.md has every key). "
                                 "Change it with with_overrides(); to_yaml() writes it with every default spelt out.")
      .def_readonly("name", &scenario::Scenario::name)
      .def_readonly("seed", &scenario::Scenario::seed)
      .def_readonly("duration", &scenario::Scenario::duration_s, "simulated time [s]")
      .def_readonly("time_step", &scenario::Scenario::time_step_s, "[s]")
      .def_property_readonly("domain", [](const scenario::Scenario& s) { return s.coverage.domain; }, "Q")
      .def_property_readonly("density", [](const scenario::Scenario& s) { return s.coverage.field().at(0.0); }, "φ at t = 0 (the truth)")
      .def_property_readonly("range", [](const scenario::Scenario& s) { return s.coverage.range_m; }, "the sensing range r [m]")
      .def_property_readonly("team_size", [](const scenario::Scenario& s) { return s.team.count; })
      .def_property_readonly("geo_reference", [](const scenario::Scenario& s) -> py::object {
             if (!s.geo) return py::none();
             return py::make_tuple(s.geo->reference.latitude_deg, s.geo->reference.longitude_deg);
           }, "(latitude, longitude) [deg] of the local frame when the domain was given on the globe, else None")
      .def_property_readonly("hemisphere", [](const scenario::Scenario& s) -> py::object {
             if (!s.hemisphere.enabled()) return py::none();
             const agent::HemisphereConfig h = scenario::agent_config(s).hemisphere;
             py::list changes;
             for (const agent::RadiusChange& c : h.radius_changes) changes.append(py::make_tuple(c.t_s, c.radius_m));
             py::dict out;
             out["start"] = s.hemisphere.start_s, out["end"] = s.hemisphere.end_s, out["radius"] = h.radius_m;
             out["center"] = py::make_tuple(h.centre_W.x(), h.centre_W.y(), h.centre_W.z());
             out["radius_changes"] = changes;
             return out;
           }, "the hemisphere phase: {'start', 'end' [s], 'center' (x, y, z) [m], 'radius' [m], 'radius_changes' [(t, R)]}, else None")
      .def("to_yaml", &scenario::to_yaml, "The resolved scenario as YAML; parse_scenario() reads it back equal.")
      .def(
          "with_overrides",
          [](const scenario::Scenario& s, const std::vector<std::string>& overrides) {
            return scenario::parse_scenario(scenario::to_yaml(s), s.name.empty() ? "scenario" : s.name, overrides);
          },
          py::arg("overrides"), "A copy with `key=value` overrides applied, e.g. ['team.count=12', 'seed=3'].")
      .def("warnings", &scenario::scenario_warnings, "What is allowed but probably not meant, one sentence each.");

  m.def("parse_scenario",
        [](const std::string& text, const std::string& source, const std::vector<std::string>& overrides) {
          return scenario::parse_scenario(text, source, overrides);
        },
        py::arg("text"), py::arg("source") = "(text)",
        py::arg("overrides") = std::vector<std::string>{}, "A scenario from YAML text; `source` names it in error messages.");
  m.def("load_scenario",
        [](const std::string& path, const std::vector<std::string>& overrides) { return scenario::load_scenario(path, overrides); },
        py::arg("path"), py::arg("overrides") = std::vector<std::string>{},
        "A scenario from a YAML file, with `key=value` overrides.");
  m.def("scenario_reference", &scenario::scenario_reference_markdown, "The reference of every scenario key (docs/scenario.md) as Markdown.");
}

}  // namespace voroswarm::python
