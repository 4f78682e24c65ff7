// The intensity slice drawn and sampled (core/slice.hpp): each curve's look drawn alone through
// the camera of the region the line lies in, read back, and read along the line — the one path
// the window, the page and `eggshade slice` take.
#pragma once

#include "core/slice.hpp"
#include "gl/renderer.hpp"

namespace eggshade {

// What a slice compares: its two sides and the reference.
struct SliceLooks {
  EggLook left, right, reference;
};

// The slice along `line` (in `region`'s viewport, from its top-left) of `plan`'s `region`: each
// look drawn into an offscreen target of the viewport's size with `samples` samples per pixel
// (the frame's), and its coverage; the crossings are of the scene's mesh (plan.subdivisions),
// lit with the specular model of the Gouraud side (the left's when neither is Gouraud's).
IntensitySlice drawSlice(Renderer& renderer, EggMeshCache& meshes, const FramePlan& plan,
                         const ViewRegion& region, const SliceLooks& looks, const SliceLine& line,
                         int samples);

}  // namespace eggshade
