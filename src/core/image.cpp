#include "crackkit/image.hpp"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>

#include "crackkit/error.hpp"
#include "crackkit/files.hpp"
#include "crackkit/json.hpp"

namespace crackkit {

namespace {
// OIIO's error texts hold one line per layer (format, libpng, ...); a tool's
// error is one line, so they are joined.
std::string one_line(std::string e) {
  while (!e.empty() && (e.back() == '\n' || e.back() == ' ')) e.pop_back();
  for (size_t p; (p = e.find('\n')) != std::string::npos;) e.replace(p, 1, "; ");
  return e;
}

// libpng reports decode errors by printing "libpng error: ..." on stderr itself
// before OIIO returns its own text (which we pass on, on one line); the tool's
// message is the one line a user should see, so fd 2 is muted while decoding.
class StderrMute {
 public:
  StderrMute() : saved_(::dup(2)) {
    int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (saved_ >= 0 && null >= 0) ::dup2(null, 2);
    if (null >= 0) ::close(null);
  }
  ~StderrMute() {
    if (saved_ >= 0) {
      ::dup2(saved_, 2);
      ::close(saved_);
    }
  }

 private:
  int saved_;
};
}  // namespace

float Grey::bilinear(double x, double y) const {
  x = std::clamp(x, 0.0, static_cast<double>(width - 1));
  y = std::clamp(y, 0.0, static_cast<double>(height - 1));
  int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  int x1 = std::min(x0 + 1, width - 1), y1 = std::min(y0 + 1, height - 1);
  double fx = x - x0, fy = y - y0;
  double top = at(x0, y0) * (1 - fx) + at(x1, y0) * fx;
  double bot = at(x0, y1) * (1 - fx) + at(x1, y1) * fx;
  return static_cast<float>(top * (1 - fy) + bot * fy);
}

StrengthTexture read_strength_texture(const std::string& path, const std::string& channel, bool invert) {
  StrengthTexture t;
  t.path = path;
  std::string bytes = read_file(path);  // also gives the unreadable-file message
  t.sha256 = sha256_hex(bytes);
  OIIO::Filesystem::IOMemReader mem(bytes.data(), bytes.size());
  OIIO::ImageSpec config;
  void* ptr = &mem;
  config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &ptr);
  StderrMute mute;
  auto in = OIIO::ImageInput::open(path, &config);
  if (!in) {
    std::string err = one_line(OIIO::geterror());
    fail_input(display_name(path), "not an image OpenImageIO can read" + (err.empty() ? "" : " (" + err + ")"));
  }
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width < 2 || spec.height < 2)
    fail_input(display_name(path), "image is " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                                       ", need at least 2x2");
  int nc = spec.nchannels;
  std::vector<float> all(static_cast<size_t>(spec.width) * spec.height * nc);
  if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, all.data()))
    fail_input(display_name(path), "cannot decode image (" + one_line(in->geterror()) + ")");
  t.source_channels = nc;
  int alpha = spec.alpha_channel;
  if (alpha < 0 && (nc == 2 || nc == 4)) alpha = nc - 1;
  std::string mode = channel;
  if (mode == "auto") mode = alpha >= 0 ? "alpha" : "luma";
  int pick = -1;
  if (mode == "alpha") {
    if (alpha < 0) fail_input(display_name(path), "--channel alpha: image has no alpha channel");
    pick = alpha;
  } else if (mode != "luma") {
    char* end = nullptr;
    long c = std::strtol(mode.c_str(), &end, 10);
    if (mode.empty() || *end || c < 0 || c >= nc)
      fail_input(display_name(path), "--channel " + channel + ": image has channels 0.." + std::to_string(nc - 1));
    pick = static_cast<int>(c);
  }
  t.channel_used = mode;
  t.image.width = spec.width;
  t.image.height = spec.height;
  t.image.v.resize(static_cast<size_t>(spec.width) * spec.height);
  int colour = (alpha >= 0) ? nc - 1 : nc;  // colour channels before alpha
  for (size_t i = 0; i < t.image.v.size(); ++i) {
    const float* p = &all[i * nc];
    float s;
    if (pick >= 0) {
      s = p[pick];
    } else if (colour >= 3) {
      s = 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2];  // Rec. 709 luminance
    } else {
      s = p[0];
    }
    if (!std::isfinite(s)) fail_input(display_name(path), "image holds non-finite values");
    s = std::clamp(s, 0.0f, 1.0f);
    t.image.v[i] = invert ? 1.0f - s : s;
  }
  return t;
}

std::vector<Grey> mip_chain(const Grey& base, int max_levels) {
  std::vector<Grey> out{base};
  while (static_cast<int>(out.size()) < max_levels) {
    const Grey& prev = out.back();
    if (prev.width <= 1 && prev.height <= 1) break;
    int w = std::max(1, prev.width / 2), h = std::max(1, prev.height / 2);
    OIIO::ImageSpec s(prev.width, prev.height, 1, OIIO::TypeDesc::FLOAT);
    OIIO::ImageBuf src(s, const_cast<float*>(prev.v.data()));
    OIIO::ImageBuf dst(OIIO::ImageSpec(w, h, 1, OIIO::TypeDesc::FLOAT));
    OIIO::ImageBufAlgo::resize(dst, src, "box", 0.0f, OIIO::ROI(0, w, 0, h, 0, 1, 0, 1));
    Grey g;
    g.width = w;
    g.height = h;
    g.v.resize(static_cast<size_t>(w) * h);
    dst.get_pixels(OIIO::ROI(0, w, 0, h, 0, 1, 0, 1), OIIO::TypeDesc::FLOAT, g.v.data());
    out.push_back(std::move(g));
  }
  return out;
}

Canvas::Canvas(int width, int height, std::array<float, 3> bg) : w_(width), h_(height) {
  px_.resize(static_cast<size_t>(w_) * h_ * 3);
  for (size_t i = 0; i < px_.size(); i += 3) {
    px_[i] = bg[0];
    px_[i + 1] = bg[1];
    px_[i + 2] = bg[2];
  }
}

Canvas Canvas::from_grey(const Grey& g, int width, int height, float dim) {
  Canvas c(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      double gx = (x + 0.5) * g.width / width - 0.5, gy = (y + 0.5) * g.height / height - 0.5;
      float v = g.bilinear(gx, gy) * dim;
      c.pixel(x, y, {v, v, v});
    }
  return c;
}

void Canvas::pixel(int x, int y, std::array<float, 3> c) {
  if (x < 0 || y < 0 || x >= w_ || y >= h_) return;
  float* p = &px_[(static_cast<size_t>(y) * w_ + x) * 3];
  p[0] = c[0];
  p[1] = c[1];
  p[2] = c[2];
}

void Canvas::line(double x0, double y0, double x1, double y1, std::array<float, 3> c, double thickness) {
  double len = std::hypot(x1 - x0, y1 - y0);
  int steps = std::max(1, static_cast<int>(std::ceil(len * 2)));
  double r = std::max(0.0, (thickness - 1) / 2);
  for (int i = 0; i <= steps; ++i) {
    double t = static_cast<double>(i) / steps;
    double x = x0 + (x1 - x0) * t, y = y0 + (y1 - y0) * t;
    if (r <= 0) pixel(static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y)), c);
    else disc(x, y, r, c);
  }
}

void Canvas::disc(double cx, double cy, double r, std::array<float, 3> c) {
  for (int y = static_cast<int>(std::floor(cy - r)); y <= static_cast<int>(std::ceil(cy + r)); ++y)
    for (int x = static_cast<int>(std::floor(cx - r)); x <= static_cast<int>(std::ceil(cx + r)); ++x)
      if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r + 0.25) pixel(x, y, c);
}

void Canvas::circle(double cx, double cy, double r, std::array<float, 3> c) {
  int steps = std::max(16, static_cast<int>(r * 8));
  for (int i = 0; i < steps; ++i) {
    double a0 = 2 * M_PI * i / steps, a1 = 2 * M_PI * (i + 1) / steps;
    line(cx + r * std::cos(a0), cy + r * std::sin(a0), cx + r * std::cos(a1), cy + r * std::sin(a1), c);
  }
}

void Canvas::fill_polygon(const std::vector<std::array<double, 2>>& pts, std::array<float, 3> c, float alpha) {
  if (pts.size() < 3) return;
  double ylo = 1e300, yhi = -1e300;
  for (auto& p : pts) {
    ylo = std::min(ylo, p[1]);
    yhi = std::max(yhi, p[1]);
  }
  for (int y = std::max(0, static_cast<int>(std::floor(ylo))); y <= std::min(h_ - 1, static_cast<int>(std::ceil(yhi))); ++y) {
    double sy = y + 0.5;
    std::vector<double> xs;
    for (size_t i = 0; i < pts.size(); ++i) {
      auto a = pts[i], b = pts[(i + 1) % pts.size()];
      if ((a[1] <= sy) != (b[1] <= sy)) xs.push_back(a[0] + (sy - a[1]) * (b[0] - a[0]) / (b[1] - a[1]));
    }
    std::sort(xs.begin(), xs.end());
    for (size_t k = 0; k + 1 < xs.size(); k += 2)
      for (int x = std::max(0, static_cast<int>(std::ceil(xs[k] - 0.5))); x <= std::min(w_ - 1, static_cast<int>(std::floor(xs[k + 1] - 0.5))); ++x) {
        float* p = &px_[(static_cast<size_t>(y) * w_ + x) * 3];
        for (int ch = 0; ch < 3; ++ch) p[ch] = p[ch] * (1 - alpha) + c[ch] * alpha;
      }
  }
}

void check_image_output(const std::string& path) {
  check_output_path(path);
  if (!OIIO::ImageOutput::create(path)) fail_write(path, "cannot write an image of this type (use .png)");
}

void Canvas::save_png(const std::string& path) const {
  AtomicOutput out(path);
  auto o = OIIO::ImageOutput::create(path);
  if (!o) fail_write(path, "cannot write an image of this type (use .png)");
  OIIO::ImageSpec spec(w_, h_, 3, OIIO::TypeDesc::UINT8);
  std::vector<unsigned char> bytes(px_.size());
  for (size_t i = 0; i < px_.size(); ++i)
    bytes[i] = static_cast<unsigned char>(std::lround(std::clamp(px_[i], 0.0f, 1.0f) * 255.0f));
  if (!o->open(out.temp_path(), spec) || !o->write_image(OIIO::TypeDesc::UINT8, bytes.data()) || !o->close())
    fail_write(path, "cannot write image (" + one_line(o->geterror()) + ")");
  out.commit();
}

std::array<float, 3> palette(int i) {
  // Golden-ratio hue walk, fixed saturation/value: stable and well spread.
  double h = std::fmod(0.13 + 0.6180339887498949 * i, 1.0) * 6.0;
  double s = 0.65, v = 0.95;
  int k = static_cast<int>(h);
  double f = h - k, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r, g, b;
  switch (k % 6) {
    case 0: r = v; g = t; b = p; break;
    case 1: r = q; g = v; b = p; break;
    case 2: r = p; g = v; b = t; break;
    case 3: r = p; g = q; b = v; break;
    case 4: r = t; g = p; b = v; break;
    default: r = v; g = p; b = q; break;
  }
  return {static_cast<float>(r), static_cast<float>(g), static_cast<float>(b)};
}

}  // namespace crackkit
