#pragma once
// What the fuzz targets share: how a finding is reported. A finding prints one line naming the
// property that broke and traps, so libFuzzer (or the replay driver, as a crash) keeps the input.
#include <cstdio>
#include <exception>
#include <string>

namespace flutterlab::fuzz {

[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "\nFUZZ FINDING: %s\n", what.c_str());
  std::fflush(stderr);
  __builtin_trap();
}

/// For a catch (...) block: the current exception's type and text, as far as it is a std::exception.
inline std::string current_exception_text() {
  try {
    throw;
  } catch (const std::exception& e) {
    return std::string("std::exception: ") + e.what();
  } catch (...) {
    return "an exception not derived from std::exception";
  }
}

}  // namespace flutterlab::fuzz
