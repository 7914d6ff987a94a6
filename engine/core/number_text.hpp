#pragma once
// Numbers as text, one implementation each: the short human form of messages and summaries
// (printf's %.*g: the case field table's range messages, the server's limits, scaling errors, the
// full-scale notes and terminal summary), and the exact form of the CSV and VTK files (the shortest
// text that reads back as the same double). In engine/core, the lowest library that the engine and
// the server both use.
#include <string>

namespace flutterlab {

/// x with `digits` significant digits, as printf's "%.*g" ("0.5", "1.235e+04"): messages, notes,
/// the terminal summary. The same as an ostream with precision(digits).
std::string general_text(double x, int digits = 4);

/// Appends the shortest text that reads back as exactly x (std::to_chars; "inf", "nan" for those).
void append_shortest(std::string& out, double x);

/// x rounded to `digits` significant digits (the value of its %.*g text): a picture's numbers.
double round_significant(double x, int digits);

}  // namespace flutterlab
