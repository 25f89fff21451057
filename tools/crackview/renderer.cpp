// OpenGL 3.3 core rendering for crackview (renderer.hpp).
#include "renderer.hpp"

#include <cstring>
#include <unordered_map>

#include "crackkit/image.hpp"

namespace crackview {

namespace {

const char* kVertex = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_nrm;
layout(location = 2) in vec3 a_col;
layout(location = 3) in float a_piece;
uniform mat4 u_model, u_view, u_proj;
uniform int u_batched;           // 1: the model matrix of piece a_piece, from u_models
uniform samplerBuffer u_models;  // 4 RGBA32F texels (columns) per piece
out vec3 v_pos;   // view space
out vec3 v_world;
out vec3 v_nrm;
out vec3 v_col;
void main() {
  mat4 model = u_model;
  if (u_batched == 1) {
    int b = int(a_piece + 0.5) * 4;
    model = mat4(texelFetch(u_models, b), texelFetch(u_models, b + 1), texelFetch(u_models, b + 2),
                 texelFetch(u_models, b + 3));
  }
  vec4 w = model * vec4(a_pos, 1.0);
  vec4 e = u_view * w;
  v_pos = e.xyz;
  v_world = w.xyz;
  v_nrm = mat3(u_view) * mat3(model) * a_nrm;  // rigid model: no inverse-transpose needed
  v_col = a_col;
  gl_Position = u_proj * e;
}
)";

// u_mode: 0 lit surface, 1 flat u_colour (wire, marker), 2 ground, 3 vertex colour unlit (lines).
const char* kFragment = R"(#version 330 core
in vec3 v_pos;
in vec3 v_world;
in vec3 v_nrm;
in vec3 v_col;
uniform int u_mode;
uniform int u_smooth;
uniform vec3 u_colour;
uniform float u_alpha;
uniform float u_scale;
out vec4 frag;
void main() {
  if (u_mode == 1) { frag = vec4(u_colour, 1.0); return; }
  if (u_mode == 3) { frag = vec4(v_col, 1.0); return; }
  vec3 n;
  vec3 fn = normalize(cross(dFdx(v_pos), dFdy(v_pos)));  // faces the eye
  if (u_smooth == 1 && dot(v_nrm, v_nrm) > 1e-12) {
    n = normalize(v_nrm);
    if (dot(n, -v_pos) < 0.0) n = -n;  // two-sided: open meshes show their inside
  } else {
    n = fn;
  }
  vec3 base = v_col;
  if (u_mode == 2) {
    vec2 c = floor(v_world.xz / u_scale);
    float k = mod(c.x + c.y, 2.0);
    base = mix(vec3(0.30, 0.32, 0.35), vec3(0.36, 0.38, 0.41), k);
  }
  vec3 eye = normalize(-v_pos);
  vec3 key = normalize(vec3(0.45, 0.75, 0.5));
  vec3 fill = normalize(vec3(-0.6, 0.2, 0.3));
  float d = max(dot(n, key), 0.0);
  float f = max(dot(n, fill), 0.0);
  vec3 h = normalize(key + eye);
  float s = pow(max(dot(n, h), 0.0), 48.0) * 0.35;
  vec3 c = base * (0.22 + 0.68 * d + 0.18 * f) + vec3(s);
  frag = vec4(c, u_alpha);
}
)";

GLuint compile(GLenum type, const char* src, std::string& error) {
  GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    error = std::string("shader compile failed: ") + log;
    glDeleteShader(s);
    return 0;
  }
  return s;
}

struct Vertex {
  float p[3], n[3], c[3];
  float piece;  // index into the batch's matrices (0 when not batched)
};

std::array<float, 3> interior_colour() { return {0.82f, 0.42f, 0.28f}; }

GpuMesh make_gpu(const std::vector<Vertex>& verts, const std::vector<uint32_t>& idx, bool smooth, bool lines) {
  GpuMesh g;
  g.smooth = smooth;
  g.lines = lines;
  g.vertices = verts.size();
  glGenVertexArrays(1, &g.vao);
  glBindVertexArray(g.vao);
  glGenBuffers(1, &g.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(verts.size() * sizeof(Vertex)), verts.data(), GL_STATIC_DRAW);
  for (int a = 0; a < 4; ++a) {
    glEnableVertexAttribArray(a);
    glVertexAttribPointer(a, a < 3 ? 3 : 1, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<void*>(sizeof(float) * 3 * a));
  }
  if (!idx.empty()) {
    glGenBuffers(1, &g.ibo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(idx.size() * sizeof(uint32_t)), idx.data(), GL_STATIC_DRAW);
    g.count = static_cast<GLsizei>(idx.size());
  } else {
    g.count = static_cast<GLsizei>(verts.size());
  }
  glBindVertexArray(0);
  return g;
}

// Indexed upload with one colour per triangle. Vertices are welded by value
// (position, normal, colour as uploaded): a mesh whose vertices are split
// more than its attributes need (fracture's pieces are) costs the GPU only
// the distinct ones, and a vertex shared by triangles of different colours
// is split.
struct VertexKey {
  float v[9];
  bool operator==(const VertexKey& o) const { return std::memcmp(v, o.v, sizeof v) == 0; }
};
struct VertexKeyHash {
  size_t operator()(const VertexKey& k) const {
    uint64_t h = 1469598103934665603ULL;  // FNV-1a over the bytes
    const unsigned char* b = reinterpret_cast<const unsigned char*>(k.v);
    for (size_t i = 0; i < sizeof k.v; ++i) h = (h ^ b[i]) * 1099511628211ULL;
    return static_cast<size_t>(h);
  }
};

void append_welded(const crackkit::Mesh& m, const std::vector<std::array<float, 3>>& tri_colour_table,
                   const std::vector<int>& tri_colour, float piece, std::vector<Vertex>& verts,
                   std::vector<uint32_t>& idx) {
  std::unordered_map<VertexKey, uint32_t, VertexKeyHash> slot;
  slot.reserve(m.positions.size() * 2);
  bool smooth = m.has_normals();
  // Most corners repeat a vertex index already seen with the same colour:
  // those skip the hash (the weld by value runs once per distinct index).
  std::vector<int> seen_colour(m.positions.size(), -1);
  std::vector<uint32_t> seen_slot(m.positions.size(), 0);
  for (size_t t = 0; t < m.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      uint32_t vi = m.triangles[t][k];
      if (seen_colour[vi] == tri_colour[t]) {
        idx.push_back(seen_slot[vi]);
        continue;
      }
      Vertex x;
      const auto& p = m.positions[vi];
      x.p[0] = float(p.x), x.p[1] = float(p.y), x.p[2] = float(p.z);
      if (smooth) {
        const auto& n = m.normals[vi];
        x.n[0] = float(n.x), x.n[1] = float(n.y), x.n[2] = float(n.z);
      } else {
        x.n[0] = x.n[1] = x.n[2] = 0;
      }
      const auto& c = tri_colour_table[tri_colour[t]];
      x.c[0] = c[0], x.c[1] = c[1], x.c[2] = c[2];
      x.piece = piece;
      VertexKey key;
      std::memcpy(key.v, &x, sizeof key.v);
      auto [it, fresh] = slot.emplace(key, static_cast<uint32_t>(verts.size()));
      if (fresh) verts.push_back(x);
      idx.push_back(it->second);
      seen_colour[vi] = tri_colour[t];
      seen_slot[vi] = it->second;
    }
}

GpuMesh upload_with(const crackkit::Mesh& m, const std::vector<std::array<float, 3>>& tri_colour_table,
                    const std::vector<int>& tri_colour) {
  std::vector<Vertex> verts;
  std::vector<uint32_t> idx;
  verts.reserve(m.positions.size());
  idx.reserve(m.triangles.size() * 3);
  append_welded(m, tri_colour_table, tri_colour, 0.0f, verts, idx);
  return make_gpu(verts, idx, m.has_normals(), false);
}


}  // namespace

void GpuMesh::destroy() {
  if (ibo) glDeleteBuffers(1, &ibo);
  if (vbo) glDeleteBuffers(1, &vbo);
  if (vao) glDeleteVertexArrays(1, &vao);
  vao = vbo = ibo = 0;
  count = 0;
}

namespace {
void material_colours(const crackkit::Mesh& m, std::vector<std::array<float, 3>>& table, std::vector<int>& tri_colour) {
  table.clear();
  tri_colour.assign(m.triangles.size(), 0);
  for (const auto& mat : m.materials) {
    if (mat.name.rfind("interior", 0) == 0)
      table.push_back(interior_colour());
    else
      table.push_back({float(mat.base_color[0]), float(mat.base_color[1]), float(mat.base_color[2])});
  }
  if (table.empty()) table.push_back({0.8f, 0.8f, 0.8f});
  for (size_t t = 0; t < m.triangles.size() && t < m.tri_material.size(); ++t) {
    int k = m.tri_material[t];
    tri_colour[t] = (k >= 0 && k < int(table.size())) ? k : 0;
  }
}
}  // namespace

GpuMesh upload_mesh(const crackkit::Mesh& m, int colour_index) {
  std::vector<std::array<float, 3>> table;
  std::vector<int> tri_colour(m.triangles.size(), 0);
  if (colour_index >= 0)
    table.push_back(crackkit::palette(colour_index));
  else
    material_colours(m, table, tri_colour);
  return upload_with(m, table, tri_colour);
}

GpuBatch upload_batch(const std::vector<const crackkit::Mesh*>& meshes) {
  GpuBatch b;
  std::vector<Vertex> verts;
  std::vector<uint32_t> idx;
  bool smooth = true;
  for (size_t i = 0; i < meshes.size(); ++i) {
    std::vector<std::array<float, 3>> table;
    std::vector<int> tri_colour;
    material_colours(*meshes[i], table, tri_colour);
    append_welded(*meshes[i], table, tri_colour, static_cast<float>(i), verts, idx);
    smooth = smooth && meshes[i]->has_normals();
  }
  b.mesh = make_gpu(verts, idx, smooth, false);
  b.pieces = meshes.size();
  glGenBuffers(1, &b.tbo);
  glBindBuffer(GL_TEXTURE_BUFFER, b.tbo);
  glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(std::max<size_t>(1, b.pieces) * 16 * sizeof(float)), nullptr,
               GL_STREAM_DRAW);
  glGenTextures(1, &b.tex);
  glBindTexture(GL_TEXTURE_BUFFER, b.tex);
  glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, b.tbo);
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
  glBindTexture(GL_TEXTURE_BUFFER, 0);
  return b;
}

void GpuBatch::set_models(const std::vector<Mat4>& models) {
  std::vector<float> f(models.size() * 16);
  for (size_t i = 0; i < models.size(); ++i) {
    auto m = models[i].to_float();
    std::copy(m.begin(), m.end(), f.begin() + i * 16);
  }
  glBindBuffer(GL_TEXTURE_BUFFER, tbo);
  glBufferSubData(GL_TEXTURE_BUFFER, 0, static_cast<GLsizeiptr>(f.size() * sizeof(float)), f.data());
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
}

void GpuBatch::destroy() {
  mesh.destroy();
  if (tex) glDeleteTextures(1, &tex);
  if (tbo) glDeleteBuffers(1, &tbo);
  tex = tbo = 0;
  pieces = 0;
}

void Renderer::draw_batch(const GpuBatch& b, bool wire, std::array<float, 3> colour) {
  if (!b.mesh.vao) return;
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_BUFFER, b.tex);
  glUniform1i(u_models_, 0);
  glUniform1i(u_batched_, 1);
  if (wire)
    draw_wire(b.mesh, Mat4::identity(), colour);
  else
    draw(b.mesh, Mat4::identity());
  glUniform1i(u_batched_, 0);
  glBindTexture(GL_TEXTURE_BUFFER, 0);
}

GpuMesh upload_mesh_coloured(const crackkit::Mesh& m, const std::vector<int>& tri_colour) {
  std::vector<std::array<float, 3>> table;
  std::unordered_map<int, int> slot;
  std::vector<int> mapped(m.triangles.size(), 0);
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    int c = t < tri_colour.size() ? tri_colour[t] : 0;
    auto it = slot.find(c);
    if (it == slot.end()) {
      it = slot.emplace(c, int(table.size())).first;
      table.push_back(crackkit::palette(c));
    }
    mapped[t] = it->second;
  }
  if (table.empty()) table.push_back({1, 1, 1});
  return upload_with(m, table, mapped);
}

GpuMesh upload_lines(const std::vector<crackkit::view::SceneLine>& lines) {
  std::vector<Vertex> verts;
  verts.reserve(lines.size() * 2);
  for (const auto& l : lines)
    for (const Vec3& p : {l.a, l.b}) {
      Vertex v{};
      v.p[0] = float(p.x), v.p[1] = float(p.y), v.p[2] = float(p.z);
      std::memcpy(v.c, l.colour.data(), sizeof v.c);
      verts.push_back(v);
    }
  return make_gpu(verts, {}, false, true);
}

bool Renderer::init(std::string& error) {
  GLuint vs = compile(GL_VERTEX_SHADER, kVertex, error);
  if (!vs) return false;
  GLuint fs = compile(GL_FRAGMENT_SHADER, kFragment, error);
  if (!fs) return false;
  prog_ = glCreateProgram();
  glAttachShader(prog_, vs);
  glAttachShader(prog_, fs);
  glLinkProgram(prog_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(prog_, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetProgramInfoLog(prog_, sizeof log, nullptr, log);
    error = std::string("shader link failed: ") + log;
    return false;
  }
  u_model_ = glGetUniformLocation(prog_, "u_model");
  u_view_ = glGetUniformLocation(prog_, "u_view");
  u_proj_ = glGetUniformLocation(prog_, "u_proj");
  u_mode_ = glGetUniformLocation(prog_, "u_mode");
  u_colour_ = glGetUniformLocation(prog_, "u_colour");
  u_alpha_ = glGetUniformLocation(prog_, "u_alpha");
  u_smooth_ = glGetUniformLocation(prog_, "u_smooth");
  u_scale_ = glGetUniformLocation(prog_, "u_scale");
  u_batched_ = glGetUniformLocation(prog_, "u_batched");
  u_models_ = glGetUniformLocation(prog_, "u_models");
  // Unit ground quad in xz, scaled per frame by its model matrix.
  std::vector<Vertex> q(4);
  const float xz[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  for (int i = 0; i < 4; ++i) {
    q[i] = Vertex{{xz[i][0], 0, xz[i][1]}, {0, 1, 0}, {0.3f, 0.3f, 0.3f}, 0.0f};
  }
  ground_ = make_gpu(q, {0, 2, 1, 0, 3, 2}, true, false);
  return true;
}

void Renderer::begin_frame(int width, int height, const Mat4& view, const Mat4& proj) {
  view_ = view;
  proj_ = proj;
  glViewport(0, 0, width, height);
  glClearColor(0.12f, 0.13f, 0.15f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);  // open meshes are single-sided: show both faces
  glUseProgram(prog_);
  auto v = view.to_float(), p = proj.to_float();
  glUniformMatrix4fv(u_view_, 1, GL_FALSE, v.data());
  glUniformMatrix4fv(u_proj_, 1, GL_FALSE, p.data());
  glUniform1i(u_batched_, 0);
}

void Renderer::draw(const GpuMesh& m, const Mat4& model, float alpha, bool through) {
  if (!m.vao) return;
  glUseProgram(prog_);
  auto f = model.to_float();
  glUniformMatrix4fv(u_model_, 1, GL_FALSE, f.data());
  glUniform1i(u_mode_, 0);
  glUniform1i(u_smooth_, m.smooth ? 1 : 0);
  glUniform1f(u_alpha_, alpha);
  if (alpha < 1) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
  }
  if (through) {
    // Seen through the object: one face of each closed surface's pair is
    // enough (a cut wall is the cap of the pieces on both its sides), half
    // the blended fragments.
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
  }
  glBindVertexArray(m.vao);
  glDrawElements(GL_TRIANGLES, m.count, GL_UNSIGNED_INT, nullptr);
  if (through) {
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
  }
  if (alpha < 1) {
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
  }
}

void Renderer::draw_wire(const GpuMesh& m, const Mat4& model, std::array<float, 3> colour) {
  if (!m.vao) return;
  auto f = model.to_float();
  glUniformMatrix4fv(u_model_, 1, GL_FALSE, f.data());
  glUniform1i(u_mode_, 1);
  glUniform3f(u_colour_, colour[0], colour[1], colour[2]);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glEnable(GL_POLYGON_OFFSET_LINE);
  glPolygonOffset(-1.0f, -1.0f);
  glBindVertexArray(m.vao);
  glDrawElements(GL_TRIANGLES, m.count, GL_UNSIGNED_INT, nullptr);
  glDisable(GL_POLYGON_OFFSET_LINE);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

void Renderer::draw_lines(const GpuMesh& m, const Mat4& model, bool through) {
  if (!m.vao) return;
  auto f = model.to_float();
  glUniformMatrix4fv(u_model_, 1, GL_FALSE, f.data());
  glUniform1i(u_mode_, 3);
  if (through) glDisable(GL_DEPTH_TEST);
  glBindVertexArray(m.vao);
  glDrawArrays(GL_LINES, 0, m.count);
  if (through) glEnable(GL_DEPTH_TEST);
}

void Renderer::draw_ground(double y, Vec3 centre, double half) {
  Mat4 model = crackkit::view::translation({centre.x, y, centre.z}) * crackkit::view::scaling(half);
  auto f = model.to_float();
  glUniformMatrix4fv(u_model_, 1, GL_FALSE, f.data());
  glUniform1i(u_mode_, 2);
  glUniform1i(u_smooth_, 1);
  glUniform1f(u_alpha_, 1.0f);
  glUniform1f(u_scale_, static_cast<float>(half / 20.0));
  // Just behind whatever rests on it, so a piece's face on the ground wins.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 1.0f);
  glBindVertexArray(ground_.vao);
  glDrawElements(GL_TRIANGLES, ground_.count, GL_UNSIGNED_INT, nullptr);
  glDisable(GL_POLYGON_OFFSET_FILL);
}

void Renderer::destroy() {
  ground_.destroy();
  if (prog_) glDeleteProgram(prog_);
  prog_ = 0;
}

bool OffscreenTarget::init(int w, int h, int samples, std::string& error) {
  w_ = w;
  h_ = h;
  glGenFramebuffers(1, &ms_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, ms_fbo_);
  glGenRenderbuffers(1, &ms_colour_);
  glBindRenderbuffer(GL_RENDERBUFFER, ms_colour_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, ms_colour_);
  glGenRenderbuffers(1, &ms_depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, ms_depth_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, ms_depth_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    error = "off-screen framebuffer (" + std::to_string(samples) + "x MSAA) is incomplete";
    return false;
  }
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glGenRenderbuffers(1, &colour_);
  glBindRenderbuffer(GL_RENDERBUFFER, colour_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    error = "off-screen resolve framebuffer is incomplete";
    return false;
  }
  bind();
  return true;
}

void OffscreenTarget::bind() { glBindFramebuffer(GL_FRAMEBUFFER, ms_fbo_); }

std::vector<unsigned char> OffscreenTarget::read_rgb() {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, ms_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_);
  glBlitFramebuffer(0, 0, w_, h_, 0, 0, w_, h_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  std::vector<unsigned char> gl_rows(static_cast<size_t>(w_) * h_ * 3);
  glReadPixels(0, 0, w_, h_, GL_RGB, GL_UNSIGNED_BYTE, gl_rows.data());
  // GL's row 0 is the bottom; images start at the top.
  std::vector<unsigned char> out(gl_rows.size());
  const size_t row = static_cast<size_t>(w_) * 3;
  for (int y = 0; y < h_; ++y) std::memcpy(&out[y * row], &gl_rows[(h_ - 1 - y) * row], row);
  bind();
  return out;
}

void OffscreenTarget::destroy() {
  for (GLuint* r : {&ms_colour_, &ms_depth_, &colour_})
    if (*r) glDeleteRenderbuffers(1, r), *r = 0;
  for (GLuint* f : {&ms_fbo_, &fbo_})
    if (*f) glDeleteFramebuffers(1, f), *f = 0;
}

}  // namespace crackview
