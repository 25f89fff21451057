// The bundled strength textures (data/textures/), made procedurally and
// deterministically: the same program gives the same bytes. Strength
// convention of the whole toolchain: 1 = white = weak, 0 = black = strong.
//
// The report ("A Cracking Algorithm for Destructible 3D Objects", S. Workman,
// 2006) drew its test textures by hand; these are procedural stand-ins that
// keep the features it describes (fig 3.5, fig 3.7, alpha 1/3/4/6 test
// objects), plus fBm noise, wood grain and a 16-bit texture.
//
// Only crackdata includes this file (header-only so the tool stays one
// translation unit, as tools/CMakeLists.txt builds it).
#pragma once
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "crackkit/error.hpp"
#include "crackkit/files.hpp"
#include "crackkit/rng.hpp"

namespace crackdata {

// 2D gradient noise (Perlin 2002 "improved noise": quintic fade, gradients
// from a fixed table), permutation shuffled by Pcg32 so every seed gives its
// own, reproducible field. No trigonometry, so no libm differences.
class GradientNoise {
 public:
  explicit GradientNoise(uint64_t seed) {
    crackkit::Pcg32 rng(seed, 0x7e57u);
    for (int i = 0; i < 256; ++i) perm_[i] = static_cast<uint8_t>(i);
    for (int i = 255; i > 0; --i) std::swap(perm_[i], perm_[rng.below(static_cast<uint32_t>(i + 1))]);
    for (int i = 0; i < 256; ++i) perm_[256 + i] = perm_[i];
  }
  // About [-1, 1].
  double operator()(double x, double y) const {
    double fx = std::floor(x), fy = std::floor(y);
    int xi = static_cast<int>(fx) & 255, yi = static_cast<int>(fy) & 255;
    double dx = x - fx, dy = y - fy;
    double u = fade(dx), v = fade(dy);
    double n00 = grad(perm_[perm_[xi] + yi], dx, dy);
    double n10 = grad(perm_[perm_[xi + 1] + yi], dx - 1, dy);
    double n01 = grad(perm_[perm_[xi] + yi + 1], dx, dy - 1);
    double n11 = grad(perm_[perm_[xi + 1] + yi + 1], dx - 1, dy - 1);
    double a = n00 + u * (n10 - n00), b = n01 + u * (n11 - n01);
    return (a + v * (b - a)) * 1.41421356237;  // scale the +-sqrt(0.5) range to +-1
  }
  // Fractional Brownian motion: octaves of doubling frequency and halving
  // amplitude, normalised by the total amplitude (about [-1, 1]).
  double fbm(double x, double y, int octaves, double lacunarity = 2.0, double gain = 0.5) const {
    double sum = 0, amp = 1, norm = 0, f = 1;
    for (int o = 0; o < octaves; ++o) {
      // Offsetting each octave avoids every octave sharing the lattice origin.
      sum += amp * (*this)(x * f + 17.31 * o, y * f + 5.77 * o);
      norm += amp;
      amp *= gain;
      f *= lacunarity;
    }
    return sum / norm;
  }

 private:
  static double fade(double t) { return t * t * t * (t * (t * 6 - 15) + 10); }
  static double grad(uint8_t h, double x, double y) {
    static const double g[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1},
                                   {0.70710678118654752, 0.70710678118654752}, {-0.70710678118654752, 0.70710678118654752},
                                   {0.70710678118654752, -0.70710678118654752}, {-0.70710678118654752, -0.70710678118654752}};
    const double* v = g[h & 7];
    return v[0] * x + v[1] * y;
  }
  std::array<uint8_t, 512> perm_{};
};

inline double clamp01(double v) { return std::clamp(v, 0.0, 1.0); }
inline double smoothstep(double e0, double e1, double x) {
  double t = clamp01((x - e0) / (e1 - e0));
  return t * t * (3 - 2 * t);
}
// 1 inside the axis-aligned box [x0,x1]x[y0,y1], falling to 0 over `soft`.
inline double soft_box(double u, double v, double x0, double y0, double x1, double y1, double soft) {
  double dx = std::max({x0 - u, u - x1, 0.0}), dy = std::max({y0 - v, v - y1, 0.0});
  return 1.0 - smoothstep(0.0, soft, std::sqrt(dx * dx + dy * dy));
}

// An image being made: `channels` floats per pixel, row 0 = top.
struct Picture {
  int width = 0, height = 0, channels = 1;
  int bits = 8;  // 8 or 16 per channel in the PNG
  std::vector<float> px;
  Picture(int w, int h, int c, int b = 8) : width(w), height(h), channels(c), bits(b), px(size_t(w) * h * c) {}
  // Fills channel `c` from f(u, v), u,v in (0,1) at pixel centres, v downward.
  void fill(int c, const std::function<double(double, double)>& f) {
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x)
        px[(size_t(y) * width + x) * channels + c] = static_cast<float>(clamp01(f((x + 0.5) / width, (y + 0.5) / height)));
  }
};

// PNG through OpenImageIO, atomically. Samples are quantised here (round to
// nearest) rather than by OIIO so the bytes never depend on its dithering
// defaults. Straight (unassociated) alpha: the colour is written as given.
inline void write_png(const std::string& path, const Picture& p) {
  crackkit::AtomicOutput out(path);
  auto o = OIIO::ImageOutput::create(path);
  if (!o) crackkit::fail_write(path, "cannot create a PNG writer");
  OIIO::TypeDesc type = p.bits == 16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8;
  OIIO::ImageSpec spec(p.width, p.height, p.channels, type);
  if (p.channels == 4 || p.channels == 2) {
    spec.alpha_channel = p.channels - 1;
    spec.attribute("oiio:UnassociatedAlpha", 1);
  }
  spec.attribute("png:compressionLevel", 9);
  bool ok = o->open(out.temp_path(), spec);
  if (ok && p.bits == 16) {
    std::vector<uint16_t> q(p.px.size());
    for (size_t i = 0; i < q.size(); ++i) q[i] = static_cast<uint16_t>(std::lround(clamp01(p.px[i]) * 65535.0));
    ok = o->write_image(OIIO::TypeDesc::UINT16, q.data());
  } else if (ok) {
    std::vector<uint8_t> q(p.px.size());
    for (size_t i = 0; i < q.size(); ++i) q[i] = static_cast<uint8_t>(std::lround(clamp01(p.px[i]) * 255.0));
    ok = o->write_image(OIIO::TypeDesc::UINT8, q.data());
  }
  if (!ok || !o->close()) crackkit::fail_write(path, "cannot write PNG (" + o->geterror() + ")");
  out.commit();
}

struct TextureSpec {
  const char* file;
  const char* what;  // one line for --help, data/README.md and --list
  std::function<Picture()> make;
};

constexpr int kSize = 256;

// Report fig 3.5: a weak (bright) region top right, a bright strip from the
// centre to the left edge, a strong (dark) region top left, mid grey elsewhere.
inline Picture fig35() {
  GradientNoise n(35);
  Picture p(kSize, kSize, 1);
  p.fill(0, [&](double u, double v) {
    double s = 0.5;
    double dark = soft_box(u, v, 0.04, 0.04, 0.40, 0.38, 0.06);
    s += (0.08 - s) * dark;
    double du = (u - 0.76) / 0.20, dv = (v - 0.24) / 0.17;  // elliptical weak blob
    double weak = 1.0 - smoothstep(0.75, 1.0, std::sqrt(du * du + dv * dv));
    s += (0.92 - s) * weak;
    double strip = soft_box(u, v, -0.1, 0.485, 0.5, 0.515, 0.012);
    s += (0.98 - s) * strip;
    return s + 0.035 * n.fbm(u * 8, v * 8, 4);
  });
  return p;
}

// Report fig 3.7: rays and rings around the centre (a spider-web of weak
// lines on a strong ground), so cracks run outward and link around.
inline Picture radial() {
  GradientNoise n(37);
  Picture p(kSize, kSize, 1);
  const int rays = 12;
  const double w = 0.008;  // half width of a line in texture units (~2 px)
  p.fill(0, [&](double u, double v) {
    double x = u - 0.5, y = v - 0.5, r = std::sqrt(x * x + y * y);
    double a = std::atan2(y, x) / (2 * M_PI) * rays;  // in ray units
    double da = std::fabs(a - std::round(a)) * (2 * M_PI / rays);
    double ray_d = r * std::sin(std::min(da, M_PI / 2));  // distance to the nearest ray
    double ray = std::exp(-(ray_d / w) * (ray_d / w)) * smoothstep(0.02, 0.06, r);
    double ring = 0;
    for (double rk : {0.11, 0.22, 0.33, 0.44}) ring = std::max(ring, std::exp(-((r - rk) / w) * ((r - rk) / w)));
    double s = 0.22 + 0.72 * std::max(ray, 0.85 * ring);
    return s + 0.03 * n.fbm(u * 10, v * 10, 3);
  });
  return p;
}

// "alpha 1, straight cracks": two flat areas, strength in the ALPHA channel.
// RGB holds the inverse, so a reader that takes luminance instead of alpha
// gets the opposite picture and tests can tell.
inline Picture flat2() {
  Picture p(kSize, kSize, 4);
  auto alpha = [](double u, double) { return u < 0.45 ? 0.3 : 0.8; };
  for (int c = 0; c < 3; ++c) p.fill(c, [&](double u, double v) { return 1.0 - alpha(u, v); });
  p.fill(3, alpha);
  return p;
}

// Plate (report alpha 3), for the plate mesh's planar top-view UVs: a weak
// thin centre, a stronger foot ring, a strong thick rim, noise throughout.
inline Picture plate() {
  GradientNoise n(3);
  Picture p(kSize, kSize, 1);
  p.fill(0, [&](double u, double v) {
    double r = std::hypot(u - 0.5, v - 0.5) * 2;  // 1 at the plate's edge
    double s = 0.68;
    s += (0.38 - s) * (smoothstep(0.52, 0.56, r) - smoothstep(0.62, 0.66, r));  // foot ring
    s += (0.18 - s) * smoothstep(0.82, 0.88, r);                                 // rim
    s += (0.5 - s) * smoothstep(0.99, 1.01, r);                                  // outside
    return s + 0.07 * n.fbm(u * 6, v * 6, 5);
  });
  return p;
}

// Glass (report alpha 4; named glassy.png to keep it apart from the glass
// material): uniformly weak with fine, low-contrast noise, so cracks run
// straight and branch often.
inline Picture glassy() {
  GradientNoise n(4);
  Picture p(kSize, kSize, 1);
  p.fill(0, [&](double u, double v) { return 0.84 + 0.07 * n.fbm(u * 24, v * 24, 3); });
  return p;
}

// Bowl (report alpha 6): strong thick base in the centre, weaker thin walls
// towards the rim, with a slightly stronger rim lip and mottled noise.
inline Picture bowl() {
  GradientNoise n(6);
  Picture p(kSize, kSize, 1);
  p.fill(0, [&](double u, double v) {
    double r = std::hypot(u - 0.5, v - 0.5) * 2;
    double s = 0.22 + 0.55 * smoothstep(0.1, 0.8, r);
    s += (0.35 - s) * smoothstep(0.9, 0.97, r);
    return s + 0.09 * n.fbm(u * 5, v * 5, 5);
  });
  return p;
}

// fBm gradient noise, 6 octaves, contrast stretched to about [0.05, 0.95].
inline Picture fbm() {
  GradientNoise n(1001);
  Picture p(kSize, kSize, 1);
  p.fill(0, [&](double u, double v) { return 0.5 + 0.75 * n.fbm(u * 4, v * 4, 6); });
  return p;
}

// Wood grain: growth rings as streaks along x (the grain runs left-right),
// distorted by low-frequency noise, early wood weak and late wood strong,
// with fine fibres stretched along the grain.
inline Picture wood() {
  GradientNoise n(77), fib(78);
  Picture p(kSize, kSize, 1);
  p.fill(0, [&](double u, double v) {
    double t = v * 9 + 0.9 * n.fbm(u * 1.5, v * 3, 3);
    double f = t - std::floor(t);
    double late = smoothstep(0.55, 0.75, f) * (1 - smoothstep(0.85, 1.0, f));
    double s = 0.72 - 0.5 * late;
    return s + 0.08 * fib.fbm(u * 3, v * 90, 3);
  });
  return p;
}

// 16-bit greyscale fBm with smooth, low-frequency gradients: 8-bit quantising
// would show steps here, so it tests the 16-bit path of the readers.
inline Picture fbm16() {
  GradientNoise n(1616);
  Picture p(kSize, kSize, 1, 16);
  p.fill(0, [&](double u, double v) { return 0.5 + 0.7 * n.fbm(u * 2.5, v * 2.5, 4); });
  return p;
}

inline const std::vector<TextureSpec>& textures() {
  static const std::vector<TextureSpec> all = {
      {"fig35.png", "report fig 3.5: weak top-right blob, bright strip centre->left edge, strong top-left, mid grey", fig35},
      {"radial.png", "report fig 3.7: weak rays and rings around the centre on a strong ground", radial},
      {"flat2.png", "report alpha 1 (straight cracks): two flat areas (0.3 | 0.8), strength in ALPHA, RGB inverse", flat2},
      {"plate.png", "report alpha 3 (plate): weak centre, stronger foot ring, strong rim, noise", plate},
      {"glassy.png", "report alpha 4 (glass): uniformly weak with fine low-contrast noise", glassy},
      {"bowl.png", "report alpha 6 (bowl): strong base centre, weaker walls towards the rim, noise", bowl},
      {"fbm.png", "fBm gradient noise, 6 octaves", fbm},
      {"wood.png", "wood grain: growth-ring streaks along x, fine fibres", wood},
      {"fbm16.png", "16-bit greyscale smooth fBm (tests the >8-bit path)", fbm16},
  };
  return all;
}

}  // namespace crackdata
