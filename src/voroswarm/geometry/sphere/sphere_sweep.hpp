#pragma once
// The spherical Voronoi diagram of n sites by a sweep (thesis 5.2.2, after Zheng et al. and Dinis
// & Mamede): a circle of latitude moves from the north pole to the south pole and on through it
// (the sweep plane's second pass), the beach line is a closed curve of arcs around the pole, one
// per site that shaped it, and the diagram changes only at site events (an arc appears) and
// circle events (an arc shrinks to a point: a Voronoi vertex, the circumcentre of three sites, and
// a Delaunay triangle). The sites are sorted once; each arc's pending event waits in a binary
// heap that holds the beach line's events only; an arc is found by walking the beach line from a
// hint kept per sector of longitude. O(n log n) for spread sites (the sort and the heap).
// Predicates in doubles, every difference taken on the sites as given and the sites taken as
// directions (close sites' circumcentres in a tangent plane); only the sweep's angles are in a
// frame turned by a fixed rotation, so that symmetric inputs (grids, rings through the poles)
// meet no pole and no exact tie of latitude.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "voroswarm/geometry/sphere/spherical_cell.hpp"

namespace voroswarm::geometry::sphere {

/// The Delaunay triangles of `sites` (unit vectors), each counter-clockwise seen from outside, as
/// indices into `sites`; their circumcentres are the Voronoi vertices. 2m − 4 of them for m ≥ 3
/// distinct sites (co-circular sites give several with one circumcentre), none for fewer. A site
/// closer than kCoincidentChord to an earlier one is left out.
void sweep_delaunay(std::span<const Vec3> sites, std::vector<std::array<std::int32_t, 3>>& triangles);

/// cells[i]: the Voronoi cell of sites[i] on the whole sphere, from the sweep's triangles: the
/// circumcentres around the site in counter-clockwise order, with points added along edges longer
/// than 90° (so that each edge is the shorter arc); where co-circular sites make that fan no simple
/// cycle, the cell clipped by the bisectors of its Delaunay neighbours. A site that coincides with
/// an earlier one gets an empty polygon; a lone site the whole sphere, two sites hemispheres.
void sweep_sphere_cells(std::span<const Vec3> sites, std::vector<SphericalCell>& cells);

}  // namespace voroswarm::geometry::sphere
