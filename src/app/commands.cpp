// Headless commands: a context, the renderer and an offscreen target, in that order of lifetime.
#include "app/commands.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/file_input.hpp"
#include "core/image.hpp"
#include "core/obj_export.hpp"
#include "core/probe.hpp"
#include "core/scene_json.hpp"
#include "core/standard_output.hpp"
#include "core/terminal_text.hpp"
#include "gl/debug.hpp"
#include "gl/offscreen_target.hpp"
#include "gl/renderer.hpp"
#include "platform/egl_context.hpp"

namespace eggshade {
namespace {

constexpr int kDefaultSamples = 4;

// EGGSHADE_GL_DEBUG=1 asks for a debug context whose messages go to stderr (the tests run the
// CLI this way). A GL error fails the command in every run (glGetError at the end of each).
bool glDebugRequested() {
  const char* value = std::getenv("EGGSHADE_GL_DEBUG");
  return value && *value && std::string(value) != "0";
}

Scene loadScene(const CommonOptions& options) {
  Scene scene = options.scenePath ? loadSceneFile(*options.scenePath) : defaultScene();
  applyOverrides(options, scene);
  return scene;
}

// Everything a headless command needs; members are destroyed in reverse order, so every GL
// object goes before the context.
class HeadlessSession {
 public:
  explicit HeadlessSession(const CommonOptions& options)
      : context_(HeadlessOptions{glDebugRequested(), false}) {
    if (!loadGlFunctions(&HeadlessContext::getProcAddress))
      throw std::runtime_error("the headless EGL context does not provide OpenGL 3.3 core");
    messenger_.emplace(glDebugRequested());
    const FramebufferLimits limits = queryFramebufferLimits();
    const int samples = options.samples.value_or(std::min(kDefaultSamples, std::max(limits.maxSamples, 1)));
    renderer_.emplace(options.shaderDirectory ? ShaderLibrary(*options.shaderDirectory) : ShaderLibrary());
    renderer_->setTermMask(options.termMask);
    target_.emplace(options.width, options.height, samples);
  }

  Renderer& renderer() { return *renderer_; }
  OffscreenTarget& target() { return *target_; }
  // Throws when GL reported an error (glGetError, or KHR_debug where the driver has it), debug
  // context or not: a command whose GL calls failed must not report success (README,
  // "Robustness rules").
  void checkGl(const char* where) {
    messenger_->checkErrors(where);
    const std::vector<std::string> errors = messenger_->takeErrors();
    if (!errors.empty()) throw std::runtime_error("GL error: " + errors.front());
  }

 private:
  HeadlessContext context_;
  std::optional<GlDebugMessenger> messenger_;
  std::optional<Renderer> renderer_;
  std::optional<OffscreenTarget> target_;
};

// Runs `body`, turning the user-facing failures into one error line and exit 1.
template <typename F>
int guarded(F body) {
  try {
    return body();
  } catch (const std::exception& e) {
    reportError(e.what());
    return 1;
  }
}

}  // namespace

// An output never replaces one of the command's inputs (README, "Robustness rules"): the same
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

void reportError(const std::string& text) {
  // Multi-line texts (a GLSL compiler log) keep their first line on the error line. Every piece
  // of user text in a message was escaped where it was quoted; the lines are guarded once more
  // as a whole (an idempotent pass), so nothing raw reaches the terminal whatever its source.
  const std::size_t newline = text.find('\n');
  std::cerr << "eggshade: error: "
            << terminalSafe(std::string_view(text).substr(0, newline), kMessageLineBytes) << "\n";
  for (std::size_t start = newline; start != std::string::npos;) {
    const std::size_t end = text.find('\n', start + 1);
    std::cerr << terminalSafe(std::string_view(text).substr(start + 1, end - start - 1), kMessageLineBytes)
              << "\n";
    start = end;
  }
}

int runRender(const Invocation& inv) {
  return guarded([&] {
    refuseOutputOverInput(inv.output, inv.common);
    const Scene scene = loadScene(inv.common);
    HeadlessSession session(inv.common);
    session.renderer().render(scene, session.target().target());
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
    session.renderer().prepareMesh(scene.subdivisions);  // mesh generation is not a frame's cost
    // One untimed frame first: llvmpipe compiles each program's code at its first draw, a
    // one-off cost (tens of milliseconds) that would otherwise show as the p95.
    session.renderer().render(scene, session.target().target());
    glFinish();
    std::vector<double> ms;
    ms.reserve(static_cast<std::size_t>(inv.frames));
    for (int k = 0; k < inv.frames; ++k) {
      const auto start = std::chrono::steady_clock::now();
      session.renderer().render(scene, session.target().target());
      glFinish();  // a frame's time includes its completion, not only its submission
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
    out["triangles"] = session.renderer().triangleCount();
    out["ms_median"] = quantile(0.5);
    out["ms_p95"] = quantile(0.95);
    out["renderer"] = glRendererString();
    writeStandardOutput(out.dump() + "\n");  // a failed write is an error (exit 1)
    return 0;
  });
}

namespace {
nlohmann::ordered_json toJson(const glm::dvec3& v) { return {v.x, v.y, v.z}; }
}  // namespace

int runProbe(const Invocation& inv) {
  return guarded([&] {
    const Scene scene = loadScene(inv.common);
    HeadlessSession session(inv.common);
    session.renderer().render(scene, session.target().target());
    const Image image = session.target().read();
    session.checkGl("probe");
    const std::uint8_t* px = image.pixel(inv.probeX, inv.probeY);
    const auto probe = probePixel(scene, session.renderer().mesh(), inv.common.width, inv.common.height,
                                  inv.probeX, inv.probeY, inv.common.termMask);
    writeStandardOutput(probeJson(scene, probe, {px[0], px[1], px[2]}, inv.common.termMask) + "\n");
    return 0;
  });
}

std::string probeJson(const Scene& scene, const std::optional<ProbeResult>& probe,
                      const std::array<int, 3>& px, int termMask) {
  const nlohmann::ordered_json pixel = {px[0], px[1], px[2]};
  nlohmann::ordered_json out;
  out["hit"] = probe.has_value();
  // Beyond the contract's keys, on hits and misses alike: how the pixel was drawn.
  out["shading"] = toString(scene.shading);
  out["terms"] = termMask == kAllTerms      ? "all"
                 : termMask == kAmbientTerm ? "ambient"
                 : termMask == kDiffuseTerm ? "diffuse"
                                            : "specular";
  if (probe) {
    out["u"] = probe->u;
    out["v"] = probe->v;
    out["position"] = toJson(probe->position);
    out["normal"] = toJson(probe->normal);
    nlohmann::ordered_json lights = nlohmann::ordered_json::array();
    for (const LightContribution& c : probe->lighting.lights) {
      nlohmann::ordered_json l;
      l["index"] = c.index;
      l["distance"] = c.distance;
      l["attenuation"] = c.attenuation;
      l["n_dot_l"] = c.nDotL;
      l["ambient"] = toJson(c.ambient);
      l["diffuse"] = toJson(c.diffuse);
      l["specular"] = toJson(c.specular);
      l["l"] = toJson(c.toLight);
      l[scene.specular == SpecularModel::Blinn ? "h" : "r"] = toJson(c.specularVector);
      l[scene.specular == SpecularModel::Blinn ? "n_dot_h" : "r_dot_v"] = c.specularBase;
      lights.push_back(l);
    }
    out["lights"] = lights;
    out["total"] = toJson(probe->total);
    out["pixel"] = pixel;
    // What explains the pixel in each mode.
    const glm::ivec3 expected(glm::round(probe->shaded * 255.0));
    out["expected_pixel"] = {expected.x, expected.y, expected.z};
    out["surface_normal"] = toJson(probe->surfaceNormal);
    out["emission"] = toJson(probe->lighting.emission);
    out["global_ambient"] = toJson(probe->lighting.globalAmbient);
  } else {
    out["pixel"] = pixel;
  }
  return out.dump();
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
