#pragma once
// Numbers as every module writes them, in files and in messages: the shortest decimal text that
// reads back to the same double, so that written results and resolved scenarios reproduce runs
// bit for bit and an error shows the value as it was given. Like Vec2, part of the vocabulary of
// every module.
#include <string>

namespace voroswarm {

/// Shortest round-trip decimal of v; "inf" / "-inf" for infinities.
std::string format_number(double v);

}  // namespace voroswarm
