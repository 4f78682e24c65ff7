// The process's heap policy for software OpenGL: keep freed large blocks for reuse.
#pragma once

namespace eggshade {

// Mesa's llvmpipe allocates its vertex and binning buffers for every draw and frees them after
// it. glibc serves blocks over its mmap threshold (128 KiB, growing only as far as the largest
// block freed) with fresh mmaps, so each frame pays a page fault per 4 KiB touched, and on a
// virtual machine a page fault is slow: at large N a large part of the frame. Raising the
// threshold to glibc's maximum (32 MiB) and never trimming the heap's top lets those buffers be
// reused from frame to frame. The cost: memory freed stays mapped to the process (it is reused,
// not leaked; the soak test bounds it). Call first thing in main, before any context exists.
// A no-op where the C library is not glibc.
void useReusingHeapPolicy();

}  // namespace eggshade
