// The simulation stepped on a thread of its own, beside the drawing, as game
// engines run their physics: each frame draws the poses the previous frame's
// steps reached while the steps for the next frame run on another core. A
// frame then costs the longer of drawing and stepping, not their sum, and the
// frame right after Crack shows the pieces at once (at t = 0, where they
// broke), their motion starting with the next. The steps themselves are the
// Simulation's fixed steps, in the same order: a run is the same run, only
// drawn one frame later. The thread runs at a lower priority than the
// drawing (nice +10): where the cores also draw (a software renderer) the
// steps fill the gaps the drawing leaves.
#pragma once
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "crackkit/view_math.hpp"
#include "crackkit/view_sim.hpp"

namespace crackkit::view {

// What a frame draws of the simulation.
struct SimFrame {
  double time = 0;
  size_t bodies = 0, awake = 0;
  std::vector<Mat4> models;  // Simulation::model of each body
};

class SimulationThread {
 public:
  SimulationThread();
  ~SimulationThread();  // waits for the steps in flight
  SimulationThread(const SimulationThread&) = delete;
  SimulationThread& operator=(const SimulationThread&) = delete;

  // The simulation, once the steps in flight are done; the caller's to read
  // or change until the next step_to(). The next frame() takes its poses.
  Simulation& sim();
  // Takes the frame to draw (the poses reached so far), then starts the
  // whole fixed steps up to `seconds` of simulated time on the thread and
  // returns at once.
  const SimFrame& step_to(double seconds);
  // The frame to draw: the last one step_to() took, or the simulation's
  // poses now when sim() was handed out since.
  const SimFrame& frame();
  // Wall-clock milliseconds of the steps each step_to() started, once done
  // (crackview --bench reads and clears them).
  std::vector<double>& step_ms() {
    wait();
    return step_ms_;
  }

 private:
  void wait();
  void take_frame();
  void loop();
  Simulation sim_;
  SimFrame frame_;
  bool frame_stale_ = true;
  std::vector<double> step_ms_;
  std::mutex m_;
  std::condition_variable cv_;
  double target_ = 0;
  bool busy_ = false, quit_ = false;
  std::thread worker_;  // last: started once the rest exists
};

}  // namespace crackkit::view
