#include "server/json/json_text.hpp"

#include <set>
#include <vector>

namespace flutterlab::server {
using nlohmann::json;

namespace {

/// The DOM builder of nlohmann::json behind a SAX filter that tracks where the reader is and
/// refuses what the DOM builder would accept silently (depth, duplicate keys) or with an error that
/// names no field (overflowing numbers).
class StrictSax {
 public:
  StrictSax(json& root, const JsonLimits& limits) : dom_(root, false), limits_(limits) {}

  bool null() { return value() && dom_.null(); }
  bool boolean(bool v) { return value() && dom_.boolean(v); }
  bool number_integer(json::number_integer_t v) { return value() && dom_.number_integer(v); }
  bool number_unsigned(json::number_unsigned_t v) { return value() && dom_.number_unsigned(v); }
  bool number_float(json::number_float_t v, const json::string_t& s) {
    return value() && dom_.number_float(v, s);
  }
  bool string(json::string_t& v) { return value() && dom_.string(v); }
  bool binary(json::binary_t& v) { return value() && dom_.binary(v); }

  bool start_object(std::size_t n) {
    if (!value() || !open()) return false;
    frames_.push_back({true, {}, {}, 0});
    return dom_.start_object(n);
  }
  bool key(json::string_t& k) {
    Frame& f = frames_.back();
    f.key = k;
    if (!f.keys.insert(k).second) return fail(path(), "the key '" + k + "' appears twice in this object");
    return dom_.key(k);
  }
  bool end_object() {
    frames_.pop_back();
    return dom_.end_object();
  }
  bool start_array(std::size_t n) {
    if (!value() || !open()) return false;
    frames_.push_back({false, {}, {}, 0});
    return dom_.start_array(n);
  }
  bool end_array() {
    frames_.pop_back();
    return dom_.end_array();
  }

  bool parse_error(std::size_t position, const std::string& /*last_token*/,
                   const nlohmann::detail::exception& e) {
    std::string what = e.what();
    // "[json.exception.parse_error.101] parse error at ..." -> "parse error at ..."
    if (const auto close = what.find("] ");
        what.rfind("[json.exception.", 0) == 0 && close != std::string::npos)
      what.erase(0, close + 2);
    if (e.id == 406) {  // out_of_range.406: a number too large for a double
      return fail(path(/*pending=*/true),
                  "number out of range (beyond +-1.8e308) at byte " + std::to_string(position));
    }
    return fail(path(), what);
  }

  bool failed() const { return failed_; }
  const std::string& field() const { return field_; }
  const std::string& message() const { return message_; }

 private:
  struct Frame {
    bool object;
    std::string key;             // objects: the key whose value comes next (or came last)
    std::set<std::string> keys;  // objects: the keys seen so far
    std::size_t index;           // arrays: the index of the next element
  };

  /// A value starts: arrays count their elements.
  bool value() {
    if (!frames_.empty() && !frames_.back().object) ++frames_.back().index;
    return true;
  }
  bool open() {
    if (static_cast<int>(frames_.size()) >= limits_.max_depth)
      return fail(path(), "objects and lists nested deeper than " + std::to_string(limits_.max_depth) +
                              " levels are not accepted");
    return true;
  }
  bool fail(std::string field, std::string message) {
    if (field.size() > 120) field = field.substr(0, 117) + "...";
    if (!failed_) {
      failed_ = true;
      field_ = std::move(field);
      message_ = std::move(message);
    }
    return false;
  }
  /// The dotted path of the value last started ("flow.mach", "sweep.mach[1]"); with `pending`, of
  /// the array element being read but not yet started (an error inside its token).
  std::string path(bool pending = false) const {
    std::string p;
    for (const Frame& f : frames_) {
      if (f.object) {
        if (f.keys.empty()) break;  // no key read yet in this object
        if (!p.empty()) p += '.';
        p += f.key;
      } else {
        const bool last = &f == &frames_.back();
        const std::size_t i = (pending && last) ? f.index : f.index - 1;
        // Appended piece by piece: GCC 12 warned (-Wrestrict, wrongly) of overlapping copies in
        // "[" + std::to_string(i) + "]".
        if (pending && last ? true : f.index > 0) {
          p += '[';
          p += std::to_string(i);
          p += ']';
        }
      }
    }
    return p;
  }

  nlohmann::detail::json_sax_dom_parser<json> dom_;
  JsonLimits limits_;
  std::vector<Frame> frames_;
  bool failed_ = false;
  std::string field_, message_;
};

}  // namespace

json parse_strict_json(std::string_view text, const JsonLimits& limits) {
  // nlohmann's reader takes a NUL byte for the end of input, so "{}\0anything" would read as {}.
  if (const auto nul = text.find('\0'); nul != std::string_view::npos)
    throw MalformedDocument(
        "", "the document has a NUL byte at byte " + std::to_string(nul) + "; JSON text cannot contain one");
  json root;
  StrictSax sax(root, limits);
  const bool ok =
      json::sax_parse(text.begin(), text.end(), &sax, json::input_format_t::json, /*strict=*/true);
  if (!ok || sax.failed())
    throw MalformedDocument(sax.field(), sax.failed() ? sax.message() : std::string("malformed JSON"));
  return root;
}

std::string to_json_text(const json& value, int indent) {
  return value.dump(indent, ' ', false, json::error_handler_t::replace);
}

}  // namespace flutterlab::server
