// The targets CSV (FORMATS.md "Targets file"): `x,y` per line, blank and # lines skipped,
// errors naming the line.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "landsite/io.hpp"

namespace landsite {
namespace {

std::vector<Vec2> parse_ok(std::string_view text) {
  Expected<std::vector<Vec2>> r = parse_targets(text);
  EXPECT_TRUE(r.has_value()) << (r ? "" : r.error().message());
  return r ? *r : std::vector<Vec2>{};
}

TEST(Targets, OnePointPerLineInFileOrder) {
  const std::vector<Vec2> t = parse_ok("1,2\n3.5,-4\n-0.25,1e2\n");
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0], (Vec2{1, 2}));
  EXPECT_EQ(t[1], (Vec2{3.5, -4}));
  EXPECT_EQ(t[2], (Vec2{-0.25, 100}));
}

TEST(Targets, BlankAndCommentLinesAreSkipped) {
  const std::vector<Vec2> t = parse_ok("# x,y\n\n  \n6,8.5\n   # indented comment\n7,9");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0], (Vec2{6, 8.5}));
  EXPECT_EQ(t[1], (Vec2{7, 9}));  // no newline at the end of the file
}

TEST(Targets, SpacesCarriageReturnsAndPlusSignsAreAccepted) {
  const std::vector<Vec2> t = parse_ok(" 1 , 2 \r\n+3,\t+4\r\n");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0], (Vec2{1, 2}));
  EXPECT_EQ(t[1], (Vec2{3, 4}));
}

TEST(Targets, DecimalTextIsReadToTheNearestDouble) {
  const std::vector<Vec2> t = parse_ok("0.1,0.30000000000000004\n");
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].x, 0.1);
  EXPECT_EQ(t[0].y, 0.1 + 0.2);
}

struct BadTargets {
  const char* name;
  const char* text;
  const char* item;
  const char* reason;
};

class BadTargetsTest : public ::testing::TestWithParam<BadTargets> {};

TEST_P(BadTargetsTest, IsRejectedNamingTheLine) {
  const BadTargets& c = GetParam();
  const Expected<std::vector<Vec2>> r = parse_targets(c.text);
  ASSERT_FALSE(r.has_value()) << c.name;
  EXPECT_EQ(r.error().item, c.item) << r.error().message();
  EXPECT_NE(r.error().detail.find(c.reason), std::string::npos) << r.error().message();
  for (const char ch : r.error().message()) EXPECT_TRUE(ch >= 0x20 && ch < 0x7f);
}

INSTANTIATE_TEST_SUITE_P(
    AllCases, BadTargetsTest,
    ::testing::Values(BadTargets{"one_number", "1,2\n3\n", "line 2", "expected x,y"},
                      BadTargets{"three_numbers", "1,2\n\n3,4,5\n", "line 3", "more fields"},
                      BadTargets{"not_a_number", "# header\nx,y\n", "line 2",
                                 "x 'x' is not a number"},
                      BadTargets{"y_not_a_number", "1,abc\n", "line 1", "y 'abc' is not a number"},
                      BadTargets{"trailing_text", "1,2m\n", "line 1", "'2m' is not a number"},
                      BadTargets{"missing_x", ",2\n", "line 1", "x is missing"},
                      BadTargets{"missing_y", "1,\n", "line 1", "y is missing"},
                      BadTargets{"infinity", "inf,2\n", "line 1", "not a finite number"},
                      BadTargets{"nan", "1,nan\n", "line 1", "not a finite number"},
                      BadTargets{"overflow", "1,2\n1e400,2\n", "line 2", "out of the range"},
                      BadTargets{"too_large", "1e300,2\n", "line 1", "too large"},
                      BadTargets{"semicolon", "1;2\n", "line 1", "expected x,y"},
                      BadTargets{"double_sign", "+-1,2\n", "line 1", "not a number"},
                      BadTargets{"binary_junk", "\x01\x02,\xff\xfe\n", "line 1", "is not a number"},
                      BadTargets{"empty_file", "", "", "no targets"},
                      BadTargets{"only_comments", "# nothing\n\n", "", "no targets"}),
    [](const ::testing::TestParamInfo<BadTargets>& param) {
      return std::string(param.param.name);
    });

TEST(Targets, LoadTargetsReportsFileErrorsAsIo) {
  const Expected<std::vector<Vec2>> r = load_targets("/nonexistent/landsite/targets.csv");
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().code, ErrorCode::kIo);
}

}  // namespace
}  // namespace landsite
