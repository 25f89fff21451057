// Breaks a mesh through libcrackkit's public API alone, as a game would at run
// time: break_mesh LIBRARY.json MESH OUT.glb. The impact is the top of the
// mesh's box, snapped to its surface. Exit 0 when every piece is closed by
// position (fracture's own check) and the pieces' volumes sum to the mesh's.
#include <crackkit/crackkit.hpp>

#include <cmath>
#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: break_mesh LIBRARY.json MESH OUT.glb\n");
    return 2;
  }
  try {
    const crackkit::Library lib = crackkit::read_library(argv[1]);
    const crackkit::Mesh target = crackkit::read_mesh(argv[2]);
    const crackkit::TargetQueries q(target);
    const crackkit::Bounds& b = q.bounds();
    const crackkit::Vec3 above{0.5 * (b.lo.x + b.hi.x) + 0.013 * (b.hi.x - b.lo.x), b.hi.y,
                               0.5 * (b.lo.z + b.hi.z) + 0.021 * (b.hi.z - b.lo.z)};
    const crackkit::SurfaceHit hit = crackkit::snap_to_surface(q, above);
    crackkit::PatternCache patterns;
    crackkit::FractureOptions opt;
    const crackkit::ResolvedImpact impact =
        crackkit::resolve_impact(q, hit, &lib, "", patterns, true, std::nullopt, opt);
    const crackkit::FractureTarget prepared(target);
    const crackkit::FractureResult r = crackkit::fracture(prepared, *impact.pattern->prepared, impact.placement, opt);
    double sum = 0;
    size_t open = 0;
    for (const crackkit::Piece& p : r.pieces) sum += p.volume, open += !p.closed;
    crackkit::write_meshes(argv[3], crackkit::pieces_to_named_meshes(r));
    const double v = crackkit::signed_volume(target);
    std::printf("crackkit %s: %zu pieces (entry %zu), %zu open, volume %.9g of %.9g\n", crackkit::kVersion,
                r.pieces.size(), *impact.entry, open, sum, v);
    return r.pieces.size() > 1 && open == 0 && std::abs(sum - v) <= 1e-9 * std::abs(v) ? 0 : 1;
  } catch (const crackkit::Error& e) {
    std::fprintf(stderr, "break_mesh: %s: %s\n", e.file().c_str(), e.what());
    return 1;
  }
}
