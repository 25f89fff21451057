// Images: strength textures in, debug pictures out. The common formats are
// read by the built-in stb_image path, the rest by OpenImageIO, loaded at run
// time as a module (libcrackkit_oiio.so) only when a file needs it; both give
// the same samples (src/core/image.cpp, docs/formats.md).
#pragma once
#include <array>
#include <string>
#include <vector>

namespace crackkit {

// Which reader decodes a texture: automatic (the built-in one when it takes
// the file, else OpenImageIO), or one forced (for tests: `light` refuses what
// the built-in reader does not take). The environment variable
// CRACKKIT_IMAGE_READER=oiio|light forces one for a whole tool run.
enum class ImageReader { automatic, light, oiio };
// What `automatic` means in this process: automatic (the light reader where
// it can, else the OpenImageIO module), light (never the module) or oiio
// (always it). The tools set it from CRACKKIT_IMAGE_READER (crackkit/cli.hpp).
void set_default_image_reader(ImageReader r);

// One float channel, row 0 = the image's top row.
struct Grey {
  int width = 0, height = 0;
  std::vector<float> v;
  float at(int x, int y) const { return v[static_cast<size_t>(y) * width + x]; }
  // Bilinear sample at pixel-centre coordinates (0,0 = centre of the top-left
  // pixel), clamped to the edge.
  float bilinear(double x, double y) const;
};

// Which channel holds strength: "auto" (alpha when present, else luminance),
// "alpha", "luma", or a channel index "0".."N".
struct StrengthTexture {
  std::string path;
  std::string sha256;  // of the file's bytes
  std::string channel_used;
  int source_channels = 0;
  Grey image;  // in [0,1], 1 = weak (white), after --invert if asked
};

// Throws Error(BadInput, path, ...) for unreadable files, non-images and images
// smaller than 2x2.
// A file the built-in reader does not take needs the OpenImageIO module; when
// it cannot be loaded that is one Error(BadInput) naming the file.
StrengthTexture read_strength_texture(const std::string& path, const std::string& channel = "auto",
                                      bool invert = false, ImageReader reader = ImageReader::automatic);

// Mip chain by box filtering, as OpenImageIO's ImageBufAlgo::resize with a box
// filter gives it: an exact halving (even width and height) is computed here,
// in the same float order; any other level by the OpenImageIO module. Level 0
// is the input; stops at 1x1 or at `max_levels`.
std::vector<Grey> mip_chain(const Grey& base, int max_levels, ImageReader reader = ImageReader::automatic);

// An RGB picture for --debug-png: draw, then save (atomic, through
// stb_image_write: PNG, or BMP/TGA/JPEG by extension).
// What Canvas::save_png checks before it writes (one of those types, the
// folder exists), for a tool to fail fast. Throws Error(CannotWrite).
void check_image_output(const std::string& path);

class Canvas {
 public:
  Canvas(int width, int height, std::array<float, 3> background = {0, 0, 0});
  // Background from a grey image, scaled to the canvas size.
  static Canvas from_grey(const Grey& g, int width, int height, float dim = 0.6f);
  int width() const { return w_; }
  int height() const { return h_; }
  void pixel(int x, int y, std::array<float, 3> c);
  void line(double x0, double y0, double x1, double y1, std::array<float, 3> c, double thickness = 1.0);
  void disc(double cx, double cy, double r, std::array<float, 3> c);
  void circle(double cx, double cy, double r, std::array<float, 3> c);
  // Fills a simple polygon (even-odd) given in canvas pixels.
  void fill_polygon(const std::vector<std::array<double, 2>>& pts, std::array<float, 3> c, float alpha = 1.0f);
  void save_png(const std::string& path) const;
  const std::vector<float>& rgb() const { return px_; }

 private:
  int w_, h_;
  std::vector<float> px_;
};

// A distinct, stable colour for index i (for cells, volumes, pieces).
std::array<float, 3> palette(int i);

}  // namespace crackkit
