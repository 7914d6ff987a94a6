// The strict JSON reader at the service's edge (server/json/json_text): what nlohmann::json accepts
// silently or reports without a field is refused, naming where; what it accepts rightly is unchanged.
#include "server/json/json_text.hpp"

#include <gtest/gtest.h>

#include <random>

using flutterlab::MalformedDocument;
using flutterlab::server::parse_strict_json;
using flutterlab::server::to_json_text;
using nlohmann::json;

namespace {
/// The field of the MalformedDocument that parsing `text` throws; "<accepted>" when it parses.
std::string refused_field(const std::string& text) {
  try {
    parse_strict_json(text);
  } catch (const MalformedDocument& e) {
    return e.errors().empty() ? "" : e.errors().front().field;
  }
  return "<accepted>";
}
}  // namespace

TEST(StrictJson, WellFormedDocumentsReadAsNlohmannReadsThem) {
  for (const char* text :
       {R"({"kind": "steady", "flow": {"mach": 0.8, "alpha_deg": -1.25e0}})", "[1, 2.5, -3, true, null]",
        R"({"a": [[], {}], "b": "\u00e9\ud83d\ude00", "c": 18446744073709551615})", "  0  "})
    EXPECT_EQ(parse_strict_json(text), json::parse(text)) << text;
}

TEST(StrictJson, NestingDeeperThanTheLimitIsRefusedWithoutRecursion) {
  // 10^5 levels (the issue's 200 KB body) and every depth just past the limit, of either bracket.
  for (int depth : {65, 66, 100, 100000}) {
    for (const char* open_close : {"[]", "{}"}) {
      std::string text;
      for (int i = 0; i < depth; ++i) text += open_close[0] == '[' ? "[" : "{\"a\":";
      text += "0";
      for (int i = 0; i < depth; ++i) text += open_close[1];
      EXPECT_THROW(parse_strict_json(text), MalformedDocument) << depth << open_close;
    }
  }
  std::string ok;
  for (int i = 0; i < 64; ++i) ok += "[";
  for (int i = 0; i < 64; ++i) ok += "]";
  EXPECT_NO_THROW(parse_strict_json(ok));
  // The refusal names the list that went too deep: flow.x[0][0]...
  std::string deep = R"({"flow": {"x": )";
  for (int i = 0; i < 70; ++i) deep += "[";
  EXPECT_EQ(refused_field(deep).rfind("flow.x[0][0]", 0), 0u) << refused_field(deep);
}

TEST(StrictJson, ADuplicateKeyIsRefusedNamingItsPath) {
  EXPECT_EQ(refused_field(R"({"preset": "fig3", "preset": "fig4"})"), "preset");
  EXPECT_EQ(refused_field(R"({"flow": {"mach": 0.3, "mach": 0.8}})"), "flow.mach");
  EXPECT_EQ(refused_field(R"({"sweep": {"mach": [0.5, {"a": 1, "a": 2}]}})"), "sweep.mach[1].a");
  // The same key in two different objects is not a duplicate.
  EXPECT_EQ(refused_field(R"({"flow": {"mach": 0.3}, "speed": {"mach": 1}})"), "<accepted>");
}

TEST(StrictJson, NumbersBeyondADoubleAreRefusedNamingTheField) {
  EXPECT_EQ(refused_field(R"({"flow": {"mach": 1e400}})"), "flow.mach");
  EXPECT_EQ(refused_field(R"({"speed": {"ubar": -1e309}})"), "speed.ubar");
  EXPECT_EQ(refused_field(R"({"sweep": {"mach": [0.5, 0.6, 2e308]}})"), "sweep.mach[2]");
  EXPECT_EQ(refused_field("1e400"), "");
  EXPECT_EQ(refused_field(R"({"x": 1.7e308})"), "<accepted>");
}

TEST(StrictJson, BytesAfterTheDocumentAreRefusedANulIncluded) {
  for (const std::string& text : {std::string("{}\0{\"kind\":1}", 12), std::string("{}\0", 3),
                                  std::string("{} {}"), std::string("{}x"), std::string("{\"a\":\"\0\"}", 9)})
    EXPECT_THROW(parse_strict_json(text), MalformedDocument) << json(text).dump();
}

TEST(StrictJson, InvalidUtf8InAStringIsRefused) {
  EXPECT_THROW(parse_strict_json("{\"kind\": \"\xff\"}"), MalformedDocument);
  EXPECT_THROW(parse_strict_json("{\"\xc3\": 1}"), MalformedDocument);
}

TEST(StrictJson, RandomBytesNeverEscapeAsAnythingButMalformedDocument) {
  std::mt19937 rng(15);
  const std::string alphabet = "{}[]\":,.0123456789eE+-truefalsn \\u\x00\xff\xc3\x80";
  for (int trial = 0; trial < 20000; ++trial) {
    std::string text(rng() % 40, ' ');
    for (char& ch : text) ch = alphabet[rng() % alphabet.size()];
    try {
      parse_strict_json(text);
    } catch (const MalformedDocument&) {
    }
  }
}

TEST(StrictJson, TextOutReplacesInvalidUtf8InsteadOfThrowing) {
  const json doc = {{"detail", "no route GET /\xff\xfe"}};
  EXPECT_THROW((void)doc.dump(), json::type_error);
  const std::string text = to_json_text(doc);
  EXPECT_EQ(json::parse(text)["detail"], "no route GET /\xef\xbf\xbd\xef\xbf\xbd");
}
