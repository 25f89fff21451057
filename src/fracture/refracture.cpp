// A further impact on already broken pieces (fracture_again): each piece the
// placed pattern reaches is fractured again, the others kept, the interfaces
// found again between all of them.
#include "fracture_detail.hpp"

#include <algorithm>

#include "crackkit/geometry.hpp"

namespace crackkit {

using namespace fracture_detail;

FractureResult fracture_again(const FractureResult& previous, const Pattern& pattern, const Placement& pl,
                              const FractureOptions& opt, int impact_index) {
  Bounds pb;
  for (const PatternVolume& pv : pattern.volumes)
    for (const Vec3& p : pv.mesh.positions) {
      Vec3 w = pl.to_world(p);
      for (int k = 0; k < 3; ++k) pb.lo[k] = std::min(pb.lo[k], w[k]), pb.hi[k] = std::max(pb.hi[k], w[k]);
    }
  FractureResult r;
  r.closed_target = previous.closed_target;
  std::vector<Work> ws;
  bool any = false;
  for (const Piece& p : previous.pieces) {
    FractureResult sub;
    bool cut = false;
    // A part kept whole (not an oriented 2-manifold) stays whole.
    if (p.closed && overlap(bounds_of(p.mesh.positions), pb)) {
      sub = fracture(p.mesh, pattern, pl, opt);
      cut = !sub.pattern_missed;
    }
    if (!cut) {
      Work w;
      w.piece = p;
      w.geo = weld(p.mesh);
      for (int m : p.mesh.tri_material)
        w.cap.push_back(m >= 0 && static_cast<size_t>(m) < p.mesh.materials.size() &&
                        p.mesh.materials[m].name == opt.interior_material);
      ws.push_back(std::move(w));
      continue;
    }
    any = true;
    for (Piece& q : sub.pieces) {
      q.impact = impact_index;
      q.velocity = q.velocity + p.velocity;
      Work w;
      w.piece = std::move(q);
      w.geo = weld(w.piece.mesh);
      for (int m : w.piece.mesh.tri_material)
        w.cap.push_back(m >= 0 && static_cast<size_t>(m) < w.piece.mesh.materials.size() &&
                        w.piece.mesh.materials[m].name == opt.interior_material);
      ws.push_back(std::move(w));
    }
    for (const std::string& s : sub.warnings) r.warnings.push_back(s);
    r.stats.volumes_hit += sub.stats.volumes_hit;
  }
  if (!any) {
    r = previous;
    r.warnings.push_back("impact " + std::to_string(impact_index + 1) + ": the pattern misses every piece");
    return r;
  }
  CapMatch cm = match_caps(ws);
  for (size_t i = 0; i < ws.size(); ++i) {
    ws[i].piece.id = static_cast<int>(i);
    r.stats.output_triangles += ws[i].piece.mesh.triangles.size();
    r.pieces.push_back(std::move(ws[i].piece));
  }
  for (const auto& [pr, a] : cm.area) r.adjacency.push_back({pr.first, pr.second, a});
  return r;
}

}  // namespace crackkit
