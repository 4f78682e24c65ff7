// Where the lights' markers are on screen, which one is under the pointer, how big a marker is in
// the world, and the arrow at a region's edge for a light whose marker is out of view (docs/viewer.md).
// Pure geometry over a FramePlan, in the target's pixels from the top-left.
#pragma once

#include <cstddef>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <vector>

#include "core/frame_plan.hpp"

namespace eggshade {

// A marker's radius on screen, in screen points: small enough that a light in front of the egg's
// edge hides only a few of its pixels, large enough to see and to grab.
inline constexpr double kMarkerRadiusPoints = 5;
// How far from a marker's centre a press still grabs it, in marker radii.
inline constexpr double kMarkerGrabRadii = 2;

// The world-space radius a sphere at `centre` needs to look `pixels` in radius in `region` (0
// when the centre is not in front of the eye).
double markerWorldRadius(const ViewRegion& region, const glm::dvec3& centre, double pixels);

// One light's marker as a region shows it: its centre in pixels, in front of the eye, inside
// what the region shows, and not hidden behind the egg.
struct MarkerSpot {
  int light = -1;          // the scene's index
  std::size_t region = 0;  // in plan.regions
  glm::dvec2 centre{0};    // pixels from the target's top-left
  bool operator==(const MarkerSpot& o) const {
    return light == o.light && region == o.region && centre == o.centre;
  }
};
// Every marker that shows, region by region (difference regions show none: their heat map is the
// egg's alone).
std::vector<MarkerSpot> markerSpots(const FramePlan& plan);
// The light whose marker is nearest to pixel (x, y) within `grabPixels`; −1 for none.
int markerAt(const FramePlan& plan, double x, double y, double grabPixels);

// Where a grabbed marker goes: the azimuth and elevation (degrees) of the light `distance` from
// the origin that shows at pixel (x, y) of `region`, so that the marker stays under the pointer.
// The pixel's ray meets the light's sphere on the eye's side or the far side, the one `light`
// (its position now) is on; a ray that misses the sphere gives the point of its outline nearest
// to the ray.
glm::dvec2 lightAnglesUnder(const ViewRegion& region, double x, double y, const glm::dvec3& light);

// The arrow pointing from a view's edge towards a light whose marker the view does not show.
struct EdgeArrow {
  glm::dvec2 tip{0};        // pixels, `inset` inside the visible rectangle's edge
  glm::dvec2 direction{0};  // unit, on screen (y down)
};
// For a light at `position` seen by `camera` through `viewport`, of which `visible` is what shows
// (a wipe's halves together, a side's viewport): nothing when its marker's centre lies in
// `visible` in front of the eye. In front of the eye the arrow points from `visible`'s centre to
// the marker's projection; behind it (where the perspective divide mirrors the projection) to
// the light's side of the view axis, the eye-space x and y of the light, as a viewer who turns
// that way finds it.
std::optional<EdgeArrow> edgeArrow(const ViewProjection& camera, const PixelRect& viewport,
                                   const PixelRect& visible, const glm::dvec3& position, double inset);

}  // namespace eggshade
