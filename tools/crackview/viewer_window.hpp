// crackview's window (private to tools/crackview): the Viewer, split by
// concern over viewer.cpp (set-up, the scene, a frame), viewer_panel.cpp
// (the panel and the mouse and keys) and viewer_run.cpp (the run: window or
// headless, and --bench). What it does between a click and the pieces at
// rest is crackkit::view::ViewState (src/view), where tests reach it.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "crackkit/cli.hpp"
#include "crackkit/view_scene.hpp"
#include "crackkit/view_state.hpp"
#include "renderer.hpp"
#include "viewer.hpp"

struct GLFWwindow;

namespace crackview::detail {

using namespace crackkit;
using namespace crackkit::view;


constexpr float kPanelWidth = 300.0f;

double now_s();  // seconds, steady clock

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
  std::optional<PatternGrower> grower_;  // --grow: each impact's pattern grown for it
  std::string library_error_;
  std::unique_ptr<ViewState> state_;  // made once the library is read
  GpuMesh gpu_preview_, gpu_preview_lines_, gpu_marker_;
  GpuMesh gpu_held_lines_;  // the cracks of a Crack that held (ViewState::held_cracks)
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

}  // namespace crackview::detail
