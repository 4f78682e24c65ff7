// What the Slice window and the line over the egg show: plain data the loop's slice tracker
// fills (app/loop/slice_tracker.hpp) and the panel draws (app/panel/panel_slice.cpp).
#pragma once

#include <cstddef>
#include <vector>

#include "core/pixel_rect.hpp"
#include "core/slice.hpp"

namespace eggshade {

struct SliceDisplay {
  bool ready = false;    // `slice` holds a slice of the frame shown (or one a moment old while dragging)
  IntensitySlice slice;  // its line in `view`, from its top-left
  PixelRect view;        // the viewport of the region sliced (framebuffer pixels): `slice`'s pixels are its
  std::vector<PixelRect> viewports;  // every egg's viewport (framebuffer pixels): the line shows on each
  bool drawnLine = false;            // the user's line (else the default: through the probe or the highlight)
  std::size_t generation = 0;        // counts the slices computed: the panel's picture changes with it
};

}  // namespace eggshade
