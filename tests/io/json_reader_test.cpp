// The JSON reader shared by every JSON input: errors name where they happened (line and column,
// or the path of the value), duplicate keys and overflowing numbers are refused.

#include "io/json_reader.hpp"

#include <gtest/gtest.h>

namespace landsite::json {
namespace {

TEST(JsonReader, ParsesAValidDocument) {
  const Expected<Json> j = parse(R"({"a": [1, 2.5], "b": {"c": "x"}})");
  ASSERT_TRUE(j) << j.error().message();
  EXPECT_EQ((*j)["a"][1].get<double>(), 2.5);
  EXPECT_EQ((*j)["b"]["c"].get<std::string>(), "x");
}

TEST(JsonReader, EmptyTextSaysWhatWasExpected) {
  const Expected<Json> j = parse("  \n", "a GeoJSON object");
  ASSERT_FALSE(j);
  EXPECT_EQ(j.error().code, ErrorCode::kParse);
  EXPECT_EQ(j.error().detail, "contains only white space (expected a GeoJSON object)");
  EXPECT_EQ(parse("").error().detail, "is empty (expected a JSON object)");
}

TEST(JsonReader, RepeatedKeyIsNamedByItsPath) {
  const Expected<Json> j = parse(R"({"a": {"b": [{"k": 1, "k": 2}]}})");
  ASSERT_FALSE(j);
  EXPECT_EQ(j.error().code, ErrorCode::kParse);
  EXPECT_EQ(j.error().item, "a.b[0].k");
  EXPECT_NE(j.error().detail.find("appears twice"), std::string::npos);
}

TEST(JsonReader, OverflowingNumberIsNamedByItsPath) {
  const Expected<Json> j = parse(R"({"p": [[0, 1], [2, 1e400]]})");
  ASSERT_FALSE(j);
  EXPECT_EQ(j.error().code, ErrorCode::kInvalid);
  EXPECT_EQ(j.error().item, "p[1][1]");
  EXPECT_NE(j.error().detail.find("overflows a double"), std::string::npos);
}

TEST(JsonReader, MalformedTextGivesLineColumnAndPath) {
  const Expected<Json> j = parse("{\"a\": [1,\n 2,, 3]}");
  ASSERT_FALSE(j);
  EXPECT_EQ(j.error().code, ErrorCode::kParse);
  EXPECT_EQ(j.error().item.rfind("line 2, column", 0), 0u) << j.error().item;
  EXPECT_NE(j.error().detail.find("(in a[2])"), std::string::npos) << j.error().detail;
  const Expected<Json> trailing = parse("{} x");
  ASSERT_FALSE(trailing);
  EXPECT_NE(trailing.error().detail.find("after the end"), std::string::npos);
}

TEST(JsonReader, ReadersNameTheItemAndTheTypeFound) {
  const Json j = Json::parse(R"({"n": "3", "p": [1, 2, 3], "big": 1e80, "ok": [1, -2]})");
  EXPECT_EQ(read_number(j["n"], "n", 1e75).error().detail, "must be a number, got a string");
  EXPECT_EQ(read_pair(j["p"], "p", 1e75).error().detail,
            "must be [x, y], two numbers; got a list of 3");
  EXPECT_NE(read_number(j["big"], "big", 1e75).error().detail.find("too large"), std::string::npos);
  EXPECT_EQ(*read_pair(j["ok"], "ok", 1e75), (Vec2{1, -2}));
  EXPECT_EQ(read_string(j["p"], "p").error().detail, "must be a string, got a list");
}

TEST(JsonReader, OptionTextIsWhatTheCommandLineWouldTake) {
  const Json j =
      Json::parse(R"({"s": "0.5,0.3", "b": true, "i": 12, "f": 0.1, "l": [0.5, 0.3, 30], "e": [], )"
                  R"("m": [1, "2"], "o": {}})");
  EXPECT_EQ(*read_option_text(j["s"], "s", false), "0.5,0.3");
  EXPECT_EQ(*read_option_text(j["b"], "b", false), "true");
  EXPECT_EQ(*read_option_text(j["i"], "i", false), "12");
  EXPECT_EQ(*read_option_text(j["f"], "f", false), "0.1");  // shortest round trip
  EXPECT_EQ(*read_option_text(j["l"], "l", true), "0.5,0.3,30");
  // A list only where the option takes one; never empty, numbers only.
  EXPECT_EQ(read_option_text(j["l"], "l", false).error().detail,
            "expected a number, a string or a boolean, got array");
  const Expected<std::string> empty = read_option_text(j["e"], "e", true);
  ASSERT_FALSE(empty);
  EXPECT_EQ(empty.error().item, "e");
  EXPECT_EQ(read_option_text(j["m"], "m", true).error().detail,
            "expected a list of finite numbers");
  EXPECT_EQ(read_option_text(j["o"], "o", true).error().code, ErrorCode::kInvalid);
}

TEST(JsonReader, PathsAndUnknownKeys) {
  EXPECT_EQ(member_path("", "a"), "a");
  EXPECT_EQ(member_path("a[2]", "b"), "a[2].b");
  EXPECT_EQ(element_path("a", 3), "a[3]");
  EXPECT_EQ(printable("a\x01z"), "a\\x01z");
  std::vector<std::string> warnings;
  warn_unknown(Json::parse(R"({"x": 1, "y": 2, "zz": 3})"), {"x", "y"}, "region", warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], "region.zz: unknown key, ignored");
}

}  // namespace
}  // namespace landsite::json
