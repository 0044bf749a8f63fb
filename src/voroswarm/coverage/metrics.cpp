#include "voroswarm/coverage/metrics.hpp"

#include <cmath>
#include <numbers>

#include "voroswarm/coverage/agent_step.hpp"
#include "voroswarm/density/moments.hpp"
#include "voroswarm/geometry/team_cells.hpp"

namespace voroswarm::coverage {
namespace {

geometry::Cell domain_as_cell(const geometry::ConvexPolygon& domain) {
  geometry::Cell cell;
  Vec2 mean = Vec2::Zero();
  for (const Vec2& v : domain.vertices()) mean += v;
  cell.center_W = mean / static_cast<double>(domain.size());
  cell.radius_m = geometry::kUnlimitedRange;
  cell.vertices_W = domain.vertices();
  cell.labels.assign(domain.size(), geometry::kDomainEdge);
  return cell;
}

}  // namespace

void summarize_team_cells(const geometry::ConvexPolygon& domain, const density::Density& density, std::span<const Vec2> positions_W,
                          double range_m, geometry::TeamCellsWorkspace& workspace, std::span<AgentCellSummary> out,
                          parallel::ThreadPool* pool) {
  geometry::fill_from_team_cells(
      domain, positions_W, range_m, workspace, out,
      [&](const geometry::Cell& cell, AgentCellSummary& agent) {
        agent = AgentCellSummary{};
        agent.centroid_W = cell.center_W;
        agent.empty = cell.empty();
        if (agent.empty) return;
        const density::DensityAndArea moments = density::density_and_area_moments(cell, density, false);
        agent.area_m2 = moments.area.mass;
        agent.mass = moments.density.mass;
        choose_target(moments.density, moments.area, agent.centroid_W);
      },
      pool);
}

CoverageObserver::CoverageObserver(const geometry::ConvexPolygon& domain, const density::Density& density, double range_m)
    : domain_(domain), density_(density), range_m_(range_m) {
  domain_mass_ = density::cell_moments(domain_as_cell(domain), density, false).mass;
}

void CoverageObserver::set_density(const density::Density& density) {
  density_ = density;
  domain_mass_ = density::cell_moments(domain_as_cell(domain_), density_, false).mass;
}

const CoverageMetrics& CoverageObserver::evaluate(std::span<const Vec2> positions_W, parallel::ThreadPool* pool) {
  const std::size_t n = positions_W.size();
  CoverageMetrics& m = metrics_;
  m.H = m.A = m.cvt_error_m = 0.0;
  m.E.reset();
  m.agents.assign(n, AgentCellSummary{});  // keeps its capacity between calls
  polar_moment_.assign(n, 0.0);
  geometry::build_team_cells(domain_, positions_W, geometry::kUnlimitedRange, team_workspace_, unlimited_, pool);
  const bool limited = std::isfinite(range_m_);
  if (limited) geometry::limit_to_range(domain_, unlimited_, range_m_, team_workspace_, limited_, pool);
  const std::vector<geometry::Cell>& covered = limited ? limited_ : unlimited_;

  constexpr std::size_t kAgentsPerChunk = 256;
  parallel::for_each_chunk(pool, n, kAgentsPerChunk, [&](std::size_t from, std::size_t to, std::size_t) {
    for (std::size_t i = from; i < to; ++i) {
      // eq. (3.1): polar moment of the unlimited cell about the agent.
      density::DensityAndArea unlimited_moments;
      if (!unlimited_[i].empty()) {
        unlimited_moments = density::density_and_area_moments(unlimited_[i], density_, true);
        polar_moment_[i] = unlimited_moments.density.polar_moment_about(positions_W[i]);
      }
      const geometry::Cell& cell = covered[i];
      AgentCellSummary& agent = m.agents[i];
      agent.empty = cell.empty();
      agent.centroid_W = positions_W[i];
      if (agent.empty) continue;
      // Most limited cells lie inside their disk, and are then the unlimited cell itself.
      const bool same_as_unlimited = !limited || (!cell.has_arcs() && cell.vertices_W == unlimited_[i].vertices_W);
      const density::DensityAndArea moments =
          same_as_unlimited ? unlimited_moments : density_and_area_moments(cell, density_, false);
      agent.area_m2 = moments.area.mass;
      agent.mass = moments.density.mass;
      choose_target(moments.density, moments.area, agent.centroid_W);
    }
  });

  // Sums in agent order, whatever thread computed each term.
  double covered_mass = 0.0, covered_area = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    m.H -= polar_moment_[i];
    const AgentCellSummary& agent = m.agents[i];
    if (agent.empty) continue;
    covered_mass += agent.mass;
    covered_area += agent.area_m2;
    m.cvt_error_m += (positions_W[i] - agent.centroid_W).norm();
  }
  m.A = domain_mass_ > 0.0 ? covered_mass / domain_mass_ : 0.0;
  if (limited && n > 0) m.E = covered_area / (static_cast<double>(n) * std::numbers::pi * range_m_ * range_m_);
  return m;
}

}  // namespace voroswarm::coverage
