// The simulation beside the drawing (view_sim_thread.hpp).
#include "crackkit/view_sim_thread.hpp"

#include <chrono>
#include <sys/resource.h>
#include <unistd.h>

namespace crackkit::view {

SimulationThread::SimulationThread() : worker_([this] { loop(); }) {}

SimulationThread::~SimulationThread() {
  {
    std::lock_guard<std::mutex> lock(m_);
    quit_ = true;
  }
  cv_.notify_all();
  worker_.join();
}

void SimulationThread::wait() {
  std::unique_lock<std::mutex> lock(m_);
  cv_.wait(lock, [this] { return !busy_; });
}

Simulation& SimulationThread::sim() {
  wait();
  frame_stale_ = true;
  return sim_;
}

void SimulationThread::take_frame() {
  frame_.time = sim_.time();
  frame_.bodies = sim_.size();
  frame_.awake = sim_.awake_count();
  frame_.models.resize(sim_.size());
  for (size_t i = 0; i < sim_.size(); ++i) frame_.models[i] = sim_.model(i);
  frame_stale_ = false;
}

const SimFrame& SimulationThread::frame() {
  if (frame_stale_) {
    wait();
    take_frame();
  }
  return frame_;
}

const SimFrame& SimulationThread::step_to(double seconds) {
  wait();
  take_frame();
  const double dt = sim_.params().dt;
  if (sim_.size() > 0 && sim_.time() + dt <= seconds + 1e-12) {
    {
      std::lock_guard<std::mutex> lock(m_);
      target_ = seconds;
      busy_ = true;
    }
    cv_.notify_all();
  }
  return frame_;
}

void SimulationThread::loop() {
  // Below the drawing (Linux: a thread's own nice value): on a machine whose
  // cores also draw (Mesa's llvmpipe), the steps take what the drawing leaves
  // rather than slowing every frame; a frame waits for them only when they
  // are still running once it is drawn. (Raising one's own nice value needs
  // no privilege; a failure leaves the thread as it was.)
  setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), 10);
  std::unique_lock<std::mutex> lock(m_);
  for (;;) {
    cv_.wait(lock, [this] { return busy_ || quit_; });
    if (quit_) return;
    const double target = target_;
    lock.unlock();
    // The simulation is this thread's while busy_: no one else touches it.
    const auto t0 = std::chrono::steady_clock::now();
    const double dt = sim_.params().dt;
    while (sim_.time() + dt <= target + 1e-12) sim_.step();
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    lock.lock();
    step_ms_.push_back(ms);
    busy_ = false;
    cv_.notify_all();
  }
}

}  // namespace crackkit::view
