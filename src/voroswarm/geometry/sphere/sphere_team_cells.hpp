#pragma once
// Every site's spherical Voronoi cell at once, each from its nearby sites only: the sites
// bucketed in a uniform grid over the cube [−1, 1]³; each cell started from a small spherical
// square around its site and clipped by the sites within a chord radius ρ, nearest first, ρ
// doubling until the cell is provably final (no site farther than twice the cell's reach from
// the site can cut it). The clipping runs in the gnomonic projection about the site, where the
// bisecting great circles are straight lines (the planar kernel), unless the cell reaches 45° from
// its site or a domain is given. Linear in n for spread-out sites; the same cells as voronoi_cell
// against all the others.
#include <span>
#include <vector>

#include "voroswarm/geometry/sphere/spherical_cell.hpp"

namespace voroswarm::geometry::sphere {

/// cells[i]: the cell of sites[i] (unit vectors) among all the others, within `domain` when given.
void build_sphere_cells(std::span<const Vec3> sites, const SphericalPolygon* domain, std::vector<SphericalCell>& cells);

}  // namespace voroswarm::geometry::sphere
