#pragma once
// JSON text at the service's edge, both ways. In: a strict reader for every document a user sends
// (request bodies, case files, scaling requests): nesting depth, duplicate keys, bytes after the
// document (a NUL included), numbers that overflow a double and invalid UTF-8 are each a
// MalformedDocument naming where it happened. Out: text that never throws, with bytes that are not
// UTF-8 (from a path or a header) replaced, so building an answer cannot fail.
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "engine/core/errors.hpp"

namespace flutterlab::server {

struct JsonLimits {
  int max_depth = 64;  // objects and arrays nested deeper than this are refused
};

/// The document in `text`, or throws MalformedDocument whose field is the dotted path of the key or
/// value to blame ("flow.mach", "sweep.mach[2]"; empty for the document as a whole). Never recurses
/// on the input, so no document can exhaust the stack.
nlohmann::json parse_strict_json(std::string_view text, const JsonLimits& limits = {});

/// Compact JSON text; bytes that are not UTF-8 come out as U+FFFD instead of throwing.
std::string to_json_text(const nlohmann::json& value, int indent = -1);

}  // namespace flutterlab::server
