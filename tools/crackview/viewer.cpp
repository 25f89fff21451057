// crackview's program: GLFW window + OpenGL 3.3 core + Dear ImGui panel, or a
// hidden window rendering into an off-screen framebuffer for --screenshot
// (viewer_window.hpp): set-up, the scene on the GPU, one frame.
#include <GL/glew.h>
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "crackkit/error.hpp"
#include "crackkit/files.hpp"
#include "crackkit/image.hpp"
#include "viewer_window.hpp"

namespace crackview::detail {

namespace {
std::string g_glfw_error;
void glfw_error(int code, const char* what) { g_glfw_error = std::string(what) + " (GLFW error " + std::to_string(code) + ")"; }
}  // namespace

double now_s() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

void Viewer::parse_size() {
  int w = 0, h = 0;
  char x = 0;
  if (std::sscanf(opt_.size.c_str(), "%d%c%d", &w, &x, &h) != 3 || (x != 'x' && x != 'X') || w < 64 || h < 64 ||
      w > 8192 || h > 8192)
    fail_usage("--size: expected WxH with 64 <= W, H <= 8192, got \"" + opt_.size + "\"");
  width_ = w;
  height_ = h;
}

void Viewer::report(const std::string& msg, bool error) {
  message_ = msg;
  message_error_ = error;
  if (error)
    std::cerr << "crackview: error: " << msg << "\n";
  else
    tool_.info(msg);
}

void Viewer::load_files() {
  for (const auto& f : opt_.files) {
    Entry e;
    e.path = f;
    try {
      e.obj = std::make_unique<SceneObject>(load_scene_object(f));
      tool_.info(e.obj->summary);
    } catch (const Error& err) {
      // Headless runs stop here (exit 1, no PNG); a window shows the error
      // in the panel and stays usable.
      if (headless_) throw;
      e.error = err.message();
      report(e.error, true);
    }
    entries_.push_back(std::move(e));
  }
  if (!opt_.library.empty()) {
    try {
      library_ = read_library(opt_.library);
    } catch (const Error& err) {
      if (headless_) throw;
      library_error_ = err.message();
      report(library_error_, true);
    }
  }
  if (!opt_.grow.empty()) {
    try {
      grower_.emplace(opt_.grow);
    } catch (const Error& err) {
      if (headless_) throw;
      report(err.message(), true);
    }
  }
  if (opt_.files.empty()) slab_ = std::make_unique<SceneObject>(demo_slab(opt_.slab));
}

void Viewer::open_window() {
  glfwSetErrorCallback(glfw_error);
  if (!glfwInit())
    fail_input("", "cannot open a window: " + g_glfw_error + " (no display? run under xvfb-run -a)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, opt_.samples);
  if (headless_) glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
  win_ = glfwCreateWindow(width_, height_, "crackview", nullptr, nullptr);
  if (!win_) fail_input("", "cannot create an OpenGL 3.3 core window: " + g_glfw_error);
  glfwMakeContextCurrent(win_);
  glfwSwapInterval(headless_ || opt_.bench ? 0 : 1);
  glewExperimental = GL_TRUE;
  GLenum ge = glewInit();
  // GLEW on a core context may report GLEW_ERROR_NO_GLX_DISPLAY under EGL; only a
  // missing entry point we use is fatal.
  if (ge != GLEW_OK && !glGenVertexArrays)
    fail_input("", std::string("cannot load OpenGL functions: ") + reinterpret_cast<const char*>(glewGetErrorString(ge)));
  while (glGetError() != GL_NO_ERROR) {
  }
  tool_.info(std::string("OpenGL ") + reinterpret_cast<const char*>(glGetString(GL_VERSION)) + ", " +
             reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
  std::string err;
  if (!renderer_.init(err)) fail_input("", err);
  renderer_ok_ = true;
  if (headless_ && !offscreen_.init(width_, height_, opt_.samples, err)) fail_input("", err);
  glfwSetWindowUserPointer(win_, this);
  glfwSetMouseButtonCallback(win_, on_mouse_button);
  glfwSetCursorPosCallback(win_, on_cursor);
  glfwSetScrollCallback(win_, on_scroll);
  glfwSetKeyCallback(win_, on_key);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini next to the user's files
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(win_, true);  // chains to the callbacks above
  ImGui_ImplOpenGL3_Init("#version 330 core");
  imgui_ = true;
}

void Viewer::shutdown() {
  if (win_) {
    glfwMakeContextCurrent(win_);
    clear_gpu();
    for (auto* g : {&gpu_preview_, &gpu_preview_lines_, &gpu_marker_}) g->destroy();
    offscreen_.destroy();
    if (renderer_ok_) renderer_.destroy();
    if (imgui_) {
      ImGui_ImplOpenGL3_Shutdown();
      ImGui_ImplGlfw_Shutdown();
      ImGui::DestroyContext();
      imgui_ = false;
    }
    glfwDestroyWindow(win_);
    win_ = nullptr;
    glfwTerminate();
  }
}

void Viewer::clear_gpu() {
  for (auto& g : gpu_parts_) g.destroy();
  gpu_parts_.clear();
  gpu_lines_.destroy();
  batch_.destroy();
}

int Viewer::viewport_width() const {
  int w = width_;
  if (panel_ && !opt_.hide_panel) w -= static_cast<int>(kPanelWidth);
  return std::max(w, 16);
}

void Viewer::frame_all() {
  if (!obj_) return;
  Bounds b = obj_->bounds();
  if (state_->pieces()) b = state_->pieces()->bounds();
  cam_.frame(b, double(viewport_width()) / height_);
}

void Viewer::select(int i) {
  clear_gpu();
  gpu_preview_.destroy();
  gpu_preview_lines_.destroy();
  gpu_marker_.destroy();
  current_ = i;
  obj_ = nullptr;
  if (i >= 0 && i < int(entries_.size()) && entries_[i].obj) obj_ = entries_[i].obj.get();
  if (i < 0 && slab_) obj_ = slab_.get();
  state_->show(obj_);
  if (!obj_) return;
  if (obj_->kind == SceneKind::Pieces) {
    upload_pieces();
  } else {
    for (const auto& p : obj_->parts) gpu_parts_.push_back(upload_mesh(p.mesh, p.colour_index));
  }
  if (!obj_->lines.empty()) gpu_lines_ = upload_lines(obj_->lines);
  if (obj_->kind == SceneKind::Flat) {
    cam_.azimuth_deg = 0;
    cam_.elevation_deg = 0;
  } else {
    cam_.azimuth_deg = 30;
    cam_.elevation_deg = 25;
  }
  frame_all();
  message_ = obj_->summary;
  message_error_ = false;
}

// The moving parts (the pieces after Crack, or a pieces file) as one batch.
void Viewer::upload_pieces() {
  batch_.destroy();
  const SceneObject* moving = state_->pieces() ? state_->pieces() : obj_;
  std::vector<const Mesh*> meshes;
  for (const auto& p : moving->parts) meshes.push_back(&p.mesh);
  batch_ = upload_batch(meshes);
  report_box_bodies();
}

CrackSession* Viewer::crack_session() {
  const bool made = state_->has_session();
  CrackSession* s = state_->session();
  if (s && !made)
    for (const RepairFix& f : s->repairs().fixes) tool_.warn(obj_->path + ": repaired: " + f.what);
  return s;
}

void Viewer::set_impact(const SurfaceHit& hit) {
  crack_session();
  gpu_preview_.destroy();
  gpu_preview_lines_.destroy();
  gpu_marker_.destroy();
  // Marker: a cross on the surface and a stalk along the normal.
  Bounds b = obj_->bounds();
  double s = 0.03 * length(b.hi - b.lo);
  Vec3 n = hit.normal, t1 = normalized(cross(n, std::abs(n.y) < 0.9 ? Vec3{0, 1, 0} : Vec3{1, 0, 0})),
       t2 = cross(n, t1);
  std::array<float, 3> yellow{1.0f, 0.9f, 0.2f};
  gpu_marker_ = upload_lines({{hit.point - t1 * s, hit.point + t1 * s, yellow},
                              {hit.point - t2 * s, hit.point + t2 * s, yellow},
                              {hit.point, hit.point + n * (3 * s), yellow}});
  try {
    const CrackSession::Preview& p = state_->place_impact(hit, fracture_options());
    if (!library_ && !grower_) {
      report(opt_.library.empty() ? "impact placed; Crack needs --library LIBRARY.json or --grow TEXTURE"
                                  : library_error_,
             !opt_.library.empty());
      return;
    }
    preview_fracture_ms_ = p.result ? p.result->stats.seconds_total * 1000.0 : -1;
    gpu_preview_ = upload_mesh_coloured(p.cut, p.cut_of);
    gpu_preview_lines_ = upload_lines(p.cut_lines);
    report("impact at (" + std::to_string(p.hit.point.x) + ", " + std::to_string(p.hit.point.y) + ", " +
               std::to_string(p.hit.point.z) + "): pattern " + p.source,
           false);
  } catch (const Error& e) {
    if (headless_) throw;
    report(e.message(), true);
  }
}

void Viewer::refresh_preview() {
  if (state_->preview() && (!state_->pieces() || state_->held())) set_impact(state_->preview()->hit);
}

void Viewer::do_crack() {
  if (!state_->can_crack()) {
    report(library_ || grower_ ? "click the object to place the impact first"
                               : "Crack needs --library LIBRARY.json or --grow TEXTURE",
           true);
    return;
  }
  double t0 = now_s();
  ViewState::Cracked c;
  try {
    c = state_->crack(fracture_options());
  } catch (const Error& e) {
    if (headless_) throw;
    report(e.message(), true);
    return;
  }
  for (const auto& w : c.warnings) tool_.warn(w);
  upload_pieces();
  gpu_held_lines_.destroy();
  if (c.held) gpu_held_lines_ = upload_lines(state_->held_cracks());
  last_crack_ms_ = (now_s() - t0) * 1000.0;
  last_fracture_ms_ = c.fracture_ms;  // 0: paid at the preview
  const std::string took = " (fracture " + std::to_string(int(c.fracture_ms)) + " ms)";
  if (headless_ && !opt_.bench) tool_.info(std::to_string(c.pieces) + " pieces" + took);
  // No timing in a screenshot: its bytes must not change from run to run.
  report(std::to_string(c.pieces) + " pieces" + (c.held ? ", held: cracked, still in one piece (a harder hit breaks it)" : "") +
             (headless_ && !opt_.bench ? "" : took),
         false);
}


// --verbose: the bodies that collide as boxes, and why.
void Viewer::report_box_bodies() {
  const Simulation& sim = state_->physics().sim();
  for (size_t i = 0; i < sim.size(); ++i)
    if (sim.body(i).shape == BodyShape::Box)
      tool_.info("body " + std::to_string(i) + " collides as a box: " + sim.body(i).why_box);
}

void Viewer::reset() {
  const bool cracked = state_->pieces() != nullptr;
  state_->reset();
  gpu_held_lines_.destroy();
  if (cracked) batch_.destroy();
}


void Viewer::render_scene(int vw, int vh) {
  Mat4 view = cam_.view(), proj = cam_.projection(double(vw) / vh);
  renderer_.begin_frame(vw, vh, view, proj);
  if (!obj_) return;
  const SceneObject* pieces = state_->pieces();
  const auto& preview = state_->preview();
  bool moving = pieces || obj_->kind == SceneKind::Pieces;
  if (obj_->kind != SceneKind::Flat) {
    Bounds b = obj_->bounds();
    double ground = ground_height(b, opt_.drop);
    renderer_.draw_ground(ground, (b.lo + b.hi) * 0.5, std::max(2.0 * length(b.hi - b.lo), 1e-3));
  }
  const std::array<float, 3> wire{0.05f, 0.05f, 0.07f};
  if (moving) {
    // Per frame: one matrix per piece, one draw.
    batch_.set_models(state_->frame().models);
    renderer_.draw_batch(batch_);
    if (wireframe_) renderer_.draw_batch(batch_, true, wire);
  } else {
    for (const GpuMesh& g : gpu_parts_) {
      renderer_.draw(g, Mat4::identity());
      if (wireframe_) renderer_.draw_wire(g, Mat4::identity(), wire);
    }
  }
  if (gpu_lines_.vao) renderer_.draw_lines(gpu_lines_, Mat4::identity());
  // A Crack that held: the pieces at rest in the object's place, its cracks on them.
  const bool held = state_->held();
  if (held && gpu_held_lines_.vao) renderer_.draw_lines(gpu_held_lines_, Mat4::identity());
  if ((!pieces || held) && preview && show_pattern_ && gpu_preview_.vao) {
    // The cut inside the object, seen through it, and the cracks on its surface.
    // (Each wall once, as its two caps would blend at 0.45: 1 - 0.55^2.)
    renderer_.draw(gpu_preview_, Mat4::identity(), 0.7f, /*through=*/true);
    renderer_.draw_lines(gpu_preview_lines_, Mat4::identity());
  }
  if ((!pieces || held) && gpu_marker_.vao) renderer_.draw_lines(gpu_marker_, Mat4::identity(), true);
}

void Viewer::one_frame(bool headless) {
  double t = now_s();
  double dt = last_frame_ > 0 ? t - last_frame_ : 0;
  last_frame_ = t;
  fps_acc_ += dt;
  ++fps_frames_;
  if (fps_acc_ >= 0.5 || fps_ == 0) {
    if (fps_acc_ > 0) {
      fps_ = fps_frames_ / fps_acc_;
      frame_ms_ = 1000.0 * fps_acc_ / fps_frames_;
    }
    fps_acc_ = 0;
    fps_frames_ = 0;
  }
  if (!headless) state_->advance(dt);
  if (headless) offscreen_.bind();
  glfwGetWindowSize(win_, &width_, &height_);
  int fbw, fbh;
  glfwGetFramebufferSize(win_, &fbw, &fbh);
  if (headless) fbw = width_, fbh = height_;
  double sx = double(fbw) / std::max(1, width_);
  int vw = static_cast<int>(viewport_width() * sx);
  render_scene(std::max(vw, 1), std::max(fbh, 1));
  glViewport(0, 0, fbw, fbh);
  draw_ui(width_, height_);
}

// What fracture would be given: the force on the slider, the seed, and the
// library entries to pick from (--texture / --material, the target's own
// texture by default, as fracture does).
FractureOptions Viewer::fracture_options() const {
  FractureOptions fo;
  fo.force = force_;
  fo.seed = opt_.seed;
  fo.material = opt_.material;
  fo.texture = opt_.texture;
  const CrackSession* session = state_->has_session() ? state_->session() : nullptr;
  if (fo.texture.empty() && library_ && session) fo.texture = target_texture_in_library(session->mesh(), *library_);
  return fo;
}

void Viewer::screenshot() {
  std::vector<unsigned char> rgb = offscreen_.read_rgb();
  Canvas c(width_, height_);
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      const unsigned char* p = &rgb[(static_cast<size_t>(y) * width_ + x) * 3];
      c.pixel(x, y, {p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f});
    }
  c.save_png(opt_.screenshot);  // atomic: temp file, then rename
}

}  // namespace crackview::detail
