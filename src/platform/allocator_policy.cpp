// The process's heap policy for software OpenGL (see allocator_policy.hpp for why).
#include "platform/allocator_policy.hpp"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace eggshade {

void useReusingHeapPolicy() {
#if defined(__GLIBC__)
  // glibc's ceiling for M_MMAP_THRESHOLD on 64-bit systems (DEFAULT_MMAP_THRESHOLD_MAX).
  constexpr int kLargestHeapBlock = 32 * 1024 * 1024;
  mallopt(M_MMAP_THRESHOLD, kLargestHeapBlock);
  // Setting M_MMAP_THRESHOLD already stops glibc's dynamic adjustment; a trim threshold this
  // large keeps the heap's free top for the next frame instead of returning it to the kernel.
  mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
#endif
}

}  // namespace eggshade
