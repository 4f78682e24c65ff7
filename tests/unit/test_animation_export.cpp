// File > Export animation's state (app/state/animation_export.hpp): each refused setting is one
// line naming its field and range and starts nothing; an export under way reports its progress,
// a cancel drops it with no outcome, a new start is a new order; the file browser lists and
// names animation files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/state/animation_export.hpp"
#include "app/state/file_browser.hpp"

namespace eggshade {
namespace {

AnimationExportSettings valid() {
  AnimationExportSettings s;
  s.path = "/tmp/turn.gif";
  return s;
}

// The refusal of `settings`, or "" when they are taken.
std::string problem(const AnimationExportSettings& settings) {
  return animationExportProblem(settings).value_or(std::string());
}

TEST(AnimationExport, EachRefusedSettingNamesItsFieldAndRange) {
  EXPECT_EQ(problem(valid()), "");
  AnimationExportSettings s = valid();
  s.frames = 1;
  EXPECT_EQ(problem(s), "frames: 1 is outside 2-720 (the frames of one loop)");
  s = valid();
  s.fps = 61;
  EXPECT_EQ(problem(s), "frames per second: 61 is outside 1-60");
  s = valid();
  s.width = 8;
  EXPECT_EQ(problem(s), "width: 8 is outside 16-4096 pixels");
  s = valid();
  s.height = 5000;
  EXPECT_EQ(problem(s), "height: 5000 is outside 16-4096 pixels");
  s = valid();
  s.path.clear();
  EXPECT_EQ(problem(s), "file: choose where to save the animation (.gif or .png)");
  s.path = "/tmp/turn.webm";
  EXPECT_EQ(problem(s),
            "/tmp/turn.webm: the extension decides the format: .gif (GIF) or .png (APNG, lossless)");
  s.path = "/tmp/.GIF";
  EXPECT_EQ(problem(s), "/tmp/.GIF: a file name needs a name before its extension");
  s.path = "/tmp/TURN.PNG";  // either case
  EXPECT_EQ(problem(s), "");
  EXPECT_EQ(proposedAnimationName(AnimationKind::Subdivisions), "eggshade-subdivisions.gif");
}

TEST(AnimationExport, ARefusedStartStartsNothing) {
  AnimationExportJob job;
  AnimationExportSettings s = valid();
  s.frames = 0;
  EXPECT_EQ(job.start(defaultScene(), {}, s).value_or(""),
            "frames: 0 is outside 2-720 (the frames of one loop)");
  EXPECT_FALSE(job.running());
  EXPECT_FALSE(job.order());
}

TEST(AnimationExport, ProgressCancelAndOutcome) {
  AnimationExportJob job;
  FrameOptions view;
  view.comparison.layout = Layout::Side;
  view.sceneArea = {300, 0, 500, 400};  // the panel's side of the window: not the export's
  AnimationExportSettings s = valid();
  s.frames = 16;
  Scene scene = defaultScene();
  scene.camera.azimuth = 30;
  ASSERT_FALSE(job.start(scene, view, s));
  ASSERT_TRUE(job.running());
  EXPECT_EQ(job.order()->scene, scene);
  EXPECT_EQ(job.order()->view.comparison.layout, Layout::Side);  // the layout on screen
  EXPECT_EQ(job.order()->view.sceneArea, PixelRect{});           // over the whole image
  EXPECT_EQ(job.progress(), 0);
  job.progressed(4);
  EXPECT_DOUBLE_EQ(job.progress(), 0.25);
  const int first = job.order()->generation;
  job.cancel();  // Cancel, or Esc: nothing is written, nothing is said
  EXPECT_FALSE(job.running());
  EXPECT_FALSE(job.outcome());
  EXPECT_EQ(job.progress(), 0);
  ASSERT_FALSE(job.start(scene, view, s));
  EXPECT_NE(job.order()->generation, first);  // a new export: the loop's old frames are not its
  EXPECT_EQ(job.framesDone(), 0);
  job.progressed(16);
  job.finished({"animation saved: /tmp/turn.gif (16 frames)"});
  EXPECT_FALSE(job.running());
  ASSERT_TRUE(job.outcome());
  EXPECT_FALSE(job.outcome()->failed);
  ASSERT_FALSE(job.start(scene, view, s));
  EXPECT_FALSE(job.outcome());  // the last outcome goes when the next export starts
}

TEST(AnimationExport, TheBrowserListsAndNamesAnimationFiles) {
  const std::filesystem::path root =
      std::filesystem::temp_directory_path() / ("eggshade-export-" + std::to_string(::getpid()));
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root / "slides");
  for (const char* f : {"a.gif", "B.PNG", "scene.json", "notes.txt"}) std::ofstream(root / f) << "x";
  std::string error;
  const std::vector<BrowserEntry> expected = {{"slides", true}, {"a.gif", false}, {"B.PNG", false}};
  EXPECT_EQ(listSceneFolder(root.string(), error, nullptr, BrowserFiles::Animations), expected);
  FileBrowser save;
  save.start(FileBrowser::Mode::Save, root.string(), "eggshade-turntable.gif", BrowserFiles::Animations);
  EXPECT_EQ(save.entries(), expected);
  save.name = "turn";
  EXPECT_EQ(save.accept(), (root / "turn.gif").string());  // a GIF when no extension is given
  save.name = "turn.png";
  EXPECT_EQ(save.accept(), (root / "turn.png").string());
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace eggshade
