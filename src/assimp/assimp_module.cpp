// The Assimp side of crackkit's mesh reading, the only code linked against
// Assimp: built into the program crackkit-assimp-import (import_main.cpp),
// which the core runs only when a mesh file has one of its formats (FBX,
// COLLADA, DirectX .x, 3DS), so no tool pays Assimp's load time otherwise.
//
// Plain C entry points (crackkit/assimp_module.h): no C++ types cross the
// boundary. The module flattens Assimp's node tree into one part per node
// that holds meshes, world transform applied in double; the core turns the
// parts into crackkit meshes (UV convention, materials, validation).
#include "crackkit/assimp_module.h"
#include "crackkit/module_abi.hpp"

#include <assimp/Importer.hpp>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cmath>
#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <vector>

namespace {

struct PartData {
  std::string name;
  std::vector<double> pos, nrm, uv;
  std::vector<uint32_t> tri;
  std::vector<int> mat;
};

struct Owner {
  std::vector<PartData> parts;
  std::vector<crackkit_assimp_part> cparts;
  std::vector<std::string> mat_names, mat_textures, mat_formats;
  std::vector<std::string> mat_images;  // an embedded (encoded) image's bytes, copied out of the importer
  std::vector<crackkit_assimp_material> cmats;
};

// A node's world transform in double (Assimp's matrices are float, row-major,
// column vectors: p' = M p).
struct Affine {
  double m[3][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};
  Affine then_local(const aiMatrix4x4& l) const {  // this * l
    const double a[3][4] = {{l.a1, l.a2, l.a3, l.a4}, {l.b1, l.b2, l.b3, l.b4}, {l.c1, l.c2, l.c3, l.c4}};
    Affine r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 4; ++j)
        r.m[i][j] = m[i][0] * a[0][j] + m[i][1] * a[1][j] + m[i][2] * a[2][j] + (j == 3 ? m[i][3] : 0.0);
    return r;
  }
  double det() const {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  }
};

int wrap_of(aiTextureMapMode mode) {
  switch (mode) {
    case aiTextureMapMode_Mirror: return CRACKKIT_ASSIMP_MIRRORED_REPEAT;
    case aiTextureMapMode_Clamp:
    case aiTextureMapMode_Decal: return CRACKKIT_ASSIMP_CLAMP;  // decal: nothing outside [0,1]; the edge is nearest
    default: return CRACKKIT_ASSIMP_REPEAT;
  }
}

void read_material(const aiScene& s, const aiMaterial& m, Owner& o) {
  aiString name;
  m.Get(AI_MATKEY_NAME, name);
  // Assimp invents "DefaultMaterial" for a file without materials: the core
  // then gives crackkit's own default.
  o.mat_names.push_back(std::strcmp(name.C_Str(), AI_DEFAULT_MATERIAL_NAME) == 0 ? "" : name.C_Str());
  crackkit_assimp_material cm{};
  aiColor4D c(0.8f, 0.8f, 0.8f, 1.0f);
  // The PBR base colour where the format has one (glTF-like), else the diffuse colour.
  if (m.Get(AI_MATKEY_BASE_COLOR, c) != AI_SUCCESS) m.Get(AI_MATKEY_COLOR_DIFFUSE, c);
  float opacity = 1.0f;
  if (m.Get(AI_MATKEY_OPACITY, opacity) == AI_SUCCESS) c.a = opacity;
  cm.base_color[0] = c.r, cm.base_color[1] = c.g, cm.base_color[2] = c.b, cm.base_color[3] = c.a;
  aiString tex;
  aiTextureMapMode mode[2] = {aiTextureMapMode_Wrap, aiTextureMapMode_Wrap};
  if (m.GetTexture(aiTextureType_BASE_COLOR, 0, &tex, nullptr, nullptr, nullptr, nullptr, mode) != AI_SUCCESS &&
      m.GetTexture(aiTextureType_DIFFUSE, 0, &tex, nullptr, nullptr, nullptr, nullptr, mode) != AI_SUCCESS)
    tex.Clear();
  // An image the file embeds ("*N", or a file name FBX keeps its Content
  // under) comes with the material when it is an encoded file; raw texels
  // (mHeight > 0) are not kept.
  const aiTexture* embedded = tex.length > 0 ? s.GetEmbeddedTexture(tex.C_Str()) : nullptr;
  if (embedded && (embedded->mHeight != 0 || embedded->mWidth == 0)) embedded = nullptr;  // compressed: mWidth bytes
  o.mat_images.push_back(embedded ? std::string(reinterpret_cast<const char*>(embedded->pcData), embedded->mWidth) : "");
  o.mat_formats.push_back(embedded ? embedded->achFormatHint : "");
  if (embedded && tex.data[0] == '*' && embedded->mFilename.length > 0) tex = embedded->mFilename;  // its own name
  o.mat_textures.push_back(tex.length > 0 && (tex.data[0] != '*' || embedded) ? tex.C_Str() : "");
  cm.wrap_u = wrap_of(mode[0]);
  cm.wrap_v = wrap_of(mode[1]);
  o.cmats.push_back(cm);
}

void add_node(const aiScene& s, const aiNode& node, const Affine& parent, Owner& o) {
  const Affine world = parent.then_local(node.mTransformation);
  PartData p;
  p.name = node.mName.C_Str();
  bool all_normals = true, any_uv = false;
  for (unsigned k = 0; k < node.mNumMeshes; ++k) {
    const aiMesh& mesh = *s.mMeshes[node.mMeshes[k]];
    all_normals = all_normals && mesh.HasNormals();
    any_uv = any_uv || mesh.HasTextureCoords(0);
  }
  const double (*m)[4] = world.m;
  // Normals by the cofactor matrix (the inverse-transpose times det), signed
  // by det so a mirror keeps them pointing outward.
  const double sgn = world.det() < 0 ? -1.0 : 1.0;
  const double cof[3][3] = {
      {m[1][1] * m[2][2] - m[1][2] * m[2][1], m[1][2] * m[2][0] - m[1][0] * m[2][2], m[1][0] * m[2][1] - m[1][1] * m[2][0]},
      {m[0][2] * m[2][1] - m[0][1] * m[2][2], m[0][0] * m[2][2] - m[0][2] * m[2][0], m[0][1] * m[2][0] - m[0][0] * m[2][1]},
      {m[0][1] * m[1][2] - m[0][2] * m[1][1], m[0][2] * m[1][0] - m[0][0] * m[1][2], m[0][0] * m[1][1] - m[0][1] * m[1][0]}};
  for (unsigned k = 0; k < node.mNumMeshes; ++k) {
    const aiMesh& mesh = *s.mMeshes[node.mMeshes[k]];
    const uint32_t base = static_cast<uint32_t>(p.pos.size() / 3);
    for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
      const aiVector3D& v = mesh.mVertices[i];
      for (int r = 0; r < 3; ++r) p.pos.push_back(m[r][0] * v.x + m[r][1] * v.y + m[r][2] * v.z + m[r][3]);
      if (all_normals) {
        const aiVector3D& n = mesh.mNormals[i];
        double t[3];
        for (int r = 0; r < 3; ++r) t[r] = sgn * (cof[r][0] * n.x + cof[r][1] * n.y + cof[r][2] * n.z);
        const double len = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
        for (double x : t) p.nrm.push_back(len > 0 ? x / len : x);
      }
      if (any_uv) {
        const bool has = mesh.HasTextureCoords(0);
        p.uv.push_back(has ? mesh.mTextureCoords[0][i].x : 0.0);
        p.uv.push_back(has ? mesh.mTextureCoords[0][i].y : 0.0);
      }
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines (aiProcess_Triangulate made the rest triangles)
      const unsigned a = face.mIndices[0], b = face.mIndices[1], c = face.mIndices[2];
      p.tri.insert(p.tri.end(), {base + a, base + (sgn < 0 ? c : b), base + (sgn < 0 ? b : c)});
      p.mat.push_back(static_cast<int>(mesh.mMaterialIndex));
    }
  }
  if (!p.tri.empty()) o.parts.push_back(std::move(p));
  for (unsigned c = 0; c < node.mNumChildren; ++c) add_node(s, *node.mChildren[c], world, o);
}

using crackkit::module_abi::put_error;

}  // namespace

extern "C" {

int crackkit_assimp_read(const char* path, const void* bytes, size_t size, crackkit_assimp_scene* out, char* err,
                         size_t errlen) {
  std::memset(out, 0, sizeof *out);
  try {
    const char* dot = std::strrchr(path, '.');
    Assimp::Importer imp;
    // Triangulate polygons, index shared vertices (crackkit meshes are
    // indexed), split points/lines off, and refuse a scene whose indices or
    // counts are inconsistent rather than read past its arrays.
    const aiScene* s = imp.ReadFileFromMemory(
        bytes, size, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType |
                         aiProcess_ValidateDataStructure,
        dot ? dot + 1 : "");
    if (!s || !s->mRootNode || (s->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
      put_error(s ? "incomplete scene" : imp.GetErrorString(), err, errlen);
      return CRACKKIT_ASSIMP_CANNOT_READ;
    }
    auto o = std::make_unique<Owner>();
    for (unsigned i = 0; i < s->mNumMaterials; ++i) read_material(*s, *s->mMaterials[i], *o);
    add_node(*s, *s->mRootNode, Affine{}, *o);
    for (size_t i = 0; i < o->cmats.size(); ++i) {
      o->cmats[i].name = o->mat_names[i].c_str();
      o->cmats[i].texture = o->mat_textures[i].c_str();
      o->cmats[i].image_format = o->mat_formats[i].c_str();
      o->cmats[i].image = reinterpret_cast<const unsigned char*>(o->mat_images[i].data());
      o->cmats[i].image_size = o->mat_images[i].size();
    }
    for (const PartData& p : o->parts) {
      crackkit_assimp_part c{};
      c.name = p.name.c_str();
      c.nvertices = p.pos.size() / 3;
      c.positions = p.pos.data();
      c.normals = p.nrm.empty() ? nullptr : p.nrm.data();
      c.uvs = p.uv.empty() ? nullptr : p.uv.data();
      c.ntriangles = p.mat.size();
      c.triangles = p.tri.data();
      c.tri_material = p.mat.data();
      o->cparts.push_back(c);
    }
    out->nparts = o->cparts.size();
    out->parts = o->cparts.data();
    out->nmaterials = o->cmats.size();
    out->materials = o->cmats.data();
    out->owner = o.release();
    return CRACKKIT_ASSIMP_OK;
  } catch (const std::exception& e) {  // nothing may unwind through the C boundary
    put_error(e.what(), err, errlen);
    return CRACKKIT_ASSIMP_CANNOT_READ;
  }
}

void crackkit_assimp_free(crackkit_assimp_scene* scene) {
  if (!scene) return;
  delete static_cast<Owner*>(scene->owner);
  std::memset(scene, 0, sizeof *scene);
}

}  // extern "C"
