// glFenceSync and glClientWaitSync with no timeout.
#include "gl/gpu_fence.hpp"

#include <utility>

#include "gl/gl.hpp"

namespace eggshade {

GpuFence::GpuFence(GpuFence&& other) noexcept : sync_(std::exchange(other.sync_, nullptr)) {}
GpuFence& GpuFence::operator=(GpuFence&& other) noexcept {
  if (this != &other) {
    clear();
    sync_ = std::exchange(other.sync_, nullptr);
  }
  return *this;
}
GpuFence::~GpuFence() { clear(); }

void GpuFence::set() {
  clear();
  sync_ = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
}

bool GpuFence::passed() {
  if (!sync_) return false;
  const GLenum status = glClientWaitSync(static_cast<GLsync>(sync_), 0, 0);
  return status == GL_ALREADY_SIGNALED || status == GL_CONDITION_SATISFIED;
}

void GpuFence::clear() {
  if (sync_) glDeleteSync(static_cast<GLsync>(sync_));
  sync_ = nullptr;
}

}  // namespace eggshade
