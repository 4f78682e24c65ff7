// One frame described as a value: what every region of a target shows, with the camera, the mesh
// resolution and the lighting inputs exactly as the renderer, the probe and the overlays read
// them. Built by planFrame from the scene, the view's options and the target's size; the app
// builds one per frame and hands it to everything that draws or explains a pixel.
#pragma once

#include <vector>

#include "core/camera.hpp"
#include "core/lighting.hpp"
#include "core/scene.hpp"
#include "core/terms.hpp"

namespace eggshade {

// What the egg's pixels show: the lit colour, or (a debug view) the shading normal as a colour,
// RGB = N·0.5+0.5 (the interpolated normal; the facet's for Flat).
enum class SurfaceView { Lit, Normals };

// A rectangle of a target in pixels, from its top-left corner (as images and windows count).
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
  bool contains(int px, int py) const { return px >= x && px < x + width && py >= y && py < y + height; }
  bool operator==(const PixelRect& o) const {
    return x == o.x && y == o.y && width == o.width && height == o.height;
  }
};

// How the view is split (not saved in scene files).
struct FrameOptions {
  int terms = kAllTerms;  // TermBits drawn
  SurfaceView surface = SurfaceView::Lit;
  int solo = -1;  // the one light drawn; −1: every enabled light
  // Wipe: one camera over the whole target, the left part drawn with `left`, the rest with `right`.
  bool wipe = false;
  Shading left = Shading::Gouraud, right = Shading::Phong;
  double wipeSplit = 0.5;  // where the right part starts, as a share of the width
};

// A part of the target: it is cleared to the background and the egg is drawn into it with its
// own shading, seen through its own camera.
struct ViewRegion {
  PixelRect scissor;      // the pixels this region owns (the regions do not overlap)
  PixelRect viewport;     // where the camera's image lies: the whole target, or the region's own
  ViewProjection camera;  // for the viewport's aspect
  Shading shading = Shading::Phong;
  SurfaceView surface = SurfaceView::Lit;
  bool operator==(const ViewRegion& o) const;
};

struct FramePlan {
  int width = 0, height = 0;  // the target, pixels
  int subdivisions = 0;       // of the egg mesh every region draws
  Colour background{0};
  LightingInputs lighting;  // the same for every region (solo and terms applied)
  std::vector<ViewRegion> regions;

  // The region owning pixel (x, y) from the top-left; nullptr outside every region.
  const ViewRegion* regionAt(int x, int y) const;
  bool operator==(const FramePlan& o) const;
  bool operator!=(const FramePlan& o) const { return !(*this == o); }
};

// The plan of a width×height target showing `scene` as `options` ask.
FramePlan planFrame(const Scene& scene, const FrameOptions& options, int width, int height);

// The column where a wipe's right part starts: at least one column on each side.
int wipeColumn(double split, int width);

// The ray through the centre of pixel (x, y) of the target, through the region's camera.
Ray regionRay(const ViewRegion& region, int x, int y);

}  // namespace eggshade
