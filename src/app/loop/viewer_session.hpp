// The viewer driven one step at a time by a loop it does not own: the browser calls step() from
// requestAnimationFrame (app/web/web_main.cpp), where `eggshade view` runs the same steps in a loop
// of its own that sleeps between events (app/loop/viewer.cpp).
#pragma once

#include <memory>
#include <string>

#include "app/cli/cli.hpp"
#include "core/scene.hpp"
#include "gl/shader_library.hpp"
#include "platform/glfw_window.hpp"

namespace eggshade {

class FileActions;
class ViewerState;

class ViewerSession {
 public:
  // How the loop waits before the next step: not at all (a frame is due), until the next input
  // event (idle), or until an event or `seconds` (a shader directory is watched, a toast goes).
  struct Wait {
    enum class Kind { None, Event, Timeout };
    Kind kind = Kind::Event;
    double seconds = 0;
  };

  // Opens the window, makes the renderer, the overlays and the panel, and lays the panel out.
  // Throws std::runtime_error (one line) as `eggshade view` would fail. `dialect`: the GLSL of
  // the window's context. `files`: what opening and saving a scene file mean there (the page's).
  ViewerSession(Invocation invocation, Scene scene, GlslDialect dialect, std::unique_ptr<FileActions> files);
  ~ViewerSession();
  ViewerSession(const ViewerSession&) = delete;
  ViewerSession& operator=(const ViewerSession&) = delete;

  // A new viewer (window, renderer, overlays, panel: every GL object made again) over this one's
  // state, for a GL context that was lost and is back (the page's). `files` as above. The
  // scene, the view, the undo history, the scene's file and a lesson in progress carry over.
  void restart(std::unique_ptr<FileActions> files);

  Wait nextWait() const;
  bool hasEvents() const;  // input arrived since the last step
  // Input, then a frame when the picture changed (always with `drawAnyway`). False once the
  // viewer is done (it was asked to quit).
  bool step(bool drawAnyway = false);

  // What a benchmark's frames do (bench/run.py, make bench-web; docs/performance.md): nothing
  // more; an orbit, the camera turned a degree a frame, its frames interactive as in a drag; the
  // same orbit drawn full every frame; or a hover, the pointer moved between two of the panel's
  // boxes each frame.
  enum class BenchFrames { None, Orbit, OrbitFull, PanelOnly };
  void setBenchFrames(BenchFrames frames);
  // The last frame drawn: full, interactive, refined or panel-only; and the scene's image it
  // shows: full, or reduced to `sceneScale` of the canvas's pixels.
  struct FrameReport {
    std::string kind = "none";
    bool sceneFull = true;
    double sceneScale = 1;
    double costMs = 0;     // the last frame that drew the scene, as progressive frames measured it
    int level = 0;         // the rung of the progressive frames' ladder (0: full)
    bool regions = false;  // frames redraw only what changed (the window or canvas keeps its pixels)
  };
  FrameReport lastFrame() const;
  // The page's phase timings (as `view --timings` writes them, GPU times included where WebGL has
  // timer queries), from now on; phaseTimings() returns them as JSON.
  void startPhaseTimings();
  std::string phaseTimings();

  ViewerState& state();
  Size framebufferSize() const;
  long framesDrawn() const;
  bool glFailed() const;  // glGetError() found an error in a frame (reported on stderr)

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace eggshade
