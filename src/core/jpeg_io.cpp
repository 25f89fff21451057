#include "jpeg_io.hpp"

#include <dlfcn.h>

#include <csetjmp>
#include <cstdio>
#include <mutex>
#include <type_traits>

#include <jpeglib.h>

namespace crackkit::jpeg_io {

namespace {
// The entry points used, from the run-time library of the header's ABI (62).
struct Lib {
  decltype(&jpeg_std_error) std_error = nullptr;
  decltype(&jpeg_CreateDecompress) create = nullptr;
  decltype(&jpeg_mem_src) mem_src = nullptr;
  decltype(&jpeg_read_header) read_header = nullptr;
  decltype(&jpeg_start_decompress) start = nullptr;
  decltype(&jpeg_read_scanlines) read_scanlines = nullptr;
  decltype(&jpeg_finish_decompress) finish = nullptr;
  decltype(&jpeg_destroy_decompress) destroy = nullptr;
  bool ok = false;
};

const Lib& lib() {
  static Lib l;
  static std::once_flag once;
  std::call_once(once, [] {
    static_assert(JPEG_LIB_VERSION == 62, "the dlopen name below is libjpeg.so.62");
    void* h = ::dlopen("libjpeg.so.62", RTLD_NOW | RTLD_LOCAL);
    if (!h) return;
    auto sym = [h](auto& f, const char* name) { f = reinterpret_cast<std::remove_reference_t<decltype(f)>>(::dlsym(h, name)); };
    sym(l.std_error, "jpeg_std_error");
    sym(l.create, "jpeg_CreateDecompress");
    sym(l.mem_src, "jpeg_mem_src");
    sym(l.read_header, "jpeg_read_header");
    sym(l.start, "jpeg_start_decompress");
    sym(l.read_scanlines, "jpeg_read_scanlines");
    sym(l.finish, "jpeg_finish_decompress");
    sym(l.destroy, "jpeg_destroy_decompress");
    l.ok = l.std_error && l.create && l.mem_src && l.read_header && l.start && l.read_scanlines && l.finish && l.destroy;
  });
  return l;
}

struct ErrorMgr {
  jpeg_error_mgr mgr;
  std::jmp_buf jump;
};
void on_error(j_common_ptr c) { std::longjmp(reinterpret_cast<ErrorMgr*>(c->err)->jump, 1); }
void on_message(j_common_ptr) {}  // warnings are counted (num_warnings), not printed
}  // namespace

bool decode(const std::string& bytes, int* width, int* height, int* channels, std::vector<float>* px) {
  const Lib& L = lib();
  if (!L.ok) return false;
  jpeg_decompress_struct ci;
  ErrorMgr err;
  std::vector<unsigned char> row;
  px->clear();
  ci.err = L.std_error(&err.mgr);
  err.mgr.error_exit = on_error;
  err.mgr.output_message = on_message;
  if (setjmp(err.jump)) {
    L.destroy(&ci);
    px->clear();
    return false;
  }
  L.create(&ci, JPEG_LIB_VERSION, sizeof ci);
  L.mem_src(&ci, reinterpret_cast<const unsigned char*>(bytes.data()), static_cast<unsigned long>(bytes.size()));
  if (L.read_header(&ci, TRUE) != JPEG_HEADER_OK ||
      (ci.jpeg_color_space != JCS_GRAYSCALE && ci.jpeg_color_space != JCS_YCbCr) || ci.data_precision != 8) {
    L.destroy(&ci);
    return false;
  }
  L.start(&ci);
  const int w = static_cast<int>(ci.output_width), h = static_cast<int>(ci.output_height);
  const int nc = ci.output_components;
  row.resize(static_cast<size_t>(w) * nc);
  px->resize(static_cast<size_t>(w) * h * nc);
  const float scale = 1.0f / 255.0f;
  while (ci.output_scanline < ci.output_height) {
    size_t y = ci.output_scanline;
    JSAMPROW r = row.data();
    if (L.read_scanlines(&ci, &r, 1) != 1) break;
    float* o = px->data() + y * row.size();
    for (size_t i = 0; i < row.size(); ++i) o[i] = static_cast<float>(row[i]) * scale;
  }
  bool complete = ci.output_scanline == ci.output_height;
  L.finish(&ci);
  bool clean = err.mgr.num_warnings == 0;
  L.destroy(&ci);
  if (!complete || !clean) {
    px->clear();
    return false;
  }
  *width = w;
  *height = h;
  *channels = nc;
  return true;
}

}  // namespace crackkit::jpeg_io
