// Soak test: thousands of headless frames while the material, the lights, the subdivisions (so
// the mesh is regenerated and re-uploaded) and the target size change every frame. Resident
// memory must stop growing after warm-up, the number of live GL objects must stay constant, and
// no GL error may occur.
#include <unistd.h>

#include <fstream>
#include <iterator>
#include <random>

#include "gl/gl.hpp"
#include "gl/offscreen_target.hpp"
#include "platform/allocator_policy.hpp"
#include "support/gl_test.hpp"

namespace eggshade::testing {
namespace {

constexpr int kFrames = 3000;
constexpr int kWarmUpFrames = 300;
// After warm-up the process may grow by at most this much over the remaining frames (allocator
// and driver caches settle within the warm-up; a leak of one mesh or target a frame would add
// hundreds of MiB).
constexpr long kMaxGrowthKiB = 16 * 1024;

long residentKiB() {
  std::ifstream statm("/proc/self/statm");
  long size = 0, resident = 0;
  statm >> size >> resident;
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

// Live GL objects of each kind among the first names (glIs* is true only for live objects).
int liveObjects() {
  int count = 0;
  for (GLuint name = 1; name < 4096; ++name)
    count += glIsBuffer(name) + glIsTexture(name) + glIsFramebuffer(name) + glIsRenderbuffer(name) +
             glIsVertexArray(name) + glIsProgram(name) + glIsShader(name);
  return count;
}

// The heap policy eggshade's main sets (freed blocks kept for reuse), in force from before the
// first allocation of the test, so the bound below holds for the process as shipped.
const bool kHeapPolicy = (useReusingHeapPolicy(), true);

class Soak : public GlTest {};

TEST_F(Soak, ThousandsOfChangingFramesLeakNothing) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> unit(0, 1);
  Scene scene = defaultScene();
  long residentAfterWarmUp = 0;
  int objectsAfterWarmUp = 0;
  for (int frame = 0; frame < kFrames; ++frame) {
    // Each shading for kMaxLights frames in turn, so that with the light counts and specular
    // models below every combination this loop makes is drawn within its first 32 frames.
    scene.shading = kShadingNames[(frame / kMaxLights) % std::size(kShadingNames)].shading;
    scene.specularModel = frame % 2 ? SpecularModel::Phong : SpecularModel::Blinn;
    scene.subdivisions = 4 + 2 * static_cast<int>(unit(rng) * 126);  // 4…254: a new mesh nearly every frame
    scene.material.shininess = 128 * unit(rng);
    scene.material.diffuse = {unit(rng), unit(rng), unit(rng)};
    scene.lights.resize(1 + frame % kMaxLights, defaultLight(1));
    for (Light& l : scene.lights) l.azimuth = 360 * unit(rng);
    const int width = 32 + static_cast<int>(unit(rng) * 96), height = 32 + static_cast<int>(unit(rng) * 96);
    {
      OffscreenTarget target(width, height, frame % 4 == 0 ? 4 : 1);
      const FramePlan plan = planFrame(scene, {}, width, height);
      renderer().draw(plan, meshes(), target.target());
      target.read();
    }
    if (frame == kWarmUpFrames) {
      residentAfterWarmUp = residentKiB();
      objectsAfterWarmUp = liveObjects();
    }
    if (frame > kWarmUpFrames && frame % 500 == 0) {
      ASSERT_EQ(liveObjects(), objectsAfterWarmUp) << "frame " << frame;
    }
  }
  const long growth = residentKiB() - residentAfterWarmUp;
  std::printf("[soak] %d frames; resident after warm-up %ld KiB, growth since %ld KiB; live GL objects %d\n",
              kFrames, residentAfterWarmUp, growth, objectsAfterWarmUp);
  EXPECT_EQ(liveObjects(), objectsAfterWarmUp);
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer quarantines freed memory (up to 256 MiB), so resident size says nothing here;
  // its leak checker covers this build instead.
#else
  EXPECT_LE(growth, kMaxGrowthKiB);
#endif
}

}  // namespace
}  // namespace eggshade::testing
