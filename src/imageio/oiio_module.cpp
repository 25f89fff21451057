// The OpenImageIO plug-in of crackkit's image reading (src/core/image.cpp):
// a small shared module, the only code linked against OpenImageIO, loaded
// with dlopen() only when a texture needs it (a format or a PNG variant the
// built-in stb_image path does not take, a mip level that is not an exact
// halving). Linking OpenImageIO into every tool cost each start ~0.19 s and
// ~128 MB (Debian's libOpenImageIO 2.4 pulls in 261 shared libraries).
//
// Plain C entry points (crackkit/imageio_module.h): no C++ types cross the
// boundary, so the module and the tools need not agree on more than a struct.
#include "crackkit/imageio_module.h"
#include "crackkit/module_abi.hpp"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <cstdlib>
#include <cstring>
#include <string>

namespace {
// One thread: a texture is small, and OpenImageIO's worker pool, started from
// a dlopen'ed library, is what LeakSanitizer's tracer cannot walk at exit
// (make test SANITIZE=address: "Tracer caught signal 11").
void single_threaded() {
  static const bool once = OIIO::attribute("threads", 1);
  (void)once;
}

using crackkit::module_abi::put_error;
}  // namespace

extern "C" {

int crackkit_oiio_abi(void) { return CRACKKIT_OIIO_ABI; }

int crackkit_oiio_read(const char* path, const void* bytes, size_t size, crackkit_oiio_image* out, char* err,
                       size_t errlen) {
  single_threaded();
  std::memset(out, 0, sizeof *out);
  out->alpha_channel = -1;
  OIIO::Filesystem::IOMemReader mem(const_cast<void*>(bytes), size);
  OIIO::ImageSpec config;
  void* ptr = &mem;
  config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &ptr);
  auto in = OIIO::ImageInput::open(path, &config);
  if (!in) {
    put_error(OIIO::geterror(), err, errlen);
    return CRACKKIT_OIIO_CANNOT_OPEN;
  }
  const OIIO::ImageSpec& spec = in->spec();
  out->width = spec.width;
  out->height = spec.height;
  out->nchannels = spec.nchannels;
  out->alpha_channel = spec.alpha_channel;
  if (spec.width < 2 || spec.height < 2) return CRACKKIT_OIIO_OK;  // the caller refuses it, with its size
  size_t n = static_cast<size_t>(spec.width) * spec.height * spec.nchannels;
  out->pixels = static_cast<float*>(std::malloc(n * sizeof(float)));
  if (!out->pixels) {
    put_error("out of memory", err, errlen);
    return CRACKKIT_OIIO_CANNOT_DECODE;
  }
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, out->pixels)) {
    put_error(in->geterror(), err, errlen);
    std::free(out->pixels);
    out->pixels = nullptr;
    return CRACKKIT_OIIO_CANNOT_DECODE;
  }
  return CRACKKIT_OIIO_OK;
}

void crackkit_oiio_free(float* pixels) { std::free(pixels); }

int crackkit_oiio_resize_box(const float* src, int width, int height, float* dst, int dst_width, int dst_height) {
  single_threaded();
  OIIO::ImageSpec s(width, height, 1, OIIO::TypeDesc::FLOAT);
  OIIO::ImageBuf sbuf(s, const_cast<float*>(src));
  OIIO::ImageBuf dbuf(OIIO::ImageSpec(dst_width, dst_height, 1, OIIO::TypeDesc::FLOAT));
  OIIO::ROI roi(0, dst_width, 0, dst_height, 0, 1, 0, 1);
  if (!OIIO::ImageBufAlgo::resize(dbuf, sbuf, "box", 0.0f, roi, 1)) return CRACKKIT_OIIO_CANNOT_DECODE;
  return dbuf.get_pixels(roi, OIIO::TypeDesc::FLOAT, dst) ? CRACKKIT_OIIO_OK : CRACKKIT_OIIO_CANNOT_DECODE;
}

}  // extern "C"
