#pragma once
// Numbers in every file the simulator writes: the shortest decimal text that reads back to the
// same double, so that written results and resolved scenarios reproduce runs bit for bit.
#include <string>

namespace voroswarm::scenario {

/// Shortest round-trip decimal of v; "inf" / "-inf" for infinities.
std::string format_number(double v);

}  // namespace voroswarm::scenario
