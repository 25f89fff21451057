// crackview's program: GLFW window + OpenGL 3.3 core + Dear ImGui panel, or a
// hidden window rendering into an off-screen framebuffer for --screenshot.
#include "viewer.hpp"

#include <GL/glew.h>
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <future>
#include <iostream>
#include <memory>

#include "crackkit/error.hpp"
#include "crackkit/files.hpp"
#include "crackkit/image.hpp"
#include "crackkit/view_scene.hpp"
#include "crackkit/view_state.hpp"
#include "renderer.hpp"

namespace crackview {

using namespace crackkit;
using namespace crackkit::view;

namespace {

constexpr float kPanelWidth = 300.0f;
std::string g_glfw_error;
void glfw_error(int code, const char* what) { g_glfw_error = std::string(what) + " (GLFW error " + std::to_string(code) + ")"; }

double now_s() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

struct Entry {
  std::string path;
  std::unique_ptr<SceneObject> obj;
  std::string error;  // why it did not open
};

struct FrameStats {
  std::vector<double> ms;
  double mean() const {
    double s = 0;
    for (double x : ms) s += x;
    return ms.empty() ? 0 : s / ms.size();
  }
  double median() const {
    if (ms.empty()) return 0;
    std::vector<double> v = ms;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  }
};

class Viewer {
 public:
  Viewer(const Options& o, const Tool& tool) : opt_(o), tool_(tool) {}
  ~Viewer() { shutdown(); }
  void run();

 private:
  // set-up
  void parse_size();
  void load_files();
  void open_window();
  void shutdown();
  // scene
  void select(int i);
  void clear_gpu();
  CrackSession* crack_session();
  void upload_pieces();
  void set_impact(const SurfaceHit& hit);
  void refresh_preview();
  void do_crack();
  void report_box_bodies();
  void reset();
  void frame_all();
  // frame
  void render_scene(int vw, int vh);
  void draw_ui(int w, int h);
  void one_frame(bool headless);
  void screenshot();
  FractureOptions fracture_options() const;
  void report(const std::string& msg, bool error);
  // input
  static void on_mouse_button(GLFWwindow*, int, int, int);
  static void on_cursor(GLFWwindow*, double, double);
  static void on_scroll(GLFWwindow*, double, double);
  static void on_key(GLFWwindow*, int, int, int, int);
  void pick_at(double x, double y);
  int viewport_width() const;

  const Options& opt_;
  const Tool& tool_;
  int width_ = 1280, height_ = 720;
  bool headless_ = false;
  GLFWwindow* win_ = nullptr;
  bool imgui_ = false;
  Renderer renderer_;
  bool renderer_ok_ = false;
  OffscreenTarget offscreen_;

  std::vector<Entry> entries_;
  int current_ = -1;
  const SceneObject* obj_ = nullptr;  // the one shown (entries_[current_] or the generated slab)
  std::unique_ptr<SceneObject> slab_;
  std::vector<GpuMesh> gpu_parts_;
  GpuMesh gpu_lines_;

  std::optional<Library> library_;
  std::string library_error_;
  std::unique_ptr<ViewState> state_;  // made once the library is read
  GpuMesh gpu_preview_, gpu_preview_lines_, gpu_marker_;
  GpuBatch batch_;  // moving parts: the pieces after Crack, or a pieces file

  OrbitCamera cam_;
  bool wireframe_ = false, show_pattern_ = true, help_ = false, panel_ = true;
  float speed_ = 1.0f, force_ = 1.0f;  // the panel's sliders
  std::string message_;
  bool message_error_ = false;
  // mouse
  bool left_down_ = false, pan_down_ = false, dragged_ = false;
  double press_x_ = 0, press_y_ = 0, last_x_ = 0, last_y_ = 0;
  // timing
  double last_frame_ = 0, fps_ = 0, frame_ms_ = 0, fps_acc_ = 0;
  int fps_frames_ = 0;
  double last_crack_ms_ = -1, last_fracture_ms_ = -1, preview_fracture_ms_ = -1;
};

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
    if (!library_) {
      report(opt_.library.empty() ? "impact placed; Crack needs --library LIBRARY.json" : library_error_,
             !opt_.library.empty());
      return;
    }
    preview_fracture_ms_ = p.result ? p.result->stats.seconds_total * 1000.0 : -1;
    gpu_preview_ = upload_mesh_coloured(p.cut, p.cut_of);
    gpu_preview_lines_ = upload_lines(p.cut_lines);
    report("impact at (" + std::to_string(p.hit.point.x) + ", " + std::to_string(p.hit.point.y) + ", " +
               std::to_string(p.hit.point.z) + "): pattern " + library_->entries[p.entry].texture + "/" +
               library_->entries[p.entry].material,
           false);
  } catch (const Error& e) {
    if (headless_) throw;
    report(e.message(), true);
  }
}

void Viewer::refresh_preview() {
  if (state_->preview() && !state_->pieces()) set_impact(state_->preview()->hit);
}

void Viewer::do_crack() {
  if (!state_->can_crack()) {
    report(library_ ? "click the object to place the impact first" : "Crack needs --library LIBRARY.json", true);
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
  last_crack_ms_ = (now_s() - t0) * 1000.0;
  last_fracture_ms_ = c.fracture_ms;  // 0: paid at the preview
  const std::string took = " (fracture " + std::to_string(int(c.fracture_ms)) + " ms)";
  if (headless_ && !opt_.bench) tool_.info(std::to_string(c.pieces) + " pieces" + took);
  // No timing in a screenshot: its bytes must not change from run to run.
  report(std::to_string(c.pieces) + " pieces" + (headless_ && !opt_.bench ? "" : took), false);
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
  if (!pieces && preview && show_pattern_ && gpu_preview_.vao) {
    // The cut inside the object, seen through it, and the cracks on its surface.
    renderer_.draw(gpu_preview_, Mat4::identity(), 0.45f, /*through=*/true);
    renderer_.draw_lines(gpu_preview_lines_, Mat4::identity());
  }
  if (!pieces && gpu_marker_.vao) renderer_.draw_lines(gpu_marker_, Mat4::identity(), true);
}

void Viewer::draw_ui(int w, int h) {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  // Frame-rate counter, top-left (report §3.6).
  ImGui::SetNextWindowPos(ImVec2(8, 8));
  ImGui::SetNextWindowBgAlpha(0.55f);
  ImGui::Begin("##fps", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoInputs |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
  if (headless_ && !opt_.bench)
    // A screenshot is an output like any other: same arguments, same bytes
    // (the measured rate would differ every run; --verbose prints it).
    ImGui::Text("-- fps  (off-screen)");
  else
    ImGui::Text("%.1f fps  %.2f ms", fps_, frame_ms_);
  size_t tris = 0;
  const SceneObject* pieces = state_->pieces();
  const auto& preview = state_->preview();
  if (obj_) tris = pieces ? pieces->triangle_count() : obj_->triangle_count();
  ImGui::Text("%zu triangles", tris);
  ImGui::End();

  if (panel_ && !opt_.hide_panel) {
    ImGui::SetNextWindowPos(ImVec2(w - kPanelWidth, 0));
    ImGui::SetNextWindowSize(ImVec2(kPanelWidth, float(h)));
    ImGui::Begin("crackview", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                     ImGuiWindowFlags_NoSavedSettings);
    // Object selector.
    std::string label = obj_ ? obj_->name : (current_ >= 0 ? entries_[current_].path : "(nothing)");
    if (ImGui::BeginCombo("object", label.c_str())) {
      for (int i = 0; i < int(entries_.size()); ++i) {
        std::string name = entries_[i].obj ? entries_[i].obj->name : entries_[i].path + " (error)";
        if (ImGui::Selectable((name + "##" + std::to_string(i)).c_str(), i == current_)) select(i);
      }
      if (slab_ && ImGui::Selectable("generated slab", current_ < 0)) select(-1);
      ImGui::EndCombo();
    }
    if (obj_) ImGui::TextWrapped("%s (%s)", obj_->summary.c_str(), kind_name(obj_->kind));
    if (current_ >= 0 && !entries_[current_].error.empty())
      ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", entries_[current_].error.c_str());
    ImGui::Separator();
    ImGui::Text("library: %s", library_ ? (std::to_string(library_->entries.size()) + " entries").c_str()
                                        : (opt_.library.empty() ? "none (--library)" : "error"));
    if (ImGui::SliderFloat("force", &force_, 0.1f, 5.0f, "%.2f")) refresh_preview();
    bool can_crack = obj_ && obj_->kind == SceneKind::Target && !pieces;
    if (can_crack) {
      if (preview)
        ImGui::Text("impact %.3f %.3f %.3f", preview->hit.point.x, preview->hit.point.y, preview->hit.point.z);
      else
        ImGui::TextDisabled("click the object to place the impact");
    }
    ImGui::BeginDisabled(!state_->can_crack());
    if (ImGui::Button("Crack", ImVec2(-1, 0))) do_crack();
    ImGui::EndDisabled();
    if (last_crack_ms_ >= 0 && !(headless_ && !opt_.bench)) ImGui::Text("last crack: %.1f ms", last_crack_ms_);
    ImGui::Separator();
    if (ImGui::Button(state_->paused() ? "Continue" : "Pause", ImVec2(135, 0))) state_->set_paused(!state_->paused());
    ImGui::SameLine();
    if (ImGui::Button("Reset", ImVec2(-1, 0))) reset();
    if (ImGui::SliderFloat("speed", &speed_, 0.0f, 2.0f, "%.2fx")) state_->set_speed(speed_);
    ImGui::Checkbox("wireframe (W)", &wireframe_);
    ImGui::Checkbox("show crack pattern", &show_pattern_);
    if (ImGui::Button("Frame all (F)", ImVec2(-1, 0))) frame_all();
    ImGui::Separator();
    if (state_->animating()) {
      const SimFrame& f = state_->frame();
      ImGui::Text("t = %.3f s, %zu bodies, %zu moving", f.time, f.bodies, f.awake);
    }
    ImGui::Text("camera az %.0f el %.0f dist %.3g", cam_.azimuth_deg, cam_.elevation_deg, cam_.distance);
    if (!message_.empty()) {
      if (message_error_)
        ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", message_.c_str());
      else
        ImGui::TextWrapped("%s", message_.c_str());
    }
    ImGui::TextDisabled("F1: help");
    ImGui::End();
  }
  if (help_) {
    ImGui::SetNextWindowPos(ImVec2(viewport_width() * 0.5f, h * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowBgAlpha(0.85f);
    ImGui::Begin("help", &help_, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings);
    ImGui::Text("left-drag        rotate the camera");
    ImGui::Text("right/middle-drag pan");
    ImGui::Text("scroll           zoom");
    ImGui::Text("click            place the impact (target objects)");
    ImGui::Text("C                Crack at the impact");
    ImGui::Text("Space            pause / continue");
    ImGui::Text("R                reset (the whole object comes back)");
    ImGui::Text("W                wireframe");
    ImGui::Text("F                frame everything");
    ImGui::Text("F1               this help");
    ImGui::Text("Esc              quit");
    ImGui::End();
  }
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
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

void Viewer::pick_at(double x, double y) {
  if (!obj_ || obj_->kind != SceneKind::Target || state_->pieces()) return;
  if (x >= viewport_width()) return;
  Ray r = cam_.ray(x, y, viewport_width(), height_);
  auto hit = crack_session()->pick(r);
  if (!hit) {
    report("no surface under the cursor", false);
    return;
  }
  set_impact(*hit);
}

void Viewer::on_mouse_button(GLFWwindow* w, int button, int action, int) {
  auto* v = static_cast<Viewer*>(glfwGetWindowUserPointer(w));
  if (action == GLFW_PRESS && ImGui::GetIO().WantCaptureMouse) return;
  double x, y;
  glfwGetCursorPos(w, &x, &y);
  if (button == GLFW_MOUSE_BUTTON_LEFT) {
    if (action == GLFW_PRESS) {
      v->left_down_ = true;
      v->dragged_ = false;
      v->press_x_ = v->last_x_ = x;
      v->press_y_ = v->last_y_ = y;
    } else if (v->left_down_) {
      v->left_down_ = false;
      if (!v->dragged_) v->pick_at(x, y);  // a click, not a drag
    }
  } else if (button == GLFW_MOUSE_BUTTON_RIGHT || button == GLFW_MOUSE_BUTTON_MIDDLE) {
    v->pan_down_ = action == GLFW_PRESS;
    v->last_x_ = x;
    v->last_y_ = y;
  }
}

void Viewer::on_cursor(GLFWwindow* w, double x, double y) {
  auto* v = static_cast<Viewer*>(glfwGetWindowUserPointer(w));
  double dx = x - v->last_x_, dy = y - v->last_y_;
  if (v->left_down_) {
    if (std::abs(x - v->press_x_) + std::abs(y - v->press_y_) > 3) v->dragged_ = true;
    if (v->dragged_) v->cam_.rotate(dx, dy);
  } else if (v->pan_down_) {
    v->cam_.pan(dx, dy, v->height_);
  }
  v->last_x_ = x;
  v->last_y_ = y;
}

void Viewer::on_scroll(GLFWwindow* w, double, double yoff) {
  auto* v = static_cast<Viewer*>(glfwGetWindowUserPointer(w));
  if (ImGui::GetIO().WantCaptureMouse) return;
  v->cam_.zoom(yoff);
}

void Viewer::on_key(GLFWwindow* w, int key, int, int action, int) {
  auto* v = static_cast<Viewer*>(glfwGetWindowUserPointer(w));
  if (action != GLFW_PRESS) return;
  if (key == GLFW_KEY_ESCAPE) {
    glfwSetWindowShouldClose(w, GLFW_TRUE);
    return;
  }
  if (ImGui::GetIO().WantCaptureKeyboard) return;
  switch (key) {
    case GLFW_KEY_F1: v->help_ = !v->help_; break;
    case GLFW_KEY_F: v->frame_all(); break;
    case GLFW_KEY_W: v->wireframe_ = !v->wireframe_; break;
    case GLFW_KEY_SPACE: v->state_->set_paused(!v->state_->paused()); break;
    case GLFW_KEY_R: v->reset(); break;
    case GLFW_KEY_C: v->do_crack(); break;
    default: break;
  }
}

void Viewer::run() {
  headless_ = !opt_.screenshot.empty();
  parse_size();
  if (opt_.crack && opt_.impact.empty() && opt_.click.empty()) fail_usage("--crack needs --impact X,Y,Z or --click PX,PY");
  if (opt_.crack && opt_.library.empty()) fail_usage("--crack needs --library LIBRARY.json");
  if (!opt_.files.empty() && opt_.object >= int(opt_.files.size()))
    fail_usage("--object " + std::to_string(opt_.object) + ": only " + std::to_string(opt_.files.size()) + " file(s)");
  std::vector<double> cam, imp, click;
  if (!opt_.click.empty()) click = parse_number_list(opt_.click, 2, "--click");
  if (!opt_.camera.empty()) cam = parse_number_list(opt_.camera, 3, "--camera");
  if (!opt_.impact.empty()) imp = parse_number_list(opt_.impact, 3, "--impact");
  if (!cam.empty() && !(cam[2] > 0)) fail_usage("--camera: DIST must be > 0");
  if (headless_) {
    // Before the window and any simulation (FINDINGS F15): a bad picture
    // path fails at once, with or without a display.
    for (const std::string& f : opt_.files) check_not_same_file(f, opt_.screenshot);
    if (!opt_.library.empty()) check_not_same_file(opt_.library, opt_.screenshot);
    check_image_output(opt_.screenshot);
  }
  if (!opt_.save_scene.empty()) {
    const std::string ext = extension_lower(opt_.save_scene);
    if (ext != "glb" && ext != "gltf") fail_usage("--save-scene " + opt_.save_scene + ": must end in .glb or .gltf");
    for (const std::string& f : opt_.files) check_not_same_file(f, opt_.save_scene);
    if (!opt_.screenshot.empty()) check_not_same_file(opt_.screenshot, opt_.save_scene);
  }
  load_files();
  state_ = std::make_unique<ViewState>(ViewSettings{opt_.drop, opt_.anchor_rest}, library_ ? &*library_ : nullptr);
  state_->set_speed(opt_.speed);
  open_window();
  wireframe_ = opt_.wireframe;
  show_pattern_ = !opt_.hide_pattern;
  speed_ = static_cast<float>(opt_.speed);
  force_ = static_cast<float>(opt_.force);
  select(opt_.files.empty() ? -1 : opt_.object);
  if (!cam.empty()) {
    cam_.azimuth_deg = cam[0];
    cam_.elevation_deg = std::clamp(cam[1], -89.0, 89.0);
    cam_.distance = cam[2];
  }
  if (!imp.empty()) {
    if (!obj_ || obj_->kind != SceneKind::Target) fail_usage("--impact needs a target mesh to hit");
    set_impact(crack_session()->snap({imp[0], imp[1], imp[2]}));
  }
  if (!click.empty()) {
    if (!obj_ || obj_->kind != SceneKind::Target) fail_usage("--click needs a target mesh to hit");
    pick_at(click[0], click[1]);
    if (!state_->preview()) fail_input(obj_->path, "--click " + opt_.click + ": no surface under that pixel");
  }
  FrameStats static_frames, animated_frames;
  double crack_to_first_ms = -1;
  if (opt_.crack) {
    if (!opt_.bench) do_crack();
  }
  if (opt_.time > 0) state_->advance_now(opt_.time);
  const Simulation& sim = state_->physics().sim();
  if (!opt_.save_scene.empty()) {
    if (!state_->animating()) fail_usage("--save-scene needs pieces: a pieces file, or --crack");
    write_simulated_scene(opt_.save_scene, sim, state_->pieces() ? *state_->pieces() : *obj_);
    tool_.info("wrote " + opt_.save_scene);
  }
  if (state_->animating()) {
    // How far the pieces have gone apart (tests and --verbose read this).
    Bounds b = obj_->bounds();
    double far = 0.01 * length(b.hi - b.lo);
    size_t moved = 0;
    for (size_t i = 0; i < sim.size(); ++i) moved += length(sim.state(i).x - sim.body(i).centre) > far;
    tool_.info("t = " + std::to_string(sim.time()) + " s: " + std::to_string(sim.size()) + " pieces, " +
               std::to_string(moved) + " moved over 1% of the object's diagonal, " +
               std::to_string(sim.awake_count()) + " still moving");
  }

  if (headless_ || opt_.bench) {
    int n = opt_.frames > 0 ? opt_.frames : (opt_.bench ? 120 : 3);
    FrameStats physics;  // the steps of each animated frame, on the simulation's thread
    auto timed = [&](FrameStats& stats, bool animate) {
      for (int k = 0; k < n; ++k) {
        double t0 = now_s();
        // A fixed 60 Hz frame of simulation (4 steps), beside the drawing.
        if (animate) state_->advance(1.0 / 60.0);
        one_frame(true);
        glFinish();
        stats.ms.push_back((now_s() - t0) * 1000.0);
        if (!headless_) glfwSwapBuffers(win_), glfwPollEvents();
      }
    };
    // One warm-up frame (shader compilation, first uploads) that the FPS
    // counter and the timings leave out.
    one_frame(true);
    glFinish();
    last_frame_ = 0;
    fps_ = 0;
    fps_acc_ = 0;
    fps_frames_ = 0;
    if (!opt_.bench) {
      for (int k = 0; k < n; ++k) one_frame(true);
      glFinish();
    } else {
      // As a user does: the object loaded and looked at for a moment (half
      // a second of frames, not timed), its crack session warm, then the
      // click (the preview's fracture, measured here) and a look at the
      // preview (the static frames, while the pieces' bodies are made) before
      // Crack. The --impact at start-up made the session.
      if (opt_.crack) {
        for (int k = 0; k < 30; ++k) one_frame(true);
        glFinish();
        refresh_preview();
      }
      timed(static_frames, false);
      size_t gpu_vertices = 0;
      for (const auto& g : gpu_parts_) gpu_vertices += g.vertices;
      std::printf("triangles %zu gpu_vertices %zu draws %zu\n", obj_ ? obj_->triangle_count() : size_t(0), gpu_vertices,
                  gpu_parts_.size());
      std::printf("static_frame_ms mean %.3f median %.3f frames %zu\n", static_frames.mean(), static_frames.median(),
                  static_frames.ms.size());
      if (opt_.crack) {
        double t0 = now_s();
        do_crack();
        state_->physics().step_ms().clear();
        state_->advance(1.0 / 60.0);
        one_frame(true);
        glFinish();
        crack_to_first_ms = (now_s() - t0) * 1000.0;
        timed(animated_frames, true);
        physics.ms = state_->physics().step_ms();
        size_t piece_vertices = 0;
        piece_vertices = batch_.mesh.vertices;
        const SceneObject* pieces = state_->pieces();
        std::printf("pieces %zu triangles %zu gpu_vertices %zu draws 1\n", pieces ? pieces->parts.size() : size_t(0),
                    pieces ? pieces->triangle_count() : size_t(0), piece_vertices);
        std::printf("impact_to_preview_ms %.3f (fracture %.3f: made with the preview, which draws its cut; Crack shows it)\n",
                    state_->preview_ms(), preview_fracture_ms_);
        std::printf("crack_to_first_frame_ms %.3f (fracture %.3f, pieces to GPU + bodies %.3f, first frame %.3f)\n",
                    crack_to_first_ms, last_fracture_ms_, last_crack_ms_ - last_fracture_ms_,
                    crack_to_first_ms - last_crack_ms_);
        std::printf("animated_frame_ms mean %.3f median %.3f frames %zu\n", animated_frames.mean(),
                    animated_frames.median(), animated_frames.ms.size());
        std::printf("animated_over_static %.3f\n", animated_frames.median() / std::max(static_frames.median(), 1e-9));
        const Simulation& sim = state_->physics().sim();
        std::printf("physics_frame_ms mean %.3f median %.3f max %.3f (%ld Bullet steps of %.5f s per frame, %zu bodies, "
                    "on their own thread beside the drawing)\n",
                    physics.mean(), physics.median(), physics.ms.empty() ? 0.0 : *std::max_element(physics.ms.begin(), physics.ms.end()),
                    std::lround(1.0 / 60.0 / sim.params().dt), sim.params().dt, sim.size());
        // The same pieces, frozen where they are: what the animation itself
        // costs (simulation + one matrix per piece) apart from the geometry.
        FrameStats frozen;
        timed(frozen, false);
        std::printf("pieces_frozen_frame_ms mean %.3f median %.3f frames %zu\n", frozen.mean(), frozen.median(),
                    frozen.ms.size());
        std::printf("animated_over_frozen %.3f\n", animated_frames.median() / std::max(frozen.median(), 1e-9));
      }
      std::fflush(stdout);
    }
    if (headless_) {
      tool_.info("off-screen frames: " + std::to_string(fps_) + " fps");
      screenshot();
    }
    return;
  }
  for (long rendered = 0; !glfwWindowShouldClose(win_);) {
    glfwPollEvents();
    one_frame(false);
    glfwSwapBuffers(win_);
    if (opt_.frames > 0 && ++rendered >= opt_.frames) break;
  }
}

}  // namespace

void run(const Options& opt, const Tool& tool) {
  Viewer v(opt, tool);
  v.run();
}

}  // namespace crackview
