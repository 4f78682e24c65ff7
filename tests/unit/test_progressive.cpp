// ProgressiveQuality: full frames stay full where they fit the budget, the ladder steps down
// while a rung is too slow and back up when the finer rung would fit, without flicker.
#include <gtest/gtest.h>

#include "core/progressive.hpp"

namespace eggshade {
namespace {

TEST(Progressive, FullFramesThatFitKeepEveryFrameFull) {
  ProgressiveQuality q;                 // budget 33 ms
  EXPECT_TRUE(q.interactive().full());  // nothing measured yet: full, and measured
  q.measured(FrameQuality{}, 9.0);
  EXPECT_TRUE(q.interactive().full());
  for (int k = 0; k < 100; ++k) q.measured(q.interactive(), 20.0);
  EXPECT_TRUE(q.interactive().full());
}

TEST(Progressive, AFullFrameOverBudgetStartsAtOneSampleAndTheCoarsestHonestMesh) {
  ProgressiveQuality q;
  q.measured(FrameQuality{}, 300.0);
  const FrameQuality first = q.interactive();
  EXPECT_EQ(first.scale, 1.0);
  EXPECT_FALSE(first.multisampled);
  EXPECT_EQ(first.subdivisionCap, kCoarsestInteractiveSubdivisions);
  EXPECT_EQ(drawnSubdivisions(first, 1024), kCoarsestInteractiveSubdivisions);
  EXPECT_EQ(drawnSubdivisions(first, 20), 20);  // a coarser scene is drawn as it is
  EXPECT_EQ(drawnSubdivisions(FrameQuality{}, 1024), 1024);
}

TEST(Progressive, StepsDownWhileTooSlowAndStopsAtTheLastRung) {
  ProgressiveQuality q;
  q.measured(FrameQuality{}, 300.0);
  double lastScale = 2;
  for (int level = 1; level < ProgressiveQuality::kLevels; ++level) {
    EXPECT_EQ(q.level(), level);
    EXPECT_LE(q.interactive().scale, lastScale);
    lastScale = q.interactive().scale;
    q.measured(q.interactive(), 80.0);
  }
  EXPECT_EQ(q.level(), ProgressiveQuality::kLevels - 1);
  q.measured(q.interactive(), 80.0);  // nothing cheaper: it stays
  EXPECT_EQ(q.level(), ProgressiveQuality::kLevels - 1);
  EXPECT_EQ(q.interactive().scale, 0.25);
}

TEST(Progressive, StaysOnARungThatFits) {
  ProgressiveQuality q;
  q.measured(FrameQuality{}, 300.0);
  q.measured(q.interactive(), 50.0);  // rung 1 too slow
  ASSERT_EQ(q.level(), 2);
  for (int k = 0; k < 50; ++k) q.measured(q.interactive(), 25.0);
  EXPECT_EQ(q.level(), 2);
}

TEST(Progressive, StepsBackUpWhenCheapButNotAtOnceToARungFoundTooSlow) {
  ProgressiveQuality q;
  q.measured(FrameQuality{}, 300.0);
  q.measured(q.interactive(), 50.0);  // rung 1 too slow: held off
  q.measured(q.interactive(), 50.0);  // rung 2 too slow too
  ASSERT_EQ(q.level(), 3);
  q.measured(q.interactive(), 10.0);  // rung 3 cheap, but rung 2 was just too slow
  EXPECT_EQ(q.level(), 3);
  int frames = 0;
  while (q.level() == 3 && frames < 100) q.measured(q.interactive(), 10.0), ++frames;
  EXPECT_EQ(q.level(), 2);
  EXPECT_GE(frames, 20);  // the hold-off, in frames
}

TEST(Progressive, AFullFrameThatFitsAgainEndsTheReducedFrames) {
  ProgressiveQuality q;
  q.measured(FrameQuality{}, 300.0);
  q.measured(q.interactive(), 50.0);
  ASSERT_GT(q.level(), 0);
  q.measured(FrameQuality{}, 12.0);  // the refined frame of a cheaper scene (N lowered)
  EXPECT_TRUE(q.interactive().full());
}

TEST(Progressive, CheapOneSampleFramesStayUntilAFullFrameFitsAgain) {
  ProgressiveQuality q;
  q.measured(FrameQuality{}, 300.0);  // a full frame at N = 1024
  ASSERT_EQ(q.level(), 1);
  for (int k = 0; k < 100; ++k) q.measured(q.interactive(), 5.0);  // one sample, N = 128: cheap
  EXPECT_EQ(q.level(), 1);           // never a 300 ms frame in the middle of a drag
  q.measured(FrameQuality{}, 10.0);  // the refine after it, of a cheaper scene
  EXPECT_EQ(q.level(), 0);
}

TEST(Progressive, ReducedFramesThatCostAsMuchAsFullOnesGiveWayToThemForAWhile) {
  ProgressiveQuality q;
  q.measured(FrameQuality{}, 40.0);  // over the budget
  ASSERT_EQ(q.level(), 1);
  q.measured(q.interactive(), 41.0);  // no cheaper: the full frame is as good a deal...
  q.measured(q.interactive(), 41.0);
  EXPECT_GT(q.level(), 1);            // too slow: down the ladder (one measure, or two, can be off)
  q.measured(q.interactive(), 41.0);  // ...three frames in a row
  EXPECT_EQ(q.level(), 0);
  int frames = 0;
  while (q.level() == 0 && frames < 100) q.measured(q.interactive(), 40.0), ++frames;
  EXPECT_GE(frames, 20);  // then reduced frames are tried again
  EXPECT_EQ(q.level(), 1);
}

TEST(Progressive, OffMeansFullFramesWhateverTheyCost) {
  ProgressiveQuality q(ProgressiveSettings{false, 33, 0.15});
  q.measured(FrameQuality{}, 300.0);
  EXPECT_TRUE(q.interactive().full());
}

TEST(Progressive, ScaledPixelsRoundAndKeepOne) {
  EXPECT_EQ(scaledPixels(1280, 0.5), 640);
  EXPECT_EQ(scaledPixels(801, 0.5), 401);
  EXPECT_EQ(scaledPixels(1, 0.25), 1);
}

}  // namespace
}  // namespace eggshade

namespace eggshade {
namespace {

// A scene whose full frame costs 300 ms: interactive frames are reduced.
ProgressiveFrames slowScene() {
  ProgressiveFrames frames;
  frames.measured(FrameQuality{}, 300.0);
  return frames;
}

TEST(ProgressiveFrames, TheFirstImageAndSingleChangesAreFull) {
  ProgressiveFrames frames = slowScene();
  EXPECT_EQ(frames.choose({0.0, true, true, false, false, false}, std::nullopt), FrameQuality{});
  // A click on a radio button: one change, no stream.
  EXPECT_EQ(frames.choose({1.0, true, false, false, false, true}, FrameQuality{}), FrameQuality{});
  // Nothing changed: the kept image stays.
  EXPECT_EQ(frames.choose({1.1, false, false, false, false, false}, FrameQuality{}), std::nullopt);
}

TEST(ProgressiveFrames, ADragIsReducedAndRefinedWhenReleased) {
  ProgressiveFrames frames = slowScene();
  const std::optional<FrameQuality> moving =
      frames.choose({0.0, true, true, false, false, false}, FrameQuality{});
  ASSERT_TRUE(moving);
  EXPECT_FALSE(moving->full());
  // Still held, the pointer moved a moment ago: no refine yet.
  EXPECT_EQ(frames.choose({0.05, false, true, false, false, false}, *moving), std::nullopt);
  EXPECT_FALSE(frames.refineDue({0.05, false, true, false, false, false}, *moving));
  // (held: as long as the slow scene's full frame takes, 0.3 s: see below)
  EXPECT_NEAR(*frames.secondsToRefine(0.05, *moving), 0.25, 1e-9);
  // Released: refined in the next frame.
  EXPECT_TRUE(frames.refineDue({0.06, false, false, false, false, false}, *moving));
  EXPECT_EQ(frames.choose({0.06, false, false, false, false, false}, *moving), FrameQuality{});
  EXPECT_EQ(frames.secondsToRefine(0.06, FrameQuality{}), std::nullopt);
}

TEST(ProgressiveFrames, APointerHeldStillInADragIsRefinedAfterTheRest) {
  ProgressiveFrames frames;
  frames.measured(FrameQuality{}, 100.0);  // a full frame under the rest (150 ms) but over the budget
  const FrameQuality moving = *frames.choose({0.0, true, true, false, false, false}, FrameQuality{});
  EXPECT_FALSE(moving.full());
  EXPECT_EQ(frames.choose({0.149, false, true, false, false, false}, moving), std::nullopt);
  EXPECT_EQ(frames.choose({0.15, false, true, false, false, false}, moving), FrameQuality{});
}

TEST(ProgressiveFrames, AHeldDragRestsAsLongAsAFullFrameTakesBeforeItIsRefined) {
  // A full frame of 20 s (N = 1024 on SwiftShader): a pause of a second mid-drag does not freeze
  // the drag for 20 s; the release refines at once.
  ProgressiveFrames frames;
  frames.measured(FrameQuality{}, 20000.0);
  const FrameQuality moving = *frames.choose({0.0, true, true, false, false, false}, FrameQuality{});
  EXPECT_FALSE(moving.full());
  EXPECT_EQ(frames.choose({1.0, false, true, false, false, false}, moving), std::nullopt);
  EXPECT_NEAR(*frames.secondsToRefine(1.0, moving), 19.0, 1e-9);
  EXPECT_EQ(frames.choose({20.0, false, true, false, false, false}, moving), FrameQuality{});
  EXPECT_EQ(frames.choose({1.0, false, false, false, false, false}, moving), FrameQuality{});
}

TEST(ProgressiveFrames, AWheelBurstOnASlowSceneIsRefinedAfterThePlainRest) {
  ProgressiveFrames frames;
  frames.measured(FrameQuality{}, 20000.0);
  const FrameQuality first = *frames.choose({0.0, true, false, false, true, false}, FrameQuality{});
  EXPECT_FALSE(first.full());
  // The loop wakes when the wheel's stream ends, not after a full frame's time.
  EXPECT_NEAR(*frames.secondsToRefine(0.05, first), 0.10, 1e-9);
  EXPECT_EQ(frames.choose({0.15, false, false, false, false, false}, first), FrameQuality{});
}

TEST(ProgressiveFrames, AWheelBurstIsReducedUntilTheWheelRests) {
  ProgressiveFrames frames = slowScene();
  const FrameQuality first = *frames.choose({0.0, true, false, false, true, false}, FrameQuality{});
  EXPECT_FALSE(first.full());
  // The burst's frames between the steps: still streaming, no refine.
  EXPECT_EQ(frames.choose({0.05, false, false, false, false, false}, first), std::nullopt);
  EXPECT_FALSE(frames.choose({0.1, true, false, false, true, false}, first)->full());
  EXPECT_EQ(frames.choose({0.2, false, false, false, false, false}, first), std::nullopt);
  EXPECT_EQ(frames.choose({0.25, false, false, false, false, false}, first), FrameQuality{});
}

TEST(ProgressiveFrames, ASliderIsReducedFromItsSecondChange) {
  ProgressiveFrames frames = slowScene();
  EXPECT_EQ(frames.choose({0.0, true, false, false, false, true}, FrameQuality{}), FrameQuality{});
  EXPECT_FALSE(frames.choose({0.03, true, false, false, false, true}, FrameQuality{})->full());
}

TEST(ProgressiveFrames, AnAnimationIsReducedUntilItStops) {
  ProgressiveFrames frames = slowScene();
  const FrameQuality q = *frames.choose({0.0, true, false, true, false, false}, FrameQuality{});
  EXPECT_FALSE(q.full());
  EXPECT_FALSE(frames.choose({0.03, true, false, true, false, false}, q)->full());
  EXPECT_EQ(frames.choose({0.04, false, false, false, false, false}, q), FrameQuality{});
}

TEST(ProgressiveFrames, ACheapSceneIsNeverReduced) {
  ProgressiveFrames frames;
  frames.measured(FrameQuality{}, 10.0);
  EXPECT_EQ(frames.choose({0.0, true, true, false, false, false}, FrameQuality{}), FrameQuality{});
  EXPECT_EQ(frames.choose({0.01, true, true, false, false, false}, FrameQuality{}), FrameQuality{});
}

}  // namespace
}  // namespace eggshade
