// Pictures: a PNG is read back with Cairo and checked at pixels whose colour is known by
// construction (the target is red, a hazard's interior grey, a rotated footprint blue only where
// the true rotation puts it); SVG and PDF are checked for being complete documents; every
// failure leaves the destination folder as it was.

#include "landsite/render.hpp"

#include <cairo.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "io/render_layout.hpp"
#include "support/files.hpp"
#include "support/unprivileged.hpp"

namespace landsite {
namespace {

namespace fs = std::filesystem;
using testing::slurp;

ConvexPolygon poly(std::vector<Vec2> pts) {
  auto p = ConvexPolygon::from_points(pts);
  EXPECT_TRUE(p.has_value());
  return std::move(p).value();
}

// Region 20 x 10; one hazard [2, 6] x [2, 6]; a thin lander bar [-2, 2] x [-0.2, 0.2].
Scenario make_scenario() {
  Scenario s;
  s.name = "render test";
  s.region = {{0.0, 0.0}, {20.0, 10.0}};
  s.lander.push_back(poly({{-2.0, -0.2}, {2.0, -0.2}, {2.0, 0.2}, {-2.0, 0.2}}));
  s.hazards.push_back(poly({{2.0, 2.0}, {6.0, 2.0}, {6.0, 6.0}, {2.0, 6.0}}));
  s.target = Vec2{10.0, 8.0};
  return s;
}

// A fresh empty folder per test, removed afterwards.
class RenderTest : public ::testing::Test {
 protected:
  [[nodiscard]] std::vector<fs::path> entries() const {
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(dir_)) out.push_back(e.path().filename());
    return out;
  }
  testing::TempDir tmp_;
  const fs::path dir_ = tmp_.path();
};

struct Rgb {
  double r, g, b;
};

class Image {
 public:
  explicit Image(const fs::path& png)
      : surface_(cairo_image_surface_create_from_png(png.c_str())) {}
  ~Image() { cairo_surface_destroy(surface_); }
  Image(const Image&) = delete;
  Image& operator=(const Image&) = delete;

  [[nodiscard]] bool ok() const {
    return cairo_surface_status(surface_) == CAIRO_STATUS_SUCCESS &&
           (format() == CAIRO_FORMAT_ARGB32 || format() == CAIRO_FORMAT_RGB24);
  }
  [[nodiscard]] int width() const { return cairo_image_surface_get_width(surface_); }
  [[nodiscard]] int height() const { return cairo_image_surface_get_height(surface_); }
  /// The colour of the pixel that holds point `px` (pixel coordinates), on white.
  [[nodiscard]] Rgb at(Vec2 px) const {
    const int x = static_cast<int>(std::floor(px.x));
    const int y = static_cast<int>(std::floor(px.y));
    EXPECT_TRUE(x >= 0 && x < width() && y >= 0 && y < height()) << x << "," << y;
    const unsigned char* row =
        cairo_image_surface_get_data(surface_) + y * cairo_image_surface_get_stride(surface_);
    std::uint32_t v;
    std::memcpy(&v, row + 4 * x, 4);
    const double a = format() == CAIRO_FORMAT_ARGB32 ? ((v >> 24) & 0xff) / 255.0 : 1.0;
    // Premultiplied: composite over white.
    const auto ch = [&](int shift) { return ((v >> shift) & 0xff) / 255.0 + (1.0 - a); };
    return {ch(16), ch(8), ch(0)};
  }

 private:
  [[nodiscard]] cairo_format_t format() const { return cairo_image_surface_get_format(surface_); }
  cairo_surface_t* surface_;
};

bool is_red(Rgb c) { return c.r > 0.8 && c.g < 0.2 && c.b < 0.2; }
bool is_grey(Rgb c) {
  return std::abs(c.r - c.g) < 0.02 && std::abs(c.g - c.b) < 0.02 && c.r > 0.35 && c.r < 0.75;
}
bool is_white(Rgb c) { return c.r > 0.97 && c.g > 0.97 && c.b > 0.97; }
bool is_dark(Rgb c) { return c.r < 0.5 && c.g < 0.5 && c.b < 0.5; }
bool near_colour(Rgb c, unsigned rgb) {
  return std::abs(c.r - ((rgb >> 16) & 0xff) / 255.0) < 0.02 &&
         std::abs(c.g - ((rgb >> 8) & 0xff) / 255.0) < 0.02 &&
         std::abs(c.b - (rgb & 0xff) / 255.0) < 0.02;
}

RenderOptions options_with_pose(const Scenario& s) {
  RenderOptions o;
  o.target = s.target;
  // Rotated by 90 degrees: the bar stands upright over (14, 5).
  o.poses.push_back({Pose2{{14.0, 5.0}, kPi / 2}, "upright", true, 0x1f5fd6});
  return o;
}

TEST_F(RenderTest, PngIsWrittenAndShowsWhatWasDrawn) {
  const Scenario s = make_scenario();
  const RenderOptions o = options_with_pose(s);
  const fs::path out = dir_ / "landing.png";
  ASSERT_TRUE(render_to_file(s, o, out).has_value());
  const auto layout = picture_layout(s, o);
  ASSERT_TRUE(layout.has_value());

  const Image img(out);
  ASSERT_TRUE(img.ok());
  EXPECT_EQ(img.width(), 800);
  EXPECT_EQ(img.height(), layout->height_px);
  EXPECT_TRUE(is_red(img.at(layout->to_pixel(*s.target))));
  EXPECT_TRUE(is_grey(img.at(layout->to_pixel({4.0, 4.0}))));
  EXPECT_TRUE(is_grey(img.at(layout->to_pixel({2.5, 5.5}))));
  // True rotation: the upright bar covers (14, 6.5) but not (15.5, 5), which is inside the
  // enclosing circle (radius ~2.01) yet off the footprint.
  EXPECT_TRUE(near_colour(img.at(layout->to_pixel({14.0, 6.5})), 0x1f5fd6));
  EXPECT_TRUE(near_colour(img.at(layout->to_pixel({14.0, 3.5})), 0x1f5fd6));
  EXPECT_TRUE(is_white(img.at(layout->to_pixel({15.5, 5.0}))));
  EXPECT_TRUE(is_white(img.at(layout->to_pixel({12.5, 5.0}))));
  // The enclosing circle (black) at its rightmost point, radius = lander radius.
  const double r = s.lander_radius();
  EXPECT_TRUE(is_dark(img.at(layout->to_pixel({14.0 + r, 5.0}))));
  // Empty map far from everything stays white.
  EXPECT_TRUE(is_white(img.at(layout->to_pixel({10.0, 2.0}))));
  EXPECT_EQ(entries().size(), 1U);  // no temporary file left beside it
}

TEST_F(RenderTest, YAxisPointsUp) {
  const Scenario s = make_scenario();
  const auto layout = picture_layout(s, options_with_pose(s));
  ASSERT_TRUE(layout.has_value());
  const Vec2 lo = layout->to_pixel(s.region.min);
  const Vec2 hi = layout->to_pixel(s.region.max);
  EXPECT_GT(lo.y, hi.y);  // larger y in S is higher in the picture
  EXPECT_LT(lo.x, hi.x);
  // The picture holds the region, with the aspect ratio of S (equal scales).
  EXPECT_NEAR((lo.y - hi.y) / (hi.x - lo.x), 0.5, 1e-12);
  for (Vec2 p : {lo, hi}) {
    EXPECT_GT(p.x, 0.0);
    EXPECT_LT(p.x, layout->width_px);
    EXPECT_GT(p.y, 0.0);
    EXPECT_LT(p.y, layout->height_px);
  }

  // A hazard only in the upper half of S is drawn in the upper half of the plot.
  Scenario upper = s;
  upper.hazards = {poly({{1.0, 8.0}, {3.0, 8.0}, {3.0, 9.5}, {1.0, 9.5}})};
  const fs::path out = dir_ / "upper.png";
  ASSERT_TRUE(render_to_file(upper, RenderOptions{}, out).has_value());
  const auto plain = picture_layout(upper, RenderOptions{});
  ASSERT_TRUE(plain.has_value());
  const Image img(out);
  ASSERT_TRUE(img.ok());
  const Vec2 top_left = plain->to_pixel({2.0, 9.0});
  EXPECT_TRUE(is_grey(img.at(top_left)));
  EXPECT_TRUE(is_white(img.at(plain->to_pixel({2.0, 1.0}))));  // its mirror image is empty
  EXPECT_LT(top_left.y, 0.5 * img.height());
}

TEST_F(RenderTest, CircleRadiusOptionAndColours) {
  const Scenario s = make_scenario();
  RenderOptions o;
  o.circle_radius = 3.0;
  o.poses.push_back({Pose2{{14.0, 5.0}, 0.0}, "", true, 0xd62f1f});
  o.poses.push_back({Pose2{{9.0, 5.0}, kPi / 2}, "second", false, 0x2fa84f});
  const fs::path out = dir_ / "two.png";
  ASSERT_TRUE(render_to_file(s, o, out).has_value());
  const auto layout = picture_layout(s, o);
  ASSERT_TRUE(layout.has_value());
  const Image img(out);
  ASSERT_TRUE(img.ok());
  EXPECT_TRUE(near_colour(img.at(layout->to_pixel({15.5, 5.0})), 0xd62f1f));
  EXPECT_TRUE(near_colour(img.at(layout->to_pixel({9.0, 6.5})), 0x2fa84f));
  EXPECT_TRUE(is_dark(img.at(layout->to_pixel({17.0, 5.0}))));        // circle of radius 3
  EXPECT_TRUE(is_white(img.at(layout->to_pixel({14.0, 7.01}))));      // not the lander radius
  EXPECT_TRUE(is_white(img.at(layout->to_pixel({9.0, 5.0 + 3.0}))));  // show_circle = false
}

TEST_F(RenderTest, SvgAndPdfAreCompleteDocuments) {
  const Scenario s = make_scenario();
  const RenderOptions o = options_with_pose(s);
  ASSERT_TRUE(render_to_file(s, o, dir_ / "landing.svg").has_value());
  ASSERT_TRUE(render_to_file(s, o, dir_ / "landing.PDF").has_value());
  const std::string svg = slurp(dir_ / "landing.svg");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0U);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("width=\"800"), std::string::npos);
  const auto end = svg.find_last_not_of(" \n");
  ASSERT_NE(end, std::string::npos);
  EXPECT_EQ(svg.substr(end - 5, 6), "</svg>");
  const std::string pdf = slurp(dir_ / "landing.PDF");
  EXPECT_EQ(pdf.rfind("%PDF-", 0), 0U);
  EXPECT_NE(pdf.find("%%EOF", pdf.size() - 16), std::string::npos);
  EXPECT_EQ(entries().size(), 2U);
}

TEST_F(RenderTest, OverwritesAnExistingFileWhole) {
  const Scenario s = make_scenario();
  const fs::path out = dir_ / "landing.svg";
  { std::ofstream(out) << std::string(1 << 20, 'x'); }
  ASSERT_TRUE(render_to_file(s, options_with_pose(s), out).has_value());
  const std::string svg = slurp(out);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0U);
  EXPECT_EQ(svg.find('x' + std::string(100, 'x')), std::string::npos);
  EXPECT_EQ(entries().size(), 1U);
}

TEST_F(RenderTest, BadExtensionIsAUsageErrorAndWritesNothing) {
  const Scenario s = make_scenario();
  const std::pair<const char*, const char*> cases[] = {
      {"landing.bmp", "'.bmp'"}, {"landing", "no extension"}, {"landing.svg.txt", "'.txt'"}};
  for (const auto& [name, words] : cases) {
    const auto err = render_to_file(s, options_with_pose(s), dir_ / name);
    ASSERT_FALSE(err.has_value()) << name;
    EXPECT_EQ(err.error().code, ErrorCode::kUsage);
    // The caller names the file; the error says what is wrong with it.
    EXPECT_TRUE(err.error().item.empty()) << err.error().item;
    EXPECT_NE(err.error().detail.find(words), std::string::npos) << err.error().detail;
  }
  EXPECT_TRUE(entries().empty());
}

TEST_F(RenderTest, BadOptionsAreUsageErrorsAndWriteNothing) {
  const Scenario s = make_scenario();
  RenderOptions narrow;
  narrow.width_px = 4;
  RenderOptions nan_pose;
  nan_pose.poses.push_back({Pose2{{std::nan(""), 1.0}, 0.0}, "", true, 0});
  RenderOptions bad_radius;
  bad_radius.circle_radius = -1.0;
  RenderOptions bad_target;
  bad_target.target = Vec2{kInf, 0.0};
  for (const RenderOptions& o : {narrow, nan_pose, bad_radius, bad_target}) {
    const auto err = render_to_file(s, o, dir_ / "landing.png");
    ASSERT_FALSE(err.has_value());
    EXPECT_EQ(err.error().code, ErrorCode::kUsage) << err.error().message();
  }
  EXPECT_TRUE(entries().empty());
}

TEST_F(RenderTest, UnwritableFolderIsAnIoError) {
  const Scenario s = make_scenario();
  const RenderOptions o = options_with_pose(s);
  // A folder that does not exist; a "folder" that is a file.
  const auto missing = render_to_file(s, o, dir_ / "no" / "such" / "landing.png");
  ASSERT_FALSE(missing.has_value());
  EXPECT_EQ(missing.error().code, ErrorCode::kIo);
  EXPECT_NE(missing.error().detail.find("such"), std::string::npos) << missing.error().detail;
  { std::ofstream(dir_ / "plain") << "x"; }
  const auto not_dir = render_to_file(s, o, dir_ / "plain" / "landing.svg");
  ASSERT_FALSE(not_dir.has_value());
  EXPECT_EQ(not_dir.error().code, ErrorCode::kIo);
  EXPECT_EQ(slurp(dir_ / "plain"), "x");
  // The destination is a folder: the rename fails and the temporary file is removed.
  fs::create_directory(dir_ / "taken.png");
  const auto is_dir = render_to_file(s, o, dir_ / "taken.png");
  ASSERT_FALSE(is_dir.has_value());
  EXPECT_EQ(is_dir.error().code, ErrorCode::kIo);
  EXPECT_TRUE(fs::is_empty(dir_ / "taken.png"));
  EXPECT_EQ(entries().size(), 2U);  // "plain" and "taken.png" only
  // A folder nobody may write in: /sys refuses even the superuser.
  if (fs::is_directory("/sys")) {
    const auto sys = render_to_file(s, o, "/sys/landsite-render-test.png");
    ASSERT_FALSE(sys.has_value());
    EXPECT_EQ(sys.error().code, ErrorCode::kIo);
  }
  // A read-only folder. Permissions do not bind the superuser: under root the render runs as
  // nobody (support/unprivileged.hpp).
  const fs::path ro = dir_ / "readonly";
  fs::create_directory(ro);
  testing::open_to_others(dir_);
  fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::others_read |
                          fs::perms::others_exec);
  const std::string denied = testing::run_unprivileged(
      [&] { return testing::outcome_line(render_to_file(s, o, ro / "landing.png")); });
  EXPECT_EQ(denied.rfind("io: ", 0), 0U) << denied;
  EXPECT_NE(denied.find("ermission denied"), std::string::npos) << denied;
  fs::permissions(ro, fs::perms::owner_all);
  EXPECT_TRUE(fs::is_empty(ro));
}

TEST_F(RenderTest, TallRegionKeepsAPictureOfBoundedSize) {
  Scenario s = make_scenario();
  s.region = {{0.0, 0.0}, {1.0, 1000.0}};
  const auto layout = picture_layout(s, RenderOptions{});
  ASSERT_TRUE(layout.has_value());
  EXPECT_LE(layout->plot_size_px.y, kMaxPlotAspect * 800 + 1e-9);
  EXPECT_LT(layout->height_px, 5 * 800);
  ASSERT_TRUE(render_to_file(s, {}, dir_ / "tall.png").has_value());
}

TEST_F(RenderTest, FarFromOriginScenario) {
  // 1e7 offsets: pixels are computed relative to the view, so nothing is lost.
  Scenario s = make_scenario();
  const Vec2 off{1e7, -1e7};
  s.region = {s.region.min + off, s.region.max + off};
  s.hazards = {poly(
      {Vec2{2.0, 2.0} + off, Vec2{6.0, 2.0} + off, Vec2{6.0, 6.0} + off, Vec2{2.0, 6.0} + off})};
  RenderOptions o;
  o.target = Vec2{10.0, 8.0} + off;
  const fs::path out = dir_ / "far.png";
  ASSERT_TRUE(render_to_file(s, o, out).has_value());
  const auto layout = picture_layout(s, o);
  ASSERT_TRUE(layout.has_value());
  const Image img(out);
  ASSERT_TRUE(img.ok());
  EXPECT_TRUE(is_red(img.at(layout->to_pixel(*o.target))));
  EXPECT_TRUE(is_grey(img.at(layout->to_pixel(Vec2{4.0, 4.0} + off))));
}

}  // namespace
}  // namespace landsite
