// One frame described as a value: what every region of a target shows, with the camera, the mesh
// resolution and the lighting inputs exactly as the renderer, the probe and the overlays read
// them. Built by planFrame from the scene, the view's options and the target's size; the app
// builds one per frame and hands it to everything that draws or explains a pixel.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/camera.hpp"
#include "core/lighting.hpp"
#include "core/name_table.hpp"
#include "core/pixel_rect.hpp"
#include "core/scene.hpp"
#include "core/terms.hpp"

namespace eggshade {

// What the egg's pixels show: the lit colour, or a debug view: the shading normal as a colour,
// RGB = N·0.5+0.5 (the interpolated normal; the facet's for Flat, the surface's for Analytic), or the egg's
// coverage alone (white on black: which pixels are the egg's, for the difference view's statistics).
enum class SurfaceView { Lit, Normals, Coverage };

// How a frame is laid out (docs/viewer.md, comparison; `--layout`).
enum class Layout { Single, Side, Wipe, Difference };
// What one side of a comparison shows: a shading of the scene's mesh, or the reference: Phong on
// a mesh fine enough to be the ground truth (kReferenceSubdivisions), or the user's own equation
// per fragment (the scene's UserEquation, docs/equation.md; the shipped one while there is none).
enum class SideShading { Gouraud, Phong, Flat, Analytic, Reference, Custom };
inline constexpr int kReferenceSubdivisions = 1024;

// Names: `key` on the command line and in files, `name` for labels, `label` for the panel.
struct LayoutName {
  Layout layout;
  const char* key;
  const char* label;
};
inline constexpr LayoutName kLayoutNames[] = {
    {Layout::Single, "single", "single view"},
    {Layout::Side, "side", "side by side (C)"},
    {Layout::Wipe, "wipe", "wipe (a divider)"},
    {Layout::Difference, "diff", "difference (D)"},
};
// A side draws with `shading`: the scene's shadings under their own names (kShadingNames), and
// the reference, Phong on its own mesh.
struct SideShadingName {
  SideShading side;
  Shading shading;
  const char* key;
  const char* name;
  const char* label;
};
constexpr SideShadingName shadingSide(SideShading side, Shading shading) {
  const ShadingName& row = rowOf(kShadingNames, shading, &ShadingName::shading);
  return {side, shading, row.key, row.name, row.label};
}
inline constexpr SideShadingName kSideShadingNames[] = {
    shadingSide(SideShading::Gouraud, Shading::Gouraud),
    shadingSide(SideShading::Phong, Shading::Phong),
    shadingSide(SideShading::Flat, Shading::Flat),
    shadingSide(SideShading::Analytic, Shading::Analytic),
    {SideShading::Reference, Shading::Phong, "reference", "Reference", "reference (Phong, N = 1024)"},
    {SideShading::Custom, Shading::Phong, "custom", "Your equation", "custom (your equation, per fragment)"},
};
const char* toString(Layout);
const char* toString(SideShading);
const char* displayName(SideShading);
bool parseLayout(const std::string&, Layout&);
bool parseSideShading(const std::string&, SideShading&);
SideShading sideOf(Shading);

// One side of a comparison (`--left`, `--right`, docs/command-line.md): a shading, optionally
// with its own specular model, written "phong/blinn"; without one the side uses the scene's.
struct ComparisonSide {
  SideShading shading = SideShading::Phong;
  std::optional<SpecularModel> specular;
  ComparisonSide(SideShading s = SideShading::Phong, std::optional<SpecularModel> m = std::nullopt)
      : shading(s), specular(m) {}
  bool operator==(const ComparisonSide&) const = default;
};
// "gouraud", "phong/blinn".
std::string toString(const ComparisonSide&);
// A shading key, or a shading key, '/' and a specular model's key; false for anything else.
bool parseComparisonSide(const std::string&, ComparisonSide&);
// Every side a user can write, for help texts and completion: the shadings, each with and
// without a specular model.
std::vector<std::string> comparisonSideKeys();

// The gain of the difference view: |left − right| in 8-bit steps times this, 1 to 32.
inline constexpr int kMinDiffGain = 1, kMaxDiffGain = 32, kDefaultDiffGain = 4;

// The comparison's view options: which terms are drawn, the layout, its two sides and the
// difference view's gain (docs/viewer.md "The comparison"; --terms, --layout, --left, --right, --diff-gain on
// the command line, the page's query parameters of the same names). The one struct that the
// command line parses them into, the viewer's view options and a page link hold, and the frame
// plan reads. Not saved in scene files.
struct ComparisonOptions {
  int terms = kAllTerms;  // TermBits drawn
  Layout layout = Layout::Single;
  ComparisonSide left = SideShading::Gouraud, right = SideShading::Phong;  // Side, Wipe, Difference
  int diffGain = kDefaultDiffGain;
  bool operator==(const ComparisonOptions&) const = default;
};

// What the view asks for beyond the scene (not saved in scene files).
struct FrameOptions {
  ComparisonOptions comparison;
  SurfaceView surface = SurfaceView::Lit;
  int solo = -1;           // the one light drawn; −1: every enabled light
  double wipeSplit = 0.5;  // where the wipe's right part starts, a share of the scene area's width
  // Where the egg is framed: the part of the target no panel covers. Empty: the whole target.
  PixelRect sceneArea;
  // The scene's own equation is not drawn (the shipped one is, everywhere): the viewer's guard
  // against an equation whose frames take too long (docs/equation.md "The watchdog").
  bool equationSuspended = false;
};

// What one egg image is made of.
struct EggLook {
  Shading shading = Shading::Phong;
  int subdivisions = 0;
  bool reference = false;  // the ground truth: its image is drawn once per change and kept
  // The specular model it is lit with: the scene's, or its comparison side's own.
  SpecularModel specular = SpecularModel::Blinn;
  // Lit with the scene's own equation (the plan's `equation`) instead of the shipped one.
  bool ownEquation = false;
  bool operator==(const EggLook&) const = default;
};

// A part of the target: cleared, then the egg drawn into it with its own look through its own
// camera, or (a difference region) the heat map of two looks' difference.
struct ViewRegion {
  PixelRect scissor;      // the pixels this region owns (the regions do not overlap)
  PixelRect viewport;     // where the camera's image lies (the egg shows only inside it)
  ViewProjection camera;  // for the viewport's aspect
  EggLook look;
  SurfaceView surface = SurfaceView::Lit;
  bool difference = false;  // the heat map of |look − compared| with `gain`
  EggLook compared;
  int gain = kDefaultDiffGain;
  // The egg can show at (x, y): inside both the scissor and the viewport.
  bool shows(int x, int y) const { return scissor.contains(x, y) && viewport.contains(x, y); }
  bool operator==(const ViewRegion&) const = default;
};

struct FramePlan {
  int width = 0, height = 0;  // the target, pixels
  int subdivisions = 0;       // the scene's mesh (the regions' looks say which each draws)
  Colour background{0};
  LightingInputs lighting;  // the same for every region (solo and terms applied)
  std::vector<ViewRegion> regions;
  Layout layout = Layout::Single;
  // The scene's own equation, when a region's look is lit with it (empty otherwise).
  UserEquation equation;

  // The region owning pixel (x, y) from the top-left; nullptr outside every region. Every
  // question of which region lies under the pointer is answered here, from the plan drawn.
  const ViewRegion* regionAt(int x, int y) const;
  bool operator==(const FramePlan&) const = default;
};

// The plan of a width×height target showing `scene` as `options` ask.
FramePlan planFrame(const Scene& scene, const FrameOptions& options, int width, int height);

// Whether the egg, seen by `camera`, fits across half of `area`'s width in a viewport of its full
// height (the side-by-side layout), or across its whole width in one of half its height (the
// halves one above the other, which the layout takes for a tall, narrow area).
bool sideBySideFits(const Camera& camera, const PixelRect& area);
bool stackedFits(const Camera& camera, const PixelRect& area);

// The look of a comparison side at the scene's subdivisions, lit with the side's specular model or
// else the scene's; `custom` with the scene's own equation when it has one.
EggLook lookOf(const ComparisonSide& side, const Scene& scene);

// The column where a wipe's right part starts in `area`: at least one column on each side.
int wipeColumn(double split, const PixelRect& area);

// The pixels of the target a sphere can cover seen through `region` (a box a little larger than
// its outline), clipped to what the region shows; empty when none of it shows.
PixelRect sphereBox(const ViewRegion& region, const glm::dvec3& centre, double radius);
// The same for the egg: the box of its bounding capsule (eggBoundingCapsule(margin)), the union
// of its two end spheres' boxes (a capsule is their convex hull, and so is its outline on screen).
PixelRect eggBox(const ViewRegion& region, double margin);

// The ray through the centre of pixel (x, y) of the target, through the region's camera.
Ray regionRay(const ViewRegion& region, int x, int y);

}  // namespace eggshade
