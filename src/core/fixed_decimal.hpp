// Numbers as fixed-point text with 6 decimals (micrometres, microseconds: the CSV format of
// trajectory.csv and the points files), character for character what
// std::to_chars(first, last, v, std::chars_format::fixed, 6) writes, faster.
#pragma once

namespace swarmmap {

/// Writes v with 6 decimals, rounded to nearest with ties to even on v's exact binary value
/// (as std::to_chars and printf("%.6f") do), "-" for a negative sign (also -0.0), into
/// [first, last); returns the end of what was written. `last - first` must be at least 32 for
/// |v| < 1e9; other values (and NaN, infinities) go to std::to_chars itself, which needs room
/// for up to 316 characters.
char* to_chars_fixed6(char* first, char* last, double v);

}  // namespace swarmmap
