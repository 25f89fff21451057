// crackview's OpenGL 3.3 core renderer: meshes go to the GPU once (one VAO
// per part); a frame only sets one model matrix per part, so animating N
// pieces costs N uniform updates and N draw calls, never a re-upload.
#pragma once
#include <GL/glew.h>

#include <array>
#include <string>
#include <vector>

#include "crackkit/mesh.hpp"
#include "crackkit/view_math.hpp"
#include "crackkit/view_scene.hpp"

namespace crackview {

using crackkit::Vec3;
using crackkit::view::Mat4;

struct GpuMesh {
  GLuint vao = 0, vbo = 0, ibo = 0;
  GLsizei count = 0;      // indices (triangles) or vertices (lines)
  size_t vertices = 0;    // on the GPU (after welding)
  bool smooth = false;    // has vertex normals (else flat shading from derivatives)
  bool lines = false;
  void destroy();
};

// Vertex colour rules: colour_index >= 0 -> palette; a material whose name
// starts with "interior" -> the interior colour (warm terracotta), so the
// fracture's caps read apart from the source surface; else the material's
// base colour.
GpuMesh upload_mesh(const crackkit::Mesh& m, int colour_index);
// Per-triangle colour indices (pattern preview: one colour per volume).
GpuMesh upload_mesh_coloured(const crackkit::Mesh& m, const std::vector<int>& tri_colour);
GpuMesh upload_lines(const std::vector<crackkit::view::SceneLine>& lines);

// All pieces of a fracture in one vertex buffer (each vertex knows its
// piece) and their model matrices in a texture buffer: a frame uploads N
// matrices (64 bytes each) and draws once, however many pieces there are.
struct GpuBatch {
  GpuMesh mesh;
  GLuint tbo = 0, tex = 0;
  size_t pieces = 0;
  void set_models(const std::vector<Mat4>& models);
  void destroy();
};
GpuBatch upload_batch(const std::vector<const crackkit::Mesh*>& meshes);

class Renderer {
 public:
  bool init(std::string& error);
  void begin_frame(int width, int height, const Mat4& view, const Mat4& proj);
  // Lit surfaces; alpha < 1 draws translucent (no depth writes); `through`:
  // not hidden by what was drawn before (no depth test).
  void draw(const GpuMesh& m, const Mat4& model, float alpha = 1.0f, bool through = false);
  // Edges on top of the shaded surface (polygon offset).
  void draw_wire(const GpuMesh& m, const Mat4& model, std::array<float, 3> colour);
  void draw_lines(const GpuMesh& m, const Mat4& model, bool through = false);
  // A batch with the matrices last given to set_models (wire: edges only).
  void draw_batch(const GpuBatch& b, bool wire = false, std::array<float, 3> colour = {0, 0, 0});
  // A checkered ground plane at height y, `half` wide around centre.
  void draw_ground(double y, Vec3 centre, double half);
  void destroy();

 private:
  GLuint prog_ = 0;
  GLint u_model_ = -1, u_view_ = -1, u_proj_ = -1, u_mode_ = -1, u_colour_ = -1, u_alpha_ = -1, u_smooth_ = -1,
        u_scale_ = -1, u_batched_ = -1, u_models_ = -1;
  GpuMesh ground_;
  Mat4 view_, proj_;
};

// Off-screen target for --screenshot: multisampled colour + depth (--samples,
// 0 = none), resolved to a plain framebuffer that glReadPixels reads.
class OffscreenTarget {
 public:
  bool init(int w, int h, int samples, std::string& error);
  void bind();
  // Resolves and returns RGB rows top-first (flipped from GL's bottom-first).
  std::vector<unsigned char> read_rgb();
  void destroy();

 private:
  int w_ = 0, h_ = 0;
  GLuint ms_fbo_ = 0, ms_colour_ = 0, ms_depth_ = 0, fbo_ = 0, colour_ = 0;
};

}  // namespace crackview
