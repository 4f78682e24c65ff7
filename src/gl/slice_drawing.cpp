// Each look of a slice drawn alone into one offscreen target, then its coverage, read back and
// sampled along the line.
#include "gl/slice_drawing.hpp"

#include "gl/offscreen_target.hpp"

namespace eggshade {

IntensitySlice drawSlice(Renderer& renderer, EggMeshCache& meshes, const FramePlan& plan,
                         const ViewRegion& region, const SliceLooks& looks, const SliceLine& line,
                         int samples) {
  IntensitySlice slice;
  slice.line = line;
  slice.width = region.viewport.width;
  slice.height = region.viewport.height;
  slice.samples = sliceSamples(line);
  OffscreenTarget target(slice.width, slice.height, samples);
  auto curve = [&](const EggLook& look) {
    SliceCurve c;
    c.look = look;
    renderer.draw(regionAlone(plan, region, look), meshes, target.target());
    c.values = sampleImage(target.read(), slice.samples);
    renderer.draw(regionAlone(plan, region, look, SurfaceView::Coverage), meshes, target.target());
    c.onEgg = sampleCoverage(target.read(), slice.samples);
    return c;
  };
  slice.left = curve(looks.left);
  slice.right = curve(looks.right);
  slice.reference = curve(looks.reference);

  const EggLook& lit = looks.right.shading == Shading::Gouraud && looks.left.shading != Shading::Gouraud
                           ? looks.right
                           : looks.left;
  LightingInputs lighting = plan.lighting;
  lighting.specularModel = lit.specular;
  slice.subdivisions = plan.subdivisions;
  const FramePlan alone = regionAlone(plan, region, lit);
  slice.crossings = sliceCrossings(alone.regions.front(), meshes.get(plan.subdivisions), lighting, line);
  return slice;
}

}  // namespace eggshade
