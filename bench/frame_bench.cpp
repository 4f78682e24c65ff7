// The two baselines of the frame benchmark, timed exactly as `eggshade bench` times its frames
// (each frame up to glFinish, median and p95 of K) and printed in the same JSON shape:
//   eggshade_frame_bench --mode legacy|floor [--subdivisions N] [--frames K] [--width W]
//                        [--height H] [--samples S] [--output FRAME.png]
// legacy: the report's fixed-function glLight + glBegin/glEnd pipeline; floor: eggshade's own mesh
// buffers drawn with a constant-colour shader, the least any lighting model can cost here.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/camera.hpp"
#include "core/egg.hpp"
#include "core/image.hpp"
#include "core/scene.hpp"
#include "gl/lighting_uniforms.hpp"
#include "gl/mesh_buffers.hpp"
#include "gl/offscreen_target.hpp"
#include "gl/pass_state.hpp"
#include "gl/program.hpp"
#include "gl/renderer.hpp"
#include "legacy_pipeline.hpp"
#include "platform/allocator_policy.hpp"
#include "platform/egl_context.hpp"

namespace {

using namespace eggshade;

struct Options {
  std::string mode;
  int subdivisions = 64, frames = 200, width = 1280, height = 800, samples = 4;
  std::optional<std::string> output;
};

[[noreturn]] void usage(const std::string& why) {
  std::cerr << "eggshade_frame_bench: error: " << why
            << "\nusage: eggshade_frame_bench --mode legacy|floor [--subdivisions N] [--frames K] "
               "[--width W] [--height H] [--samples S] [--output FRAME.png]\n";
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int k = 1; k < argc; ++k) {
    const std::string flag = argv[k];
    if (k + 1 >= argc) usage(flag + " needs a value");
    const std::string value = argv[++k];
    auto integer = [&](int low, int high) {
      char* end = nullptr;
      const long v = std::strtol(value.c_str(), &end, 10);
      if (*end || v < low || v > high) usage(flag + ": " + std::to_string(low) + "-" + std::to_string(high));
      return static_cast<int>(v);
    };
    if (flag == "--mode")
      o.mode = value;
    else if (flag == "--subdivisions")
      o.subdivisions = integer(kMinSubdivisions, kMaxSubdivisions);
    else if (flag == "--frames")
      o.frames = integer(1, 100000);
    else if (flag == "--width")
      o.width = integer(1, 16384);
    else if (flag == "--height")
      o.height = integer(1, 16384);
    else if (flag == "--samples")
      o.samples = integer(1, 16);
    else if (flag == "--output")
      o.output = value;
    else
      usage("unknown option " + flag);
  }
  if (o.mode != "legacy" && o.mode != "floor") usage("--mode must be legacy or floor");
  if (!isValidSubdivisions(o.subdivisions)) usage("--subdivisions must be even");
  return o;
}

// Times `frame` (which must include its own glFinish) K times, as runBench does.
std::vector<double> timeFrames(int frames, const std::function<void()>& frame) {
  std::vector<double> ms;
  ms.reserve(static_cast<std::size_t>(frames));
  for (int k = 0; k < frames; ++k) {
    const auto start = std::chrono::steady_clock::now();
    frame();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  return ms;
}

void print(const Options& o, std::size_t triangles, std::vector<double> ms, const std::string& renderer) {
  std::sort(ms.begin(), ms.end());
  auto quantile = [&](double q) {
    return ms[std::min(ms.size() - 1, static_cast<std::size_t>(q * (ms.size() - 1) + 0.5))];
  };
  nlohmann::ordered_json out;
  out["frames"] = o.frames;
  out["width"] = o.width;
  out["height"] = o.height;
  out["subdivisions"] = o.subdivisions;
  out["shading"] = o.mode;
  out["triangles"] = triangles;
  out["ms_median"] = quantile(0.5);
  out["ms_p95"] = quantile(0.95);
  out["renderer"] = renderer;
  std::cout << out.dump() << "\n";
}

int runLegacy(const Options& o, Scene scene) {
  bench::LegacyPipeline legacy(o.width, o.height, o.samples);
  legacy.setSubdivisions(o.subdivisions);  // the grid is computed once, outside the frames
  const std::vector<double> ms = timeFrames(o.frames, [&] {
    legacy.drawFrame(scene);
    legacy.finish();
  });
  if (o.output) writePng(*o.output, legacy.read());
  print(o, legacy.triangleCount(), ms, legacy.renderer());
  return 0;
}

int runFloor(const Options& o, const Scene& scene) {
  HeadlessContext context(HeadlessOptions{false, false});
  if (!loadGlFunctions(&HeadlessContext::getProcAddress)) throw std::runtime_error("no GL 3.3 core context");
  // GL objects in a scope of their own: gone before the context is.
  {
    OffscreenTarget target(o.width, o.height, o.samples);
    MeshBuffers buffers;
    const EggMesh mesh = buildEggMesh(o.subdivisions);
    buffers.upload(mesh);  // once, as the renderer does: no per-frame uploads
    Program floor(ShaderLibrary(EGGSHADE_BENCH_SHADER_DIR), "floor.vert", "floor.frag", "floor program");
    const GLint viewProjectionAt = floor.location("u_viewProjection");
    floor.checkEveryUniformIsSet();
    const ViewProjection vp = viewProjection(scene.camera, o.width, o.height);
    const FrameTarget t = target.target();
    const PixelRect whole{0, 0, t.width, t.height};
    // The renderer's per-frame work (its pass state, the clear, the chunked draw), with the
    // constant-colour program in place of the lighting ones (and no lighting uniforms).
    const std::vector<double> ms = timeFrames(o.frames, [&] {
      applyPass(t, whole, whole, PassState{});
      clearPass(scene.background);
      floor.use();
      setUniform(viewProjectionAt, glm::mat4(vp.projection * vp.view));
      buffers.draw(trianglesPerFlush());  // split as the renderer splits its draws
      Renderer::finish();
    });
    if (o.output) writePng(*o.output, target.read());
    if (glGetError() != GL_NO_ERROR) throw std::runtime_error("GL error in the floor benchmark");
    print(o, mesh.triangleCount(), ms, glRendererString());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // The same heap policy as eggshade's main, so that both baselines run in the process
  // conditions eggshade itself runs in.
  eggshade::useReusingHeapPolicy();
  const Options o = parse(argc, argv);
  Scene scene = defaultScene();
  scene.subdivisions = o.subdivisions;
  try {
    return o.mode == "legacy" ? runLegacy(o, scene) : runFloor(o, scene);
  } catch (const std::exception& e) {
    std::cerr << "eggshade_frame_bench: error: " << e.what() << "\n";
    return 1;
  }
}
