// crackview: look at any crackkit file, click an impact, crack it, watch the
// pieces fly (report §3.6, §4.4-4.5). Thin main: options here, the program in
// viewer.cpp, the logic in src/view (crackkit_view).
#include "crackkit/cli.hpp"
#include "viewer.hpp"

int main(int argc, char** argv) {
  crackkit::Tool tool("crackview",
                      "Real-time viewer: meshes, crack patterns, pieces and stage files; click an impact, "
                      "crack in-process, animate the pieces. --screenshot renders headless (under xvfb-run -a).");
  crackview::Options o;
  auto& app = tool.app();
  app.add_option("FILE", o.files,
                 "Files to open: target mesh (obj/off/ply/stl/gltf/glb), PATTERN.json, pieces (glb/gltf/obj "
                 "or PIECES.json), grow/layers/pslg/cells JSON. None: a generated slab");
  app.add_option("--library", o.library, "Crack library (library.json) used by Crack and the pattern preview");
  app.add_option("--grow", o.grow,
                 "Strength texture: grow each impact's pattern for it in process (the point, the force, the "
                 "--material: default glass) instead of a library's");
  app.add_option("--grow-grid", o.grow_grid, "--grow: nodes per side of the growth grid")
      ->check(CLI::Range(3, 1025))
      ->capture_default_str();
  app.add_option("--texture", o.texture,
                 "Library entries of this texture (default: the target material's texture, else any), as fracture");
  app.add_option("--material", o.material, "Library entries of this material (default: any), as fracture");
  app.add_option("--size", o.size, "Window / screenshot size WxH")->capture_default_str();
  app.add_option("--screenshot", o.screenshot, "Render off-screen, write this PNG and exit");
  app.add_option("--frames", o.frames, "Frames to render before exiting (headless default 3; with --bench 120)")
      ->check(CLI::Range(1, 1000000));
  app.add_option("--camera", o.camera, "Camera AZ,EL,DIST (degrees, degrees, world units); default frames the object");
  app.add_option("--impact", o.impact, "Impact point X,Y,Z (snapped to the surface); shows the pattern there");
  app.add_option("--click", o.click,
                 "Place the impact as a mouse click at pixel PX,PY would (from the top-left; the ray pick)")
      ->excludes("--impact");
  app.add_option("--force", o.force, "Impact force (fracture: 1 = sized to the target)")
      ->check(CLI::Range(0.01, 100.0))
      ->capture_default_str();
  app.add_option("--impact-radius", o.impact_radius,
                 "With --grow: an area impact of this radius (world units), grown as a crushed zone (the panel's "
                 "impact radius)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_flag("--crack", o.crack, "Fracture at --impact before the first frame (needs --library or --grow)");
  app.add_option("--time", o.time, "Advance the simulation by T seconds (fixed 1/240 s steps) before rendering")
      ->check(CLI::Range(0.0, 600.0))
      ->capture_default_str();
  app.add_flag("--wireframe", o.wireframe, "Draw triangle edges over the shading");
  app.add_flag("--hide-pattern", o.hide_pattern, "Do not draw the crack pattern preview at the impact");
  app.add_flag("--hide-panel", o.hide_panel, "No side panel (the FPS counter stays)");
  app.add_flag("--bench", o.bench,
               "Print frame timings on stdout: static frames, then (with --crack) the Crack-to-first-frame "
               "time and animated frames, and their ratio");
  app.add_option("--speed", o.speed, "Animation speed factor")->check(CLI::Range(0.0, 10.0))->capture_default_str();
  app.add_option("--drop", o.drop,
                 "Ground plane below the object's lowest point, as a fraction of its largest extent (0: on the ground)")
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
  app.add_flag("--anchor-rest", o.anchor_rest,
               "Keep the uncracked rest of the target in place (a wall held by its building); else it falls "
               "unless the ground holds it");
  app.add_option("--save-scene", o.save_scene,
                 "After --time: write the simulated scene (one node per body at its pose, scene extras.ground_y) "
                 "to this .glb or .gltf");
  app.add_option("--seed", o.seed, "Seed for the pattern spin")->capture_default_str();
  app.add_option("--slab", o.slab, "Resolution N of the generated slab shown without FILE (4 N^2 + 8 N triangles)")
      ->check(CLI::Range(1, 4096))
      ->capture_default_str();
  app.add_option("--samples", o.samples, "Multisample anti-aliasing samples (0 = off; llvmpipe pays per sample)")
      ->check(CLI::IsMember({0, 2, 4, 8}))
      ->capture_default_str();
  app.add_option("--object", o.object, "Index of the FILE shown first (0-based)")->check(CLI::Range(0, 1000))
      ->capture_default_str();
  return tool.run(argc, argv, [&] { crackview::run(o, tool); });
}
