// crackview's panel (Dear ImGui) and its mouse and keys (viewer_window.hpp).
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
    if (grower_ && obj_) {
      // An area impact (grown as a crushed zone), as a share of the object's size.
      const double size = max_extent(obj_->bounds());
      float share = size > 0 ? static_cast<float>(state_->impact_radius() / size) : 0.0f;
      if (ImGui::SliderFloat("impact radius", &share, 0.0f, 0.1f, "%.3f of the size")) {
        state_->set_impact_radius(share * size);
        refresh_preview();
      }
    }
    bool can_crack = obj_ && obj_->kind == SceneKind::Target && (!pieces || state_->held());
    if (state_->held()) ImGui::TextWrapped("cracked, held together: a harder hit breaks it");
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

void Viewer::pick_at(double x, double y) {
  if (!obj_ || obj_->kind != SceneKind::Target || (state_->pieces() && !state_->held())) return;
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

}  // namespace crackview::detail
