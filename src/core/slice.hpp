// The intensity slice (docs/viewer.md "Teaching tools", `eggshade slice` in docs/command-line.md):
// the shaded values along a line across one view, for the comparison's two sides and the
// reference, and where the line crosses the mesh's edges, with the vertex colours Gouraud
// interpolates there. Plain numbers: the window's and the page's Slice plot and the command's
// JSON and PNG all read one IntensitySlice.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/egg.hpp"
#include "core/frame_plan.hpp"
#include "core/image.hpp"
#include "core/lighting.hpp"

namespace eggshade {

// A line in a view's pixels from its top-left; (x, y) is the centre of pixel (x, y), as the
// probe's --x and --y are.
struct SliceLine {
  glm::dvec2 from{0}, to{0};
  bool operator==(const SliceLine&) const = default;
};

// One sample along the line: every pixel column (or row, for a steep line) it passes. Its value
// is interpolated between the centres of the pixels around it (bilinearly: on a line from one
// pixel centre to another, between the two centres of its column or row), so that a colour the
// rasteriser interpolated linearly stays linear along the line, whatever its slope.
struct SliceSample {
  double t = 0;         // 0 at `from`, 1 at `to`
  glm::dvec2 at{0};     // on the line
  glm::ivec2 pixel{0};  // the pixel `at` lies in (the nearest centre)
};
using Rgb8 = std::array<std::uint8_t, 3>;

// An edge of the mesh the line crosses, as it shows in the view.
struct SliceCrossing {
  double t = 0;             // along the line
  glm::dvec2 at{0};         // where, pixel coordinates
  bool silhouette = false;  // only one side of the edge shows the egg: the line enters or leaves it
  std::array<std::uint32_t, 2> vertices{};  // the edge's ends, indices into the mesh's vertices
  // What the Gouraud program wrote at each end: lit there, clamped, then the output transfer
  // (0–1), and what it draws at the crossing: the two interpolated perspective-correctly.
  std::array<Colour, 2> vertexColours{};
  double along = 0;  // where on the edge: 0 at vertices[0], 1 at vertices[1]
  Colour colour{0};
};

struct SliceCurve {
  EggLook look;                    // what was drawn
  std::vector<glm::dvec3> values;  // one per sample, RGB in 8-bit steps (0–255, not rounded)
  std::vector<bool> onEgg;         // per sample: the egg covers every pixel its value is read from
};

struct IntensitySlice {
  SliceLine line;
  int width = 0, height = 0;  // of the view the line lies in
  std::vector<SliceSample> samples;
  SliceCurve left, right, reference;
  int subdivisions = 0;                  // of the mesh the crossings are edges of (the scene's)
  std::vector<SliceCrossing> crossings;  // in order along the line
};

// The samples of `line`: max(|Δx|, |Δy|) + 1 of them, evenly spaced, ends included.
std::vector<SliceSample> sliceSamples(const SliceLine& line);
// `image`'s RGB at each sample, interpolated (above); a pixel outside the image reads black.
std::vector<glm::dvec3> sampleImage(const Image& image, const std::vector<SliceSample>& samples);
// Whether every pixel each sample reads is wholly the egg's in a coverage image
// (SurfaceView::Coverage, white on black: red 255; a multisampled outline pixel the egg covers in
// part is less, and its colour is mixed with the background's).
std::vector<bool> sampleCoverage(const Image& coverage, const std::vector<SliceSample>& samples);

// The edges of `mesh` the line crosses where they show in `region` (the line in the target's
// pixels), in order along it: the boundaries between the front-facing triangles the line passes
// over, each lit with `lighting` as the Gouraud program lights a vertex.
std::vector<SliceCrossing> sliceCrossings(const ViewRegion& region, const EggMesh& mesh,
                                          const LightingInputs& lighting, const SliceLine& line);

// A plan drawing only `look` through the camera of the plan's `region`, into a target of the
// region's viewport size: how each curve of a slice is drawn, whatever the layout around it.
// A line in the region's viewport (from its top-left) is in this plan's pixels.
FramePlan regionAlone(const FramePlan& plan, const ViewRegion& region, const EggLook& look,
                      SurfaceView surface = SurfaceView::Lit);

// The default line: the row through `y`, across the whole width.
SliceLine horizontalSlice(int width, int y);
// The row of the brightest pixel of `image` the egg covers wholly in `coverage` (by luminance;
// where a highlight saturates, the middle of the rows that reach the maximum); the middle row when
// the egg covers none.
int brightestRow(const Image& image, const Image& coverage);
// Rec. 709 luma of RGB in 8-bit steps.
double luminance(const glm::dvec3& steps);

// What a plot of the slice shows of each value (`--channel`, the Slice window's choice).
enum class SliceChannel { Luminance, Red, Green, Blue };
struct SliceChannelName {
  SliceChannel channel;
  const char* key;
};
inline constexpr SliceChannelName kSliceChannelNames[] = {
    {SliceChannel::Luminance, "luminance"},
    {SliceChannel::Red, "red"},
    {SliceChannel::Green, "green"},
    {SliceChannel::Blue, "blue"},
};
// A value in 8-bit steps (a sample's), and a 0–1 colour's (a crossing's) in 8-bit steps.
double channelValueOfSteps(const glm::dvec3& steps, SliceChannel);
double channelValue(const Colour&, SliceChannel);

// The plots' colours, the same in the window, the page and the PNG: the left side, the right
// side, the reference, the edges' marks (RGB, 0–255).
inline constexpr Rgb8 kSliceLeftColour{255, 150, 40}, kSliceRightColour{70, 170, 255},
    kSliceReferenceColour{235, 235, 235}, kSliceEdgeColour{120, 120, 120};

// The plot of `slice` as an image (`eggshade slice --output`, docs/command-line.md): the value of
// `channel` against the position along the line, 0–255 bottom to top, grid lines every 64 steps;
// the reference, the left and the right curves (gaps where the egg does not cover the sample);
// a vertical mark where the line crosses an edge (darker: the silhouette), with a dot at the
// colour Gouraud draws there (not at the silhouette); a legend of the three colours in the
// top-left corner. The window's plot follows the same rules (app/panel/panel_slice.cpp).
Image plotSlice(const IntensitySlice& slice, SliceChannel channel, int width, int height);
// The size `eggshade slice --output` draws it at.
inline constexpr int kSlicePlotWidth = 800, kSlicePlotHeight = 400;

}  // namespace eggshade
