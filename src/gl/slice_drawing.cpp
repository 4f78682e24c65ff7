// Each look of a slice drawn alone into one offscreen target, then its coverage, read back; a
// line across them sampled.
#include "gl/slice_drawing.hpp"

#include "gl/offscreen_target.hpp"

namespace eggshade {

SliceLooks sliceLooks(const FramePlan& plan, std::size_t index, const EggLook& left, const EggLook& right) {
  const ViewRegion& region = plan.regions.at(index);
  SliceLooks looks{left, right, {Shading::Phong, kReferenceSubdivisions, true, region.look.specular}};
  if (plan.regions.size() == 2) looks.left = plan.regions[0].look, looks.right = plan.regions[1].look;
  if (region.difference) looks.left = region.look, looks.right = region.compared;
  return looks;
}

SliceImages drawSliceImages(Renderer& renderer, EggMeshCache& meshes, const FramePlan& plan,
                            const ViewRegion& region, const SliceLooks& looks, int samples) {
  SliceImages images;
  images.looks = looks;
  OffscreenTarget target(region.viewport.width, region.viewport.height, samples);
  const auto draw = [&](const EggLook& look, Image& lit, Image& coverage) {
    renderer.draw(regionAlone(plan, region, look), meshes, target.target());
    lit = target.read();
    // The coverage of the reference drawn from its mesh, not as a kept image: the renderer keeps
    // one image per region, which would then be the coverage instead of the lit reference.
    EggLook covered = look;
    covered.reference = false;
    renderer.draw(regionAlone(plan, region, covered, SurfaceView::Coverage), meshes, target.target());
    coverage = target.read();
  };
  draw(looks.left, images.left, images.leftCoverage);
  draw(looks.right, images.right, images.rightCoverage);
  draw(looks.reference, images.reference, images.referenceCoverage);
  return images;
}

SliceLine defaultSliceLine(const SliceImages& images) {
  return horizontalSlice(images.reference.width, brightestRow(images.reference, images.referenceCoverage));
}

IntensitySlice sliceOf(const SliceImages& images, const FramePlan& plan, const ViewRegion& region,
                       EggMeshCache& meshes, const SliceLine& line) {
  IntensitySlice slice;
  slice.line = line;
  slice.width = region.viewport.width;
  slice.height = region.viewport.height;
  slice.samples = sliceSamples(line);
  const auto curve = [&](const EggLook& look, const Image& lit, const Image& coverage) {
    return SliceCurve{look, sampleImage(lit, slice.samples), sampleCoverage(coverage, slice.samples)};
  };
  const SliceLooks& looks = images.looks;
  slice.left = curve(looks.left, images.left, images.leftCoverage);
  slice.right = curve(looks.right, images.right, images.rightCoverage);
  slice.reference = curve(looks.reference, images.reference, images.referenceCoverage);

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
