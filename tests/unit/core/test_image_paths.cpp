// The two image readers give the same samples: the built-in stb_image path
// and the OpenImageIO module (src/core/image.cpp), on every bundled texture
// and on files written by OpenImageIO's own oiiotool (8/16-bit PNG in every
// channel layout, JPEG, BMP, TGA, HDR, odd sizes, noise). The mip chain's
// own halving gives OpenImageIO's box resize bit for bit.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "crackkit/error.hpp"
#include "crackkit/image.hpp"

using namespace crackkit;
namespace fs = std::filesystem;

namespace {
std::string data(const std::string& rel) { return std::string(CRACKKIT_SOURCE_DIR) + "/data/" + rel; }

bool same_bits(const Grey& a, const Grey& b) {
  return a.width == b.width && a.height == b.height && a.v.size() == b.v.size() &&
         std::memcmp(a.v.data(), b.v.data(), a.v.size() * sizeof(float)) == 0;
}

size_t first_diff(const Grey& a, const Grey& b) {
  for (size_t i = 0; i < std::min(a.v.size(), b.v.size()); ++i)
    if (std::memcmp(&a.v[i], &b.v[i], sizeof(float)) != 0) return i;
  return std::min(a.v.size(), b.v.size());
}

// Reads `path` through both readers with `channel` and expects the same bits.
void expect_same(const std::string& path, const std::string& channel = "auto") {
  SCOPED_TRACE(path + " --channel " + channel);
  StrengthTexture l = read_strength_texture(path, channel, false, ImageReader::light);
  StrengthTexture o = read_strength_texture(path, channel, false, ImageReader::oiio);
  EXPECT_EQ(l.source_channels, o.source_channels);
  EXPECT_EQ(l.channel_used, o.channel_used);
  ASSERT_EQ(l.image.width, o.image.width);
  ASSERT_EQ(l.image.height, o.image.height);
  size_t i = first_diff(l.image, o.image);
  EXPECT_TRUE(same_bits(l.image, o.image)) << "first difference at sample " << i << ": " << l.image.v[i] << " vs "
                                           << o.image.v[i];
  // The automatic reader is one of the two.
  StrengthTexture a = read_strength_texture(path, channel);
  EXPECT_TRUE(same_bits(a.image, o.image));
}

class Generated : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("crackkit-image-paths-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  // Runs oiiotool with `args`, writing `name` in the temporary folder.
  static std::string make(const std::string& name, const std::string& args) {
    std::string out = (dir_ / name).string();
    std::string cmd = "oiiotool " + args + " -o '" + out + "' >/dev/null 2>&1";
    if (std::system(cmd.c_str()) != 0) ADD_FAILURE() << "oiiotool failed: " << cmd;
    return out;
  }
  static fs::path dir_;
};
fs::path Generated::dir_;
}  // namespace

TEST(ImagePaths, EveryBundledTexture) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(data("textures"))) {
    if (e.path().extension() != ".png") continue;
    expect_same(e.path().string());
    // Channel 0 of an image with alpha is premultiplied colour: the module's.
    StrengthTexture a = read_strength_texture(e.path().string(), "0");
    StrengthTexture o = read_strength_texture(e.path().string(), "0", false, ImageReader::oiio);
    EXPECT_TRUE(same_bits(a.image, o.image)) << e.path();
    ++n;
  }
  EXPECT_GE(n, 9);
}

TEST_F(Generated, PngEveryLayoutAndDepth) {
  const std::string fig = data("textures/fig35.png"), fbm = data("textures/fbm.png");
  // grey, grey+alpha, RGB, RGBA; 8 and 16 bits; odd sizes; uniform noise over all values.
  for (const char* depth : {"uint8", "uint16"}) {
    std::string d = depth;
    expect_same(make("g_" + d + ".png", "'" + fig + "' -d " + d));
    expect_same(make("rgb_" + d + ".png", "'" + fig + "' '" + fbm + "' --chappend '" + fig + "' --chappend -d " + d));
    std::string rgb = (dir_ / ("rgb_" + d + ".png")).string();
    expect_same(rgb, "luma");
    expect_same(rgb, "1");
    expect_same(make("ga_" + d + ".png", "'" + fig + "' '" + fbm + "' --chappend --chnames Y,A -d " + d));
    expect_same(make("rgba_" + d + ".png", "'" + rgb + "' '" + fbm + "' --chappend --chnames R,G,B,A -d " + d));
    expect_same((dir_ / ("rgba_" + d + ".png")).string(), "alpha");
    expect_same(make("noise_" + d + ".png", "--pattern noise:type=uniform:min=0:max=1 67x45 3 -d " + d));
    expect_same(make("noise1_" + d + ".png", "--pattern noise:type=uniform:min=0:max=1 255x2 1 -d " + d));
  }
}

TEST_F(Generated, JpegBmpTgaHdr) {
  const std::string fig = data("textures/fig35.png"), fbm = data("textures/fbm.png");
  std::string rgb = "'" + fig + "' '" + fbm + "' --chappend '" + fig + "' --chappend";
  expect_same(make("g.jpg", "'" + fig + "'"));
  expect_same(make("rgb.jpg", rgb));
  expect_same(make("rgb444.jpg", rgb + " --attrib jpeg:subsampling 4:4:4"));
  expect_same(make("prog.jpg", "--pattern noise:type=uniform:min=0:max=1 67x45 3 --attrib jpeg:progressive 1"));
  expect_same(make("rgb.bmp", rgb));
  expect_same(make("rgb.tga", rgb));
  expect_same(make("g.tga", "'" + fig + "'"));
  expect_same(make("rgb.hdr", rgb + " -d float"));
  expect_same(make("noise.hdr", "--pattern noise:type=uniform:min=0:max=4 33x17 3 -d float --clamp:min=0 "));
}

TEST_F(Generated, OpenImageIOOnlyFormatsNeedTheModule) {
  const std::string fig = data("textures/fig35.png");
  for (const char* f : {"f.tif", "f.exr", "h.tif"}) {
    std::string p = make(f, "'" + fig + "' -d " + (std::string(f) == "h.tif" ? "half" : "float"));
    EXPECT_THROW(read_strength_texture(p, "auto", false, ImageReader::light), Error) << p;
    StrengthTexture t = read_strength_texture(p);
    StrengthTexture png = read_strength_texture(fig);
    EXPECT_TRUE(same_bits(t.image, png.image)) << p;  // 8-bit values survive float and half exactly
  }
}

TEST(ImagePaths, MipHalvingIsOpenImageIOsBoxResize) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (auto [w, h] : std::vector<std::pair<int, int>>{{256, 256}, {2, 2}, {64, 2}, {2, 64}, {130, 96}, {512, 384}}) {
    Grey g;
    g.width = w;
    g.height = h;
    g.v.resize(size_t(w) * h);
    for (float& x : g.v) x = u(rng);
    SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
    // Automatic: the own halving for every even level, the module for the
    // rest (a level of width or height 1); the first levels are even.
    EXPECT_NO_THROW(mip_chain(g, 2, ImageReader::light));
    auto own = mip_chain(g, 12);
    auto ref = mip_chain(g, 12, ImageReader::oiio);
    ASSERT_EQ(own.size(), ref.size());
    for (size_t k = 0; k < own.size(); ++k) EXPECT_TRUE(same_bits(own[k], ref[k])) << "level " << k;
  }
  // Bundled textures: four levels, as cracklayer builds them.
  for (const char* t : {"fig35", "fbm16", "wood", "flat2"}) {
    Grey g = read_strength_texture(data(std::string("textures/") + t + ".png")).image;
    auto own = mip_chain(g, 6, ImageReader::light);  // 256 -> 8: all exact halvings
    auto ref = mip_chain(g, 6, ImageReader::oiio);
    ASSERT_EQ(own.size(), ref.size());
    for (size_t k = 0; k < own.size(); ++k) EXPECT_TRUE(same_bits(own[k], ref[k])) << t << " level " << k;
  }
}

TEST(ImagePaths, OddSizesGoToTheModuleAndMatch) {
  Grey g;
  g.width = 257;
  g.height = 129;
  g.v.resize(size_t(g.width) * g.height);
  for (size_t i = 0; i < g.v.size(); ++i) g.v[i] = float(i % 97) / 96.0f;
  EXPECT_THROW(mip_chain(g, 3, ImageReader::light), Error);
  auto a = mip_chain(g, 3);
  auto r = mip_chain(g, 3, ImageReader::oiio);
  ASSERT_EQ(a.size(), 3u);
  for (size_t k = 0; k < a.size(); ++k) EXPECT_TRUE(same_bits(a[k], r[k]));
}

// Pictures keep the pixels OpenImageIO wrote: each float becomes
// lround(clamp(v, 0, 1) * 255), and the PNG holds exactly those bytes.
TEST(ImagePaths, PicturesHoldTheRoundedPixels) {
  const int w = 256, h = 64;
  Canvas c(w, h);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-0.1f, 1.1f);
  std::vector<float> want;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      // rows 0-3: every k/255 and the halfway points around it; then random values
      float v[3];
      for (int ch = 0; ch < 3; ++ch) {
        int k = x;
        if (y == 0) v[ch] = k / 255.0f;
        else if (y == 1) v[ch] = (k + 0.5f) / 255.0f;
        else if (y == 2) v[ch] = std::nextafter((k + 0.5f) / 255.0f, 0.0f);
        else if (y == 3) v[ch] = ch == 0 ? std::nanf("") : ch == 1 ? -1.0f : 7.0f;
        else v[ch] = u(rng);
      }
      c.pixel(x, y, {v[0], v[1], v[2]});
    }
  for (float v : c.rgb()) want.push_back(static_cast<float>(static_cast<unsigned char>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f))));
  fs::path dir = fs::temp_directory_path() / ("crackkit-pictures-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const char* name : {"p.png", "p.bmp", "p.tga"}) {
    std::string path = (dir / name).string();
    c.save_png(path);
    // Channel 0, 1 and 2 through the built-in reader and through OpenImageIO.
    for (int ch = 0; ch < 3; ++ch)
      for (ImageReader r : {ImageReader::light, ImageReader::oiio}) {
        StrengthTexture t = read_strength_texture(path, std::to_string(ch), false, r);
        ASSERT_EQ(t.image.width, w);
        ASSERT_EQ(t.image.height, h);
        for (size_t i = 0; i < t.image.v.size(); ++i)
          ASSERT_EQ(t.image.v[i], want[i * 3 + ch] * (1.0f / 255.0f)) << name << " pixel " << i << " channel " << ch;
      }
    // The same pixels give the same bytes.
    std::string again = (dir / ("again_" + std::string(name))).string();
    c.save_png(again);
    EXPECT_EQ(read_strength_texture(path).sha256, read_strength_texture(again).sha256) << name;
  }
  fs::remove_all(dir);
}
