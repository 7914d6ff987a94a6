#pragma once
// Test helper: whether a result's notes (RunOutputs::notes) say something.
#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

namespace flutterlab::test_support {

/// Some note contains `text`.
inline bool has_note(const std::vector<std::string>& notes, std::string_view text) {
  return std::any_of(notes.begin(), notes.end(),
                     [&](const std::string& n) { return n.find(text) != std::string::npos; });
}

}  // namespace flutterlab::test_support
