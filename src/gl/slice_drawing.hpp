// The intensity slice drawn and sampled (core/slice.hpp): each curve's look drawn alone through
// the camera of the region the line lies in and read back (SliceImages, kept while the frame's
// plan stays), then read along a line — the one path the window, the page and `eggshade slice`
// take.
#pragma once

#include "core/image.hpp"
#include "core/slice.hpp"
#include "gl/renderer.hpp"

namespace eggshade {

// What a slice compares: its two sides and the reference.
struct SliceLooks {
  EggLook left, right, reference;
  bool operator==(const SliceLooks&) const = default;
};

// The looks a slice of `plan`'s region `index` compares: a side-by-side or wipe layout's two
// sides, the two a difference compares, else (one egg) `left` and `right`; the reference lit
// with the region's specular model.
SliceLooks sliceLooks(const FramePlan& plan, std::size_t index, const EggLook& left, const EggLook& right);

// Each look drawn alone into an offscreen target of the region's viewport size, with `samples`
// samples per pixel (the frame's), and its coverage: what every line across the region reads.
struct SliceImages {
  SliceLooks looks;
  Image left, right, reference;
  Image leftCoverage, rightCoverage, referenceCoverage;
};
SliceImages drawSliceImages(Renderer& renderer, EggMeshCache& meshes, const FramePlan& plan,
                            const ViewRegion& region, const SliceLooks& looks, int samples);

// The default line: across the region's view through the reference's brightest pixel on the egg.
SliceLine defaultSliceLine(const SliceImages& images);

// The slice along `line` (in the region's viewport, from its top-left) of `images`; the crossings
// are of the scene's mesh (plan.subdivisions), lit with the specular model of the Gouraud side
// (the left's when neither is Gouraud's).
IntensitySlice sliceOf(const SliceImages& images, const FramePlan& plan, const ViewRegion& region,
                       EggMeshCache& meshes, const SliceLine& line);

}  // namespace eggshade
