#pragma once
// Numbers as every module writes them, in files and in messages: the shortest decimal text that
// reads back to the same double, so that written results and resolved scenarios reproduce runs
// bit for bit and an error shows the value as it was given; and, for bulk tables, a fixed number
// of decimals. Like Vec2, part of the vocabulary of every module.
#include <string>

namespace voroswarm {

/// Shortest round-trip decimal of v; "inf" / "-inf" for infinities.
std::string format_number(double v);

/// Appends v with `decimals` (0 … 9) digits after the point, correctly rounded (ties to even), the
/// same text as std::to_chars in fixed notation: a '-' for every negative v, −0 and values that
/// round to zero included. Exact integer arithmetic for |v| < 2^63, to_chars beyond and for
/// infinities and NaN.
void append_fixed(std::string& text, double v, int decimals);

}  // namespace voroswarm
