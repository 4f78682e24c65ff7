// A fence in the GL's command stream (glFenceSync), asked without waiting whether the GL has
// done everything before it: how the page learns when the browser's GPU process has drawn a frame
// (WebGL returns before it has; docs/performance.md "Progressive frames"). Move-only.
#pragma once

namespace eggshade {

class GpuFence {
 public:
  GpuFence() = default;
  GpuFence(GpuFence&& other) noexcept;
  GpuFence& operator=(GpuFence&& other) noexcept;
  GpuFence(const GpuFence&) = delete;
  GpuFence& operator=(const GpuFence&) = delete;
  ~GpuFence();
  // After everything asked of the GL so far (a fence set before is dropped).
  void set();
  bool pending() const { return sync_ != nullptr; }
  // Whether the GL has passed the fence (never waits; WebGL answers anew only between tasks).
  bool passed();
  void clear();

 private:
  void* sync_ = nullptr;  // a GLsync
};

}  // namespace eggshade
