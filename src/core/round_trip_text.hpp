// Decimal text of a double that reads back to the same bits: the shortest such string
// (std::to_chars), so the same value always gives the same bytes, on every run and machine.
#pragma once

#include <string>

namespace unjam {

// Appends the shortest round-trip decimal form of `value` ("0.1", "1e-05", "-0", "inf", "nan").
void append_round_trip(std::string& out, double value);

}  // namespace unjam
