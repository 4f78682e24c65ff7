// Every lesson's picture keeps its colours: under 1 % of the egg's pixels reach 255 in any channel
// (a highlight or a diffuse patch clipped to white teaches nothing: lesson 6 used to clip 16 %).
// Each lesson is started as the viewer starts it (its example scene, its view) and drawn headless
// as the viewer frames it, at the window sizes the docs' figures use.
#include <cstdio>
#include <string>

#include "app/state/lessons.hpp"
#include "app/state/viewer_state.hpp"
#include "gl/offscreen_target.hpp"
#include "support/gl_test.hpp"

namespace eggshade::testing {
namespace {

class Lessons : public GlTest {
 protected:
  Image draw(const FramePlan& plan) {
    OffscreenTarget target(plan.width, plan.height, 4);
    renderer().draw(plan, meshes(), target.target());
    return target.read();
  }

  // The share of the egg's pixels at 255 in a channel, as `state` draws at width x height (a
  // failure's images written as `name`).
  void expectUnclipped(const ViewerState& state, int width, int height, const std::string& name) {
    FrameOptions options = state.frameOptions(width, height);
    const Image lit = draw(planFrame(state.scene, options, width, height));
    options.surface = SurfaceView::Coverage;  // white where the egg is
    const Image egg = draw(planFrame(state.scene, options, width, height));
    long eggPixels = 0, clipped = 0;
    for (std::size_t p = 0; p < lit.rgba.size(); p += 4) {
      if (egg.rgba[p] < 128) continue;
      ++eggPixels;
      clipped += lit.rgba[p] == 255 || lit.rgba[p + 1] == 255 || lit.rgba[p + 2] == 255;
    }
    const double share = eggPixels ? double(clipped) / eggPixels : 1;
    std::printf("[%s at %dx%d] %ld of %ld egg pixels at 255 in a channel (%.2f %%)\n", name.c_str(), width,
                height, clipped, eggPixels, 100 * share);
    EXPECT_GT(eggPixels, 10000) << name << " shows no egg";
    if (share >= 0.01)
      ADD_FAILURE() << name << " at " << width << "x" << height << ": " << 100 * share
                    << " % of the egg clipped; " << writeFailureImages(name, lit, egg);
  }
};

TEST_F(Lessons, NoLessonWashesOutTheEgg) {
  for (int k = 0; k < lessonCount(); ++k)
    for (auto [width, height] : {std::pair{1280, 800}, std::pair{900, 600}, std::pair{600, 900}}) {
      ViewerState state(defaultScene());
      state.startLesson(k);
      state.setWindowSize(width, height);
      expectUnclipped(state, width, height, "lesson-" + std::to_string(k + 1));
    }
}

// The steps of presentation mode too (docs/viewer.md "Presentation mode"), at one size: a step's
// lights, material and N are its lesson's with a change. The difference view is a heat map, not
// a lit egg: those steps are left out.
TEST_F(Lessons, NoStepWashesOutTheEgg) {
  for (int k = 0; k < lessonCount(); ++k)
    for (int step = 0; step < static_cast<int>(lessonSteps(k).size()); ++step) {
      ViewerState state(defaultScene());
      state.goToStep(k, step);
      state.setWindowSize(1280, 800);
      if (state.view.comparison.layout == Layout::Difference) continue;
      expectUnclipped(state, 1280, 800,
                      "lesson-" + std::to_string(k + 1) + "-step-" + std::to_string(step + 1));
    }
}

}  // namespace
}  // namespace eggshade::testing
