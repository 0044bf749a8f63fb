#pragma once
// The Gaussian-moment kernel with the cell's Gaussian-independent part hoisted out, so a mixture
// computes it once per cell instead of once per component.
#include "voroswarm/density/moments.hpp"

namespace voroswarm::density::internal {

/// Radius about the cell centre that contains the cell [m].
double cell_reach(const geometry::Cell& cell);

/// gaussian_moments() with reach_m = cell_reach(cell) given.
CellMoments gaussian_moments(const geometry::Cell& cell, double reach_m, const Gaussian& gaussian, bool with_polar);

}  // namespace voroswarm::density::internal
