// Headless commands: a context, the renderer and an offscreen target, in that order of lifetime.
#include "app/commands/commands.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "app/cli/probe_json.hpp"
#include "app/cli/slice_json.hpp"
#include "app/commands/headless_session.hpp"
#include "app/state/errors.hpp"
#include "core/atomic_file.hpp"
#include "core/file_input.hpp"
#include "core/frame_plan.hpp"
#include "core/image.hpp"
#include "core/json_text.hpp"
#include "core/obj_export.hpp"
#include "core/probe.hpp"
#include "core/scene_json.hpp"
#include "core/standard_output.hpp"
#include "core/terminal_text.hpp"
#include "gl/offscreen_target.hpp"
#include "gl/renderer.hpp"
#include "gl/slice_drawing.hpp"

namespace eggshade {

// An output never replaces one of the command's inputs (docs/robustness.md): the same
// file by device and inode, as `cp` decides it, however the two are spelt (./, .., links).
void refuseOutputOverInput(const std::string& output, const CommonOptions& options) {
  if (options.scenePath && isSameFile(output, *options.scenePath))
    throw std::runtime_error(
        terminalSafe(output, kQuotedPathBytes) + ": is the scene file that --scene reads (" +
        terminalSafe(*options.scenePath, kQuotedPathBytes) + "); an output never replaces an input");
  if (!options.shaderDirectory) return;
  // The files --shaders reads (those a snapshot takes), not every file that happens to be in DIR.
  for (const std::string& name : ShaderLibrary(*options.shaderDirectory).snapshot().files()) {
    const std::string input = *options.shaderDirectory + "/" + name;
    if (isSameFile(output, input))
      throw std::runtime_error(terminalSafe(output, kQuotedPathBytes) + ": is the shader file " +
                               terminalSafe(input, kQuotedPathBytes) +
                               " that --shaders reads; an output never replaces an input");
  }
}

int runRender(const Invocation& inv) {
  if (inv.animation) return runRenderAnimation(inv);
  return guarded([&] {
    refuseOutputOverInput(inv.output, inv.common);
    const Scene scene = loadScene(inv.common);
    HeadlessSession session(inv.common);
    session.compileEquation(scene);
    session.draw(session.plan(scene));
    const Image image = session.target().read();
    session.checkGl("render");
    writePng(inv.output, image);
    return 0;
  });
}

int runBench(const Invocation& inv) {
  return guarded([&] {
    const Scene scene = loadScene(inv.common);
    HeadlessSession session(inv.common);
    session.compileEquation(scene);  // a scene file's equation: its errors at its lines
    const FramePlan plan = session.plan(scene);
    // One untimed frame first: the mesh is made and uploaded (not a frame's cost), and llvmpipe
    // compiles each program's code at its first draw, a one-off cost that would otherwise show
    // as the p95.
    session.draw(plan);
    Renderer::finish();
    std::vector<double> ms;
    ms.reserve(static_cast<std::size_t>(inv.frames));
    for (int k = 0; k < inv.frames; ++k) {
      const auto start = std::chrono::steady_clock::now();
      session.draw(plan);
      Renderer::finish();  // a frame's time includes its completion, not only its submission
      ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    session.checkGl("bench");
    std::vector<double> sorted = ms;
    std::sort(sorted.begin(), sorted.end());
    auto quantile = [&](double q) {
      return sorted[std::min(sorted.size() - 1, static_cast<std::size_t>(q * (sorted.size() - 1) + 0.5))];
    };
    nlohmann::ordered_json out;
    out["frames"] = inv.frames;
    out["width"] = inv.common.width;
    out["height"] = inv.common.height;
    out["subdivisions"] = scene.subdivisions;
    out["shading"] = toString(scene.shading);
    out["triangles"] = session.meshes().get(plan.subdivisions).triangleCount();
    out["ms_median"] = quantile(0.5);
    out["ms_p95"] = quantile(0.95);
    out["renderer"] = glRendererString();
    writeStandardOutput(jsonText(out) + "\n");  // a failed write is an error (exit 1)
    return 0;
  });
}

int runProbe(const Invocation& inv) {
  return guarded([&] {
    const Scene scene = loadScene(inv.common);
    HeadlessSession session(inv.common);
    session.compileEquation(scene);  // a scene file's equation: its errors at its lines
    const FramePlan plan = session.plan(scene);
    session.draw(plan);
    const Image image = session.target().read();
    session.checkGl("probe");
    const std::uint8_t* px = image.pixel(inv.probeX, inv.probeY);
    const auto probe = probePixel(plan, session.meshes(), inv.probeX, inv.probeY);
    const auto lobe = probe ? probeLobe(*probe, session.meshes(), plan.lighting) : std::nullopt;
    writeStandardOutput(probeJson(plan, inv.probeX, inv.probeY, probe, {px[0], px[1], px[2]}, lobe) + "\n");
    return 0;
  });
}

int runSlice(const Invocation& inv) {
  return guarded([&] {
    if (!inv.output.empty()) refuseOutputOverInput(inv.output, inv.common);
    const Scene scene = loadScene(inv.common);
    HeadlessSession session(inv.common);
    session.compileEquation(scene);  // a scene file's equation: its errors at its lines
    // The line lies in the image `render` makes with the same options (docs/command-line.md):
    // the egg's view it starts in is sliced, each look drawn alone through that view's camera.
    const FramePlan plan = session.plan(scene);
    std::size_t index = 0;
    if (inv.sliceFrom) {
      const ViewRegion* r = plan.regionAt(inv.sliceFrom->x, inv.sliceFrom->y);
      const auto inView = [&](const PixelPoint& p) { return r && r->viewport.contains(p.x, p.y); };
      if (!inView(*inv.sliceFrom) || !inView(*inv.sliceTo)) {
        const std::string view = r ? std::to_string(r->viewport.x) + "-" +
                                         std::to_string(r->viewport.x + r->viewport.width - 1) + ", y " +
                                         std::to_string(r->viewport.y) + "-" +
                                         std::to_string(r->viewport.y + r->viewport.height - 1)
                                   : std::string("none");
        reportError("--from " + std::to_string(inv.sliceFrom->x) + "," + std::to_string(inv.sliceFrom->y) +
                    " --to " + std::to_string(inv.sliceTo->x) + "," + std::to_string(inv.sliceTo->y) +
                    ": the line must lie in one egg's view of the " + toString(plan.layout) +
                    " layout (the one it starts in: x " + view + ") (see eggshade slice --help)");
        return 2;
      }
      index = static_cast<std::size_t>(r - plan.regions.data());
    }
    const ViewRegion& region = plan.regions[index];
    // One egg: --left beside --right (side by side, the wipe, the difference: the layout's own).
    const SliceLooks looks = sliceLooks(plan, index, lookOf(inv.common.comparison.left, scene),
                                        lookOf(inv.common.comparison.right, scene));
    const SliceImages images =
        drawSliceImages(session.renderer(), session.meshes(), plan, region, looks, session.samples());
    const glm::dvec2 origin(region.viewport.x, region.viewport.y);
    const SliceLine line = inv.sliceFrom ? SliceLine{glm::dvec2(inv.sliceFrom->x, inv.sliceFrom->y) - origin,
                                                     glm::dvec2(inv.sliceTo->x, inv.sliceTo->y) - origin}
                                         : defaultSliceLine(images);
    const IntensitySlice slice = sliceOf(images, plan, region, session.meshes(), line);
    session.checkGl("slice");
    SliceChannel channel = SliceChannel::Luminance;
    for (const SliceChannelName& n : kSliceChannelNames)
      if (inv.sliceChannel == n.key) channel = n.channel;
    if (!inv.output.empty())
      writePng(inv.output, plotSlice(slice, channel, kSlicePlotWidth, kSlicePlotHeight));
    writeStandardOutput(sliceJson(slice, {toString(plan.layout), index, region.viewport},
                                  toString(inv.common.comparison.left),
                                  toString(inv.common.comparison.right)) +
                        "\n");
    return 0;
  });
}

int runMesh(const Invocation& inv) {
  return guarded([&] {
    writeFileAtomically(inv.output, meshToObj(buildEggMesh(inv.meshSubdivisions)));
    return 0;
  });
}

int runPrintScene() {
  return guarded([] {
    writeStandardOutput(sceneToJson(defaultScene()));
    return 0;
  });
}

}  // namespace eggshade
