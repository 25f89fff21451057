// Textures on their way into a mesh output (docs/formats.md, "Textures in
// mesh outputs"): each material's base colour image is found (the bytes the
// input embedded, else the file the reader resolved, else base_color_texture
// relative to the output's folder), then embedded (GLB) or referenced
// relative to the output (.gltf, .mtl), copied into the output's folder when
// it is not already in it or below it. Never overwrites a different file.
#include <climits>
#include <filesystem>
#include <memory>
#include <iostream>

#include "crackkit/error.hpp"
#include "crackkit/files.hpp"
#include "mesh_detail.hpp"
#include "stb_io.hpp"

namespace fs = std::filesystem;

namespace crackkit::detail {

std::string image_mime(const std::string& b) {
  if (b.size() >= 8 && b.compare(0, 8, "\x89PNG\r\n\x1a\n", 8) == 0) return "image/png";
  if (b.size() >= 3 && static_cast<unsigned char>(b[0]) == 0xFF && static_cast<unsigned char>(b[1]) == 0xD8 &&
      static_cast<unsigned char>(b[2]) == 0xFF)
    return "image/jpeg";
  return "";
}

std::string percent_decode(const std::string& uri) {
  auto hex = [](char c) {
    return c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1;
  };
  std::string out;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && hex(uri[i + 1]) >= 0 && hex(uri[i + 2]) >= 0) {
      out.push_back(static_cast<char>(hex(uri[i + 1]) * 16 + hex(uri[i + 2])));
      i += 2;
    } else {
      out.push_back(uri[i]);
    }
  }
  return out;
}

namespace {

// A relative path as a URI reference: unreserved characters and '/' kept,
// everything else percent-encoded.
std::string percent_encode_path(const std::string& p) {
  static const char* hexd = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : p) {
    if ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '.' ||
        c == '_' || c == '~' || c == '/') {
      out.push_back(static_cast<char>(c));
    } else {
      out.push_back('%');
      out.push_back(hexd[c >> 4]);
      out.push_back(hexd[c & 15]);
    }
  }
  return out;
}

// A file name safe in a URI, an .mtl line and any file system: the last
// path component, characters other than [A-Za-z0-9._-] made '_', with the
// extension the image's type wants when it has none.
std::string safe_file_name(const std::string& given, const std::string& mime) {
  std::string base = fs::path(given).filename().string();
  std::string out;
  for (char c : base)
    out.push_back((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' ||
                          c == '.' || c == '_'
                      ? c
                      : '_');
  while (!out.empty() && out.front() == '.') out.erase(out.begin());
  if (out.empty()) out = "texture";
  if (fs::path(out).extension().empty()) out += mime == "image/jpeg" ? ".jpg" : mime == "image/png" ? ".png" : "";
  return out;
}

// The image glTF cannot carry (BMP, TGA, PSD, GIF, ...: what stb_image
// decodes) as a PNG of the same 8-bit pixels; null when it cannot be decoded.
std::shared_ptr<const TextureImage> as_png(const std::string& bytes) {
  if (bytes.size() > INT_MAX) return nullptr;
  int w = 0, h = 0, comp = 0;
  std::unique_ptr<unsigned char, void (*)(void*)> px(
      stbi_load_from_memory(reinterpret_cast<const unsigned char*>(bytes.data()), static_cast<int>(bytes.size()), &w,
                            &h, &comp, 0),
      stbi_image_free);
  std::string png;
  if (!px || !stb_io::encode("texture.png", w, h, comp, px.get(), &png)) return nullptr;
  return std::make_shared<const TextureImage>(TextureImage{"image/png", std::move(png)});
}

}  // namespace

OutputTextures::OutputTextures(const std::string& output_path, const MeshWriteOptions& options, bool gltf)
    : out_dir_(fs::path(output_path).has_parent_path() ? fs::path(output_path).parent_path().string()
                                                        : std::string(".")),
      options_(options),
      gltf_(gltf) {}

void OutputTextures::warn(const std::string& msg) const {
  if (options_.warn) options_.warn(msg);
  else std::cerr << "warning: " << msg << "\n";
}

const OutputTextures::Source& OutputTextures::source(const Material& m) {
  std::string key;
  if (m.base_color_image && !m.base_color_image->bytes.empty()) {
    key = "embedded:" + std::to_string(reinterpret_cast<uintptr_t>(m.base_color_image.get()));
  } else {
    std::string file = !m.base_color_texture_file.empty() ? m.base_color_texture_file
                                                          : (fs::path(out_dir_) / m.base_color_texture).lexically_normal().string();
    key = "file:" + file;
  }
  auto it = sources_.find(key);
  if (it != sources_.end()) return it->second;
  Source s;
  const std::string what = "material '" + m.name + "': texture ";
  if (key.rfind("embedded:", 0) == 0) {
    s.image = m.base_color_image;
    if (gltf_ && image_mime(s.image->bytes).empty()) {  // by its bytes, whatever the input said
      const std::string type = s.image->mime_type.empty() ? "unknown type" : s.image->mime_type;
      s.image = as_png(s.image->bytes);
      s.converted = s.image != nullptr;
      warn(what + m.base_color_texture + " (embedded, " + type + ") is neither PNG nor JPEG, which glTF cannot carry: " +
           (s.converted ? "written as PNG" : "it cannot be decoded either, written without it"));
    }
  } else {
    s.file = key.substr(5);
    std::error_code ec;
    std::string bytes;
    bool ok = fs::is_regular_file(s.file, ec);
    if (ok) {
      try {
        bytes = read_file(s.file);
      } catch (const Error&) {
        ok = false;
      }
    }
    if (!ok || bytes.empty()) {
      warn(what + s.file + " cannot be read: written without it (the colour kept)");
    } else {
      std::string mime = image_mime(bytes);
      if (gltf_ && mime.empty()) {
        s.image = as_png(bytes);
        s.converted = s.image != nullptr;
        warn(what + s.file + " is neither PNG nor JPEG, which glTF cannot carry: " +
             (s.converted ? "written as PNG" : "it cannot be decoded either, written without it"));
      } else {
        s.image = std::make_shared<const TextureImage>(TextureImage{mime, std::move(bytes)});
      }
    }
  }
  return sources_.emplace(key, std::move(s)).first->second;
}

std::shared_ptr<const TextureImage> OutputTextures::embed(const Material& m) {
  if (m.base_color_texture.empty() && !m.base_color_image) return nullptr;
  return source(m).image;
}

std::string OutputTextures::place_copy(const std::string& name, const TextureImage& image, const std::string& from) {
  fs::path stem = fs::path(name).stem(), ext = fs::path(name).extension();
  std::string first;
  for (int k = 1;; ++k) {
    std::string candidate = k == 1 ? name : stem.string() + "-" + std::to_string(k) + ext.string();
    fs::path target = fs::path(out_dir_) / candidate;
    std::error_code ec;
    if (!fs::exists(target, ec)) {
      write_file_atomic(target.string(), image.bytes);
      if (options_.created) options_.created->push_back(target.string());
    } else {
      bool same = false;
      if (fs::is_regular_file(target, ec)) {
        try {
          same = read_file(target.string()) == image.bytes;
        } catch (const Error&) {
        }
      }
      if (!same) {
        if (first.empty()) first = target.string();
        continue;
      }
    }
    if (!first.empty())
      warn(first + " exists with other bytes than texture " + from + ": not overwritten, the texture written as " +
           target.string());
    return candidate;
  }
}

std::string OutputTextures::reference(const Material& m) {
  if (m.base_color_texture.empty() && !m.base_color_image) return "";
  const Source& s = source(m);
  if (!s.image) return "";
  std::string key = s.file.empty() ? "embedded:" + std::to_string(reinterpret_cast<uintptr_t>(s.image.get()))
                                   : "file:" + s.file;
  auto it = references_.find(key);
  if (it != references_.end()) return it->second;
  std::string ref;
  if (!s.file.empty() && !s.converted) {
    // Already in the output's folder (or below it): referenced where it is.
    std::error_code ec;
    fs::path src = fs::weakly_canonical(fs::absolute(s.file, ec), ec);
    fs::path dir = fs::weakly_canonical(fs::absolute(out_dir_, ec), ec);
    fs::path rel = src.lexically_relative(dir);
    std::string r = rel.generic_string();
    bool inside = !r.empty() && r != "." && r.rfind("../", 0) != 0 && r != ".." && rel.is_relative();
    bool plain = r.find_first_of(" \t\r\n") == std::string::npos;  // an .mtl line cannot hold blanks
    if (inside && (gltf_ || plain)) ref = gltf_ ? percent_encode_path(r) : r;
  }
  if (ref.empty()) {
    std::string given = s.file.empty() ? m.base_color_texture : s.file;
    if (s.converted) given = fs::path(given).replace_extension(".png").string();
    ref = place_copy(safe_file_name(given, s.image->mime_type), *s.image, s.file.empty() ? given + " (embedded)" : s.file);
  }
  references_.emplace(key, ref);
  return ref;
}

}  // namespace crackkit::detail
