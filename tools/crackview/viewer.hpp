// crackview: the window, the panel and the headless mode (docs/crackview.md).
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "crackkit/cli.hpp"
#include "crackkit/vec.hpp"

namespace crackview {

struct Options {
  std::vector<std::string> files;
  std::string library;
  std::string grow;    // strength texture: each impact's pattern grown for it (not with library)
  int grow_grid = 129;
  std::string texture, material;  // library entries to pick from ("" texture: the target's own, else any)
  std::string size = "1280x720";
  std::string screenshot;
  int frames = -1;  // -1: 3 in headless, unlimited in a window
  std::string camera;   // "AZ,EL,DIST"
  std::string impact;   // "X,Y,Z"
  std::string click;    // "PX,PY": as if clicked there (pixels from the top-left)
  double force = 1.0;
  double impact_radius = 0;  // world units: an area impact (with --grow)
  bool crack = false;
  double time = 0.0;
  bool wireframe = false;
  bool hide_pattern = false;
  bool hide_panel = false;
  bool bench = false;
  double speed = 1.0;
  double drop = 0.25;     // ground below the object, x its largest extent
  bool anchor_rest = false;  // the uncracked rest stays in place
  std::string save_scene;    // after --time: the simulated scene as glTF
  uint64_t seed = 1;
  int slab = 16;          // resolution of the generated slab (no FILE)
  int object = 0;         // which FILE is shown first
  int samples = 4;        // MSAA samples (window and screenshot)
};

// The whole program: window (or headless screenshot), until Esc / --frames.
// Throws crackkit::Error (bad input: exit 1; usage: 2; cannot write: 4).
void run(const Options& opt, const crackkit::Tool& tool);

}  // namespace crackview
