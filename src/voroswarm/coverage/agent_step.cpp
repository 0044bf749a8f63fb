#include "voroswarm/coverage/agent_step.hpp"

#include <cmath>
#include <limits>

namespace voroswarm::coverage {

TargetKind choose_target(const density::CellMoments& density_moments, const density::CellMoments& area_moments, Vec2& target_W) {
  if (density_moments.mass > std::numeric_limits<double>::min()) {
    target_W = density_moments.centroid_W();
    if (target_W.allFinite()) return TargetKind::density_centroid;
  }
  if (area_moments.mass > 0.0) {
    target_W = area_moments.centroid_W();
    return TargetKind::area_centroid;
  }
  target_W = area_moments.origin_W;
  return TargetKind::none;
}

CoverageCommand command_for_cell(const CoverageProblem& problem, const Vec2& p_W, const geometry::Cell& cell) {
  CoverageCommand command;
  command.target_W = p_W;
  if (cell.empty()) return command;
  const auto [density, area] = density::density_and_area_moments(cell, *problem.density, false);
  command.mass = density.mass;
  command.area_m2 = area.mass;
  command.target = choose_target(density, area, command.target_W);
  if (command.target != TargetKind::none) command.velocity_W = coverage_velocity(p_W, command.target_W, problem.law);
  return command;
}

CoverageCommand agent_step(const CoverageProblem& problem, const LocalView& view, geometry::CellWorkspace& workspace,
                           geometry::Cell& cell) {
  geometry::build_cell(*problem.domain, view.self_id, view.p_W, view.neighbours, problem.range_m, workspace, cell);
  return command_for_cell(problem, view.p_W, cell);
}

}  // namespace voroswarm::coverage
