// What crackview does between a click and the pieces at rest, with no window
// (so tests drive it as a user would): the object shown, the impact and its
// preview (the fracture there, made at once; its pieces and their bodies made
// on another thread while the preview is looked at), Crack (the pieces take
// the object's place and start moving), Pause, speed and Reset, and the
// simulation's clock. The window, the GPU and the panel are tools/crackview's.
//
//   show(target) --place_impact--> previewed --crack--> cracked (moving)
//        ^  ^                                             |
//        |  +------------------- reset -------------------+
//   show(pieces file): moving at once; reset puts them back at t = 0.
#pragma once
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "crackkit/fracture.hpp"
#include "crackkit/pattern.hpp"
#include "crackkit/view_scene.hpp"
#include "crackkit/view_sim_thread.hpp"

namespace crackkit::view {

struct ViewSettings {
  double drop = 0.25;        // the ground under the object (ground_height)
  bool anchor_rest = false;  // the uncracked rest stays where it is
};

class ViewState {
 public:
  // `library` and `grower` (either may be null; both: no Crack) must outlive
  // the state. With a grower each impact's pattern is grown for it (at the
  // hit's (u, v), the force and the material of place_impact's options),
  // else it is the library's entry.
  ViewState(ViewSettings settings, const Library* library, const PatternGrower* grower = nullptr);
  ~ViewState();
  ViewState(const ViewState&) = delete;
  ViewState& operator=(const ViewState&) = delete;

  // Shows `obj` (null: nothing; it must outlive its showing): forgets the
  // impact, the preview and the pieces. A pieces object starts moving.
  void show(const SceneObject* obj);
  const SceneObject* object() const { return obj_; }
  // The crack session of the target shown (made on first use); null when
  // the object is not a target.
  CrackSession* session();
  bool has_session() const { return session_ != nullptr; }

  // Places the impact: the pattern there (grown, or the library's) and the
  // fracture it makes (the preview), then its pieces and bodies on another
  // thread. With neither library nor grower the impact is kept with no
  // pattern. Throws Error (the preview is then gone) for what fracture refuses.
  const CrackSession::Preview& place_impact(const SurfaceHit& hit, const FractureOptions& fo);
  // How the grower grows (grid, layers, material; the force and the seed
  // are place_impact's).
  void set_grow_options(const GrowPatternOptions& grow) { grow_ = grow; }
  const std::optional<CrackSession::Preview>& preview() const { return preview_; }
  double preview_ms() const { return preview_ms_; }  // the last place_impact, wall clock

  // Crack at the preview: its fracture (made again only when the preview
  // had none) becomes the pieces, which start moving from t = 0. Throws
  // Error. Needs a preview with a pattern (can_crack()).
  struct Cracked {
    size_t pieces = 0;
    bool held = false;       // under the breaking force: the pieces bonded, at rest (held())
    double fracture_ms = 0;  // 0 when the preview's fracture was used
    std::vector<std::string> warnings;
  };
  bool can_crack() const;
  Cracked crack(const FractureOptions& fo);
  const SceneObject* pieces() const { return pieces_.get(); }

  // Cracks that hold (crackkit/hold.hpp): a Crack under the pattern
  // material's breaking force leaves the pieces bonded and at rest in the
  // object's place, the cracks drawn on it (held_cracks: the preview's lines
  // of every such Crack). The object can be hit again (place_impact, crack):
  // the pieces are fractured again (fracture_again) and, at or over the
  // breaking force, every bond breaks and they move. Reset forgets them.
  bool held() const { return held_.has_value(); }
  const std::vector<SceneLine>& held_cracks() const { return held_lines_; }
  // An area impact of this radius (world units; 0: a point), grown as a
  // crushed zone: with a grower only (the library's patterns are grown for
  // point impacts).
  void set_impact_radius(double r) { impact_radius_ = r; }
  double impact_radius() const { return impact_radius_; }

  // The whole object back (after Crack), or a pieces file back at t = 0.
  void reset();
  bool paused() const { return paused_; }
  void set_paused(bool p) { paused_ = p; }
  double speed() const { return speed_; }
  void set_speed(double s) { speed_ = s; }
  bool animating() const { return animating_; }
  // A frame's worth of wall clock: the simulation's target moves on by
  // `real_dt` x speed (at most 0.1 s, so a stall is not a burst of
  // simulation; nothing when paused) and its steps start beside the
  // drawing, which shows frame().
  void advance(double real_dt);
  // Simulated seconds straight away (--time), on this thread.
  void advance_now(double seconds);
  const SimFrame& frame() { return physics_.frame(); }
  SimulationThread& physics() { return physics_; }

  // How the object's parts go into the simulation (`impact`: where the hit
  // was; `material`: the pattern's crack material, for its physical one).
  SimSetup sim_setup(std::optional<Vec3> impact, const std::string& material) const;

 private:
  struct Ready;
  void forget_held();
  ViewSettings settings_;
  const Library* library_;
  const PatternGrower* grower_;
  GrowPatternOptions grow_;
  const SceneObject* obj_ = nullptr;
  std::unique_ptr<CrackSession> session_;
  std::optional<CrackSession::Preview> preview_;
  double preview_ms_ = -1;
  std::future<std::unique_ptr<Ready>> ready_;  // the preview's pieces and bodies
  std::unique_ptr<SceneObject> pieces_;
  SimulationThread physics_;
  bool animating_ = false, paused_ = false;
  bool preview_holds_ = false;           // the preview's hit is under the breaking force
  std::optional<FractureResult> held_;   // the pieces a held Crack left
  std::vector<SceneLine> held_lines_;
  int held_hits_ = 0;
  double impact_radius_ = 0;
  double speed_ = 1, target_ = 0;
};

}  // namespace crackkit::view
