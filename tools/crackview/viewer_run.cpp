// crackview's run: the checks, the window or the headless frames and the
// screenshot, and --bench's timings (viewer_window.hpp, docs/crackview.md).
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

namespace crackview {
namespace detail {

void Viewer::run() {
  headless_ = !opt_.screenshot.empty();
  parse_size();
  if (opt_.crack && opt_.impact.empty() && opt_.click.empty()) fail_usage("--crack needs --impact X,Y,Z or --click PX,PY");
  if (opt_.crack && opt_.library.empty() && opt_.grow.empty()) fail_usage("--crack needs --library LIBRARY.json or --grow TEXTURE");
  if (!opt_.library.empty() && !opt_.grow.empty()) fail_usage("give one of --library and --grow");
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
  state_ = std::make_unique<ViewState>(ViewSettings{opt_.drop, opt_.anchor_rest}, library_ ? &*library_ : nullptr,
                                       grower_ ? &*grower_ : nullptr);
  GrowPatternOptions grow;
  grow.grid = opt_.grow_grid;
  grow.material = opt_.material.empty() ? "glass" : opt_.material;
  state_->set_grow_options(grow);
  state_->set_speed(opt_.speed);
  open_window();
  wireframe_ = opt_.wireframe;
  show_pattern_ = !opt_.hide_pattern;
  speed_ = static_cast<float>(opt_.speed);
  force_ = static_cast<float>(opt_.force);
  state_->set_impact_radius(opt_.impact_radius);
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

}  // namespace detail

void run(const Options& opt, const crackkit::Tool& tool) {
  detail::Viewer v(opt, tool);
  v.run();
}

}  // namespace crackview
