// crackview's state between a click and the pieces at rest (view_state.hpp).
#include "crackkit/view_state.hpp"

#include <algorithm>
#include <chrono>

#include "crackkit/error.hpp"
#include "crackkit/hold.hpp"
#include "crackkit/physical_material.hpp"

namespace crackkit::view {
namespace {
double now_ms() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

// The previewed fracture's pieces and bodies, made on another core while the
// preview is shown, so that Crack only swaps them in.
struct ViewState::Ready {
  SceneObject pieces;
  Simulation sim;  // its bodies, Bullet's world built
};

ViewState::ViewState(ViewSettings settings, const Library* library, const PatternGrower* grower)
    : settings_(settings), library_(library), grower_(grower) {}

ViewState::~ViewState() = default;  // (the preview's job is waited for)

void ViewState::show(const SceneObject* obj) {
  ready_ = {};  // (waits for a job still running)
  session_.reset();
  preview_.reset();
  pieces_.reset();
  forget_held();
  animating_ = false;
  physics_.sim().clear();
  target_ = 0;
  obj_ = obj;
  if (obj_ && obj_->kind == SceneKind::Pieces) {
    fill_simulation(physics_.sim(), *obj_, sim_setup(std::nullopt, ""));
    animating_ = true;
  }
}

CrackSession* ViewState::session() {
  if (!session_ && obj_ && obj_->kind == SceneKind::Target) session_ = std::make_unique<CrackSession>(*obj_);
  return session_.get();
}

const CrackSession::Preview& ViewState::place_impact(const SurfaceHit& hit, const FractureOptions& fo) {
  ready_ = {};  // (waits for a job still running: it read the old preview)
  preview_.reset();
  CrackSession* s = session();
  if (!s) throw Error(Exit::BadInput, obj_ ? obj_->path : "", "an impact needs a target mesh to hit");
  if (!library_ && !grower_) {
    preview_ = CrackSession::Preview{};
    preview_->hit = hit;
    return *preview_;
  }
  const double t0 = now_ms();
  if (grower_) {
    GrowPatternOptions g = grow_;
    g.force = fo.force;
    g.seed = fo.seed;
    // An area impact: its radius over the pattern's width, as placed.
    if (impact_radius_ > 0) g.impact_radius = impact_radius_ / pattern_width(obj_->bounds(), fo.force);
    preview_ = s->preview(*grower_, hit, g, fo);
  } else {
    preview_ = s->preview(*library_, hit, fo);
  }
  // Under the material's breaking force the Crack holds (crackkit/hold.hpp);
  // on pieces a held Crack left, the hit fractures them again and, at or
  // over it, breaks every bond.
  preview_holds_ = hit_holds(fo.force, physical_material(preview_->material).break_force);
  if (preview_->result && (held_ || preview_holds_)) {
    FractureResult r = held_ ? fracture_again(*held_, *preview_->pattern, preview_->placement, fo, held_hits_)
                             : *preview_->result;
    if (preview_holds_) hold_pieces(r);
    else release_pieces(r, preview_->placement);
    preview_->result = std::make_shared<const FractureResult>(std::move(r));
  }
  preview_ms_ = now_ms() - t0;
  if (preview_->result) {
    auto result = preview_->result;
    const SimSetup setup = sim_setup(preview_->hit.point, preview_->material);
    const std::string name = obj_->name + " (cracked)";
    ready_ = std::async(std::launch::async, [result, setup, name] {
      auto r = std::make_unique<Ready>();
      r->pieces = pieces_object(*result, name);
      fill_simulation(r->sim, r->pieces, setup);
      r->sim.prepare();
      return r;
    });
  }
  return *preview_;
}

bool ViewState::can_crack() const { return obj_ && (!pieces_ || held_) && preview_ && preview_->pattern; }

void ViewState::forget_held() {
  held_.reset();
  held_lines_.clear();
  held_hits_ = 0;
}

ViewState::Cracked ViewState::crack(const FractureOptions& fo) {
  if (!can_crack()) throw Error(Exit::BadInput, obj_ ? obj_->path : "", "place the impact on a target first");
  Cracked out;
  // The preview fractured already, with these options (a force change
  // places the impact again): Crack shows that result.
  const SimSetup setup = sim_setup(preview_->hit.point, preview_->material);
  if (preview_->result && ready_.valid()) {
    std::unique_ptr<Ready> ready = ready_.get();
    out.warnings = preview_->result->warnings;
    out.pieces = preview_->result->pieces.size();
    pieces_ = std::make_unique<SceneObject>(std::move(ready->pieces));
    physics_.sim() = std::move(ready->sim);
  } else {
    const FractureResult r = preview_->result ? *preview_->result : session_->crack(*preview_, fo);
    out.warnings = r.warnings;
    out.pieces = r.pieces.size();
    out.fracture_ms = preview_->result ? 0.0 : r.stats.seconds_total * 1000.0;
    pieces_ = std::make_unique<SceneObject>(pieces_object(r, obj_->name + " (cracked)"));
    fill_simulation(physics_.sim(), *pieces_, setup);
  }
  target_ = 0;
  paused_ = false;
  if (preview_holds_) {
    // Bonded and at rest: the pieces stay where the object was, its cracks
    // drawn on it, until a Crack at or over the breaking force.
    held_ = *preview_->result;
    held_lines_.insert(held_lines_.end(), preview_->cut_lines.begin(), preview_->cut_lines.end());
    ++held_hits_;
    animating_ = false;
  } else {
    forget_held();
    animating_ = true;
  }
  out.held = preview_holds_;
  return out;
}

void ViewState::reset() {
  forget_held();
  if (pieces_) {
    pieces_.reset();
    physics_.sim().clear();
    animating_ = false;
    // The preview stays: Crack again breaks the object the same way.
  } else if (obj_ && obj_->kind == SceneKind::Pieces) {
    physics_.sim().reset();
  }
  target_ = 0;
  paused_ = false;
}

void ViewState::advance(double real_dt) {
  if (!animating_) return;
  // Paused, the frame is still taken: it shows where the steps stopped.
  if (!paused_) target_ += std::min(real_dt, 0.1) * speed_;
  physics_.step_to(target_);
}

void ViewState::advance_now(double seconds) {
  if (!animating_) return;
  Simulation& sim = physics_.sim();
  sim.advance(seconds);
  target_ = sim.time();
}

SimSetup ViewState::sim_setup(std::optional<Vec3> impact, const std::string& material) const {
  SimSetup s;
  s.ground_y = obj_ ? ground_height(obj_->bounds(), settings_.drop) : 0.0;
  s.anchor_rest = settings_.anchor_rest;
  s.impact = impact;
  s.material = physical_material(material);
  return s;
}

}  // namespace crackkit::view
