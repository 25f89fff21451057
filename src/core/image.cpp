// Images: strength textures in, debug pictures out.
//
// Reading: the common formats (8/16-bit PNG, 24-bit BMP and TGA, 8-bit grey
// TGA, Radiance HDR) are decoded by stb_image, in the tool itself, and JPEG by
// libjpeg (dlopen'ed, jpeg_io.cpp: OpenImageIO's own decoder); any other
// file (TIFF, EXR, palette or tRNS PNGs, anything these refuse) goes to
// the OpenImageIO module (src/imageio/, libcrackkit_oiio.so), loaded with
// dlopen() on first need. Linking OpenImageIO into every tool cost each start
// ~0.19 s and ~128 MB (261 shared libraries). Both paths give the same floats:
// stb_image's 8/16-bit samples are converted as OpenImageIO converts them
// (times 1/255 or 1/65535 in float), and a colour channel of an image with
// alpha (which OpenImageIO premultiplies) is always read by the module; the
// test tests/unit/core/test_image_paths.cpp compares the two for every bundled
// texture and generated 8/16-bit/float files.
//
// Mip levels: OpenImageIO's box-filtered resize for an exact halving (even
// width and height) is the mean of each 2x2 block, computed here in the same
// float order; any other level is resized by the module.
//
// Writing: PNG (also BMP, TGA, JPEG by extension) through stb_image_write.
#include "crackkit/image.hpp"

#include <dlfcn.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <mutex>

#include "crackkit/error.hpp"
#include "crackkit/files.hpp"
#include "crackkit/imageio_module.h"
#include "crackkit/json.hpp"
#include "crackkit/module.hpp"
#include "jpeg_io.hpp"
#include "stb_io.hpp"

#ifdef CRACKKIT_OIIO_LINKED
// Sanitized builds link the module (src/CMakeLists.txt): this reference keeps
// it (and OpenImageIO) loaded from the start; oiio_module() still dlopen()s it.
extern "C" {
__attribute__((used)) int (*const crackkit_oiio_linked)(void) = &crackkit_oiio_abi;
}
#endif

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

// ---------------------------------------------------------------------------
// The OpenImageIO module, loaded once, on first need.
struct OiioModule {
  decltype(&crackkit_oiio_read) read = nullptr;
  decltype(&crackkit_oiio_free) free = nullptr;
  decltype(&crackkit_oiio_resize_box) resize_box = nullptr;
  std::string error;  // why it could not be loaded ("" when loaded)
};

const OiioModule& oiio_module() {
  static OiioModule m;
  static std::once_flag once;
  std::call_once(once, [] {
    open_module("libcrackkit_oiio.so", "OpenImageIO", [](void* h) {
      auto abi = reinterpret_cast<decltype(&crackkit_oiio_abi)>(::dlsym(h, "crackkit_oiio_abi"));
      m.read = reinterpret_cast<decltype(m.read)>(::dlsym(h, "crackkit_oiio_read"));
      m.free = reinterpret_cast<decltype(m.free)>(::dlsym(h, "crackkit_oiio_free"));
      m.resize_box = reinterpret_cast<decltype(m.resize_box)>(::dlsym(h, "crackkit_oiio_resize_box"));
      if (abi && abi() == CRACKKIT_OIIO_ABI && m.read && m.free && m.resize_box) return true;
      m.read = nullptr;
      return false;
    }, m.error);
  });
  return m;
}

const OiioModule& need_oiio(const std::string& file, const char* what) {
  const OiioModule& m = oiio_module();
  if (!m.read)
    fail_input(file, std::string(what) + " needs crackkit's OpenImageIO module, which cannot be loaded (" + m.error +
                         "; set CRACKKIT_OIIO_MODULE to its path)");
  return m;
}

// ---------------------------------------------------------------------------
// A decoded image, float samples as OpenImageIO's read_image(FLOAT) gives them.
struct Decoded {
  int width = 0, height = 0, nchannels = 0, alpha = -1;
  std::vector<float> px;
};

uint32_t be32(const unsigned char* p) {
  return (uint32_t(p[0]) << 24) | (uint32_t(p[1]) << 16) | (uint32_t(p[2]) << 8) | uint32_t(p[3]);
}

enum class Light { none, png8, png16, jpeg, bmp, tga, hdr };

// Which files the stb_image path takes: those whose decoding is known to give
// OpenImageIO's samples and channels (tests/unit/core/test_image_paths.cpp).
// Anything else, including malformed files, goes to OpenImageIO, so its
// messages stay those of the format's own library.
Light light_kind(const std::string& path, const std::string& b, int* channels) {
  const auto* u = reinterpret_cast<const unsigned char*>(b.data());
  size_t n = b.size();
  if (n >= 33 && std::memcmp(u, "\x89PNG\r\n\x1a\n", 8) == 0 && std::memcmp(u + 12, "IHDR", 4) == 0) {
    uint32_t w = be32(u + 16), h = be32(u + 20);
    int depth = u[24], type = u[25];
    if (w < 2 || h < 2 || w > (1u << 24) || h > (1u << 24) || (depth != 8 && depth != 16)) return Light::none;
    if (type == 0) *channels = 1;
    else if (type == 2) *channels = 3;
    else if (type == 4) *channels = 2;
    else if (type == 6) *channels = 4;
    else return Light::none;  // palette
    // A tRNS chunk (before the first IDAT) adds an alpha channel: left to OIIO.
    for (size_t p = 8; p + 8 <= n;) {
      uint32_t len = be32(u + p);
      if (std::memcmp(u + p + 4, "IDAT", 4) == 0) break;
      if (std::memcmp(u + p + 4, "tRNS", 4) == 0) return Light::none;
      if (len > n) return Light::none;
      p += 12 + static_cast<size_t>(len);
    }
    return depth == 8 ? Light::png8 : Light::png16;
  }
  // JPEG: decoded by libjpeg itself (jpeg_io.cpp), not by stb_image, whose
  // IDCT and chroma upsampling differ from libjpeg's by one level on some pixels.
  if (n >= 4 && u[0] == 0xFF && u[1] == 0xD8 && u[2] == 0xFF) return Light::jpeg;
  if (n >= 54 && u[0] == 'B' && u[1] == 'M') {
    uint32_t dib = u[14] | (u[15] << 8) | (u[16] << 16) | (uint32_t(u[17]) << 24);
    int bpp = u[28] | (u[29] << 8);
    uint32_t compression = u[30] | (u[31] << 8) | (u[32] << 16) | (uint32_t(u[33]) << 24);
    if (dib != 40 || bpp != 24 || compression != 0) return Light::none;
    *channels = 3;
    return Light::bmp;
  }
  if (n >= 11 && (std::memcmp(u, "#?RADIANCE", 10) == 0 || std::memcmp(u, "#?RGBE", 6) == 0)) {
    if (b.find("FORMAT=32-bit_rle_rgbe") == std::string::npos) return Light::none;
    *channels = 3;
    return Light::hdr;
  }
  if (n >= 18 && extension_lower(path) == "tga") {
    int id_len = u[0], cmap = u[1], type = u[2], bpp = u[16], desc = u[17];
    (void)id_len;
    // Uncompressed or RLE true-colour 24-bit, or 8-bit grey; no alpha bits.
    if (cmap != 0 || (desc & 0x0F) != 0) return Light::none;
    if ((type == 2 || type == 10) && bpp == 24) *channels = 3;
    else if ((type == 3 || type == 11) && bpp == 8) *channels = 1;
    else return Light::none;
    return Light::tga;
  }
  return Light::none;
}

// Decodes with stb_image; false when stb_image refuses the file or gives a
// shape other than the header's (then OpenImageIO decides).
bool decode_light(Light kind, int channels, const std::string& b, Decoded* d) {
  const auto* u = reinterpret_cast<const unsigned char*>(b.data());
  int len = static_cast<int>(std::min<size_t>(b.size(), INT32_MAX));
  int w = 0, h = 0, comp = 0;
  size_t count = 0;
  if (kind == Light::jpeg) {
    if (!jpeg_io::decode(b, &w, &h, &comp, &d->px) || w < 2 || h < 2) return false;
  } else if (kind == Light::png16) {
    std::unique_ptr<uint16_t, void (*)(void*)> p(stbi_load_16_from_memory(u, len, &w, &h, &comp, 0), stbi_image_free);
    if (!p || comp != channels || w < 2 || h < 2) return false;
    count = size_t(w) * h * comp;
    d->px.resize(count);
    const float scale = 1.0f / 65535.0f;
    for (size_t i = 0; i < count; ++i) d->px[i] = static_cast<float>(p.get()[i]) * scale;
  } else if (kind == Light::hdr) {
    std::unique_ptr<float, void (*)(void*)> p(stbi_loadf_from_memory(u, len, &w, &h, &comp, 0), stbi_image_free);
    if (!p || comp != channels || w < 2 || h < 2) return false;
    count = size_t(w) * h * comp;
    d->px.assign(p.get(), p.get() + count);
  } else {
    std::unique_ptr<unsigned char, void (*)(void*)> p(stbi_load_from_memory(u, len, &w, &h, &comp, 0), stbi_image_free);
    if (!p || comp != channels || w < 2 || h < 2) return false;
    count = size_t(w) * h * comp;
    d->px.resize(count);
    const float scale = 1.0f / 255.0f;
    for (size_t i = 0; i < count; ++i) d->px[i] = static_cast<float>(p.get()[i]) * scale;
  }
  d->width = w;
  d->height = h;
  d->nchannels = comp;
  d->alpha = (kind == Light::png8 || kind == Light::png16) && (comp == 2 || comp == 4) ? comp - 1 : -1;
  return true;
}

std::atomic<ImageReader> g_default_reader{ImageReader::automatic};

// The reader asked for, or where that is automatic, the process's default.
ImageReader reader_or_default(ImageReader r) { return r != ImageReader::automatic ? r : g_default_reader.load(); }

bool wants_colour(const std::string& mode, int alpha) {
  if (mode == "auto") return alpha < 0;
  if (mode == "alpha") return false;
  if (mode == "luma") return true;
  char* end = nullptr;
  long c = std::strtol(mode.c_str(), &end, 10);
  return mode.empty() || *end || c != alpha;
}

void decode_oiio(const std::string& path, const std::string& bytes, Decoded* d) {
  const OiioModule& m = need_oiio(display_name(path), "reading this image");
  crackkit_oiio_image img;
  char err[2048] = {0};
  int rc;
  {
    StderrMute mute;
    rc = m.read(path.c_str(), bytes.data(), bytes.size(), &img, err, sizeof err);
  }
  if (rc == CRACKKIT_OIIO_CANNOT_OPEN) {
    std::string e = one_line(err);
    fail_input(display_name(path), "not an image OpenImageIO can read" + (e.empty() ? "" : " (" + e + ")"));
  }
  if (img.width < 2 || img.height < 2)
    fail_input(display_name(path), "image is " + std::to_string(img.width) + "x" + std::to_string(img.height) +
                                       ", need at least 2x2");
  if (rc != CRACKKIT_OIIO_OK) fail_input(display_name(path), "cannot decode image (" + one_line(err) + ")");
  std::unique_ptr<float, void (*)(float*)> px(img.pixels, m.free);
  d->width = img.width;
  d->height = img.height;
  d->nchannels = img.nchannels;
  d->alpha = img.alpha_channel;
  d->px.assign(px.get(), px.get() + size_t(img.width) * img.height * img.nchannels);
}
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


StrengthTexture read_strength_texture(const std::string& path, const std::string& channel, bool invert,
                                      ImageReader reader) {
  reader = reader_or_default(reader);
  StrengthTexture t;
  t.path = path;
  std::string bytes = read_file(path);  // also gives the unreadable-file message
  t.sha256 = sha256_hex(bytes);
  Decoded d;
  bool light = false;
  if (reader != ImageReader::oiio) {
    int channels = 0;
    Light kind = light_kind(path, bytes, &channels);
    // OpenImageIO premultiplies the colour of an image with alpha: a colour
    // channel of such an image is read by the module.
    bool premultiplied = (channels == 2 || channels == 4) && wants_colour(channel, channels - 1);
    if (kind != Light::none && !premultiplied) light = decode_light(kind, channels, bytes, &d);
    if (!light && reader == ImageReader::light)
      fail_input(display_name(path), "not an image the built-in (stb_image) reader takes");
  }
  if (!light) decode_oiio(path, bytes, &d);
  const int nc = d.nchannels;
  const std::vector<float>& all = d.px;
  t.source_channels = nc;
  int alpha = d.alpha;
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
  t.image.width = d.width;
  t.image.height = d.height;
  t.image.v.resize(static_cast<size_t>(d.width) * d.height);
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

namespace {
// OpenImageIO's box resize of an exact halving: each output pixel is its 2x2
// block with weight 1/2 x 1/2, summed in row order in float.
Grey halve(const Grey& prev) {
  Grey g;
  g.width = prev.width / 2;
  g.height = prev.height / 2;
  g.v.resize(static_cast<size_t>(g.width) * g.height);
  for (int y = 0; y < g.height; ++y) {
    const float* r0 = &prev.v[static_cast<size_t>(2 * y) * prev.width];
    const float* r1 = r0 + prev.width;
    float* o = &g.v[static_cast<size_t>(y) * g.width];
    for (int x = 0; x < g.width; ++x) {
      volatile float s = r0[2 * x] * 0.25f;  // no contraction into FMA or reassociation
      s = s + r0[2 * x + 1] * 0.25f;
      s = s + r1[2 * x] * 0.25f;
      s = s + r1[2 * x + 1] * 0.25f;
      o[x] = s;
    }
  }
  return g;
}
}  // namespace

std::vector<Grey> mip_chain(const Grey& base, int max_levels, ImageReader reader) {
  reader = reader_or_default(reader);
  std::vector<Grey> out{base};
  while (static_cast<int>(out.size()) < max_levels) {
    const Grey& prev = out.back();
    if (prev.width <= 1 && prev.height <= 1) break;
    int w = std::max(1, prev.width / 2), h = std::max(1, prev.height / 2);
    bool exact_half = prev.width % 2 == 0 && prev.height % 2 == 0;
    if (reader != ImageReader::oiio && exact_half) {
      out.push_back(halve(prev));
      continue;
    }
    if (reader == ImageReader::light)
      fail_input("mip level " + std::to_string(out.size()), "not an exact halving of " + std::to_string(prev.width) +
                                                                "x" + std::to_string(prev.height));
    const OiioModule& m = need_oiio("mip level " + std::to_string(out.size()) + " of a " +
                                        std::to_string(base.width) + "x" + std::to_string(base.height) + " texture",
                                    "a mip level that is not an exact halving");
    Grey g;
    g.width = w;
    g.height = h;
    g.v.resize(static_cast<size_t>(w) * h);
    if (m.resize_box(prev.v.data(), prev.width, prev.height, g.v.data(), w, h) != CRACKKIT_OIIO_OK)
      fail_input("mip level " + std::to_string(out.size()), "OpenImageIO cannot resize it");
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
  if (!stb_io::writable_type(path)) fail_write(path, "cannot write an image of this type (use .png)");
}

void Canvas::save_png(const std::string& path) const {
  if (!stb_io::writable_type(path)) fail_write(path, "cannot write an image of this type (use .png)");
  std::vector<unsigned char> bytes(px_.size());
  for (size_t i = 0; i < px_.size(); ++i) {
    // std::lround of a value in [0, 255], without the libm call: the integer
    // part, plus one when the (exactly computed) fraction is at least 1/2.
    float v = px_[i] * 255.0f;
    if (!(v > 0.0f)) v = 0.0f;  // also NaN, as lround's 0 did
    if (v > 255.0f) v = 255.0f;
    int k = static_cast<int>(v);
    bytes[i] = static_cast<unsigned char>(k + (v - static_cast<float>(k) >= 0.5f ? 1 : 0));
  }
  std::string file;
  if (!stb_io::encode(path, w_, h_, 3, bytes.data(), &file)) fail_write(path, "cannot encode image (PNG needs zlib, libz.so.1)");
  write_file_atomic(path, file);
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

void set_default_image_reader(ImageReader r) { g_default_reader.store(r); }

}  // namespace crackkit
