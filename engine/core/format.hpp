#pragma once
// A figure for a note: fixed decimals ("0.905" for format_figure(0.90471, 3)).
#include <cstdio>
#include <string>

namespace flutterlab {
inline std::string format_figure(double x, int digits) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", digits, x);
  return b;
}
}  // namespace flutterlab
