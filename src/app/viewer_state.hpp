// The viewer's state and its pure logic: input events to camera and light changes, view options,
// the scene file's name and unsaved mark. No GL, no GLFW: unit-tested alone.
#pragma once

#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/lessons.hpp"
#include "core/frame_plan.hpp"
#include "core/scene.hpp"
#include "app/typed_values.hpp"
#include "core/scene_rules.hpp"
#include "core/terms.hpp"
#include "platform/input_events.hpp"

namespace eggshade {

// How the mouse maps to the scene (window coordinates, i.e. screen points).
namespace controls {
inline constexpr double kOrbitDegreesPerPoint = 0.4;
inline constexpr double kLightDegreesPerPoint = 0.4;
inline constexpr double kZoomPerNotch = 0.9;  // distance × this per wheel notch towards the scene
inline constexpr double kLightDistanceMin = 0.5, kLightDistanceMax = 1000;  // for the mouse and sliders
inline constexpr double kDividerGrabPoints = 6;  // half-width of the split divider's handle
inline constexpr double kSplitMin = 0.05, kSplitMax = 0.95;
inline constexpr double kAnimationDegreesPerSecond = 30;  // "animate lights": one turn in 12 s
// Below this window size (screen points) the panel folds to a narrow bar, so the egg keeps room.
inline constexpr double kPanelMinWindowWidth = 720, kPanelMinWindowHeight = 420;
}  // namespace controls

// What is shown besides the scene itself; not saved in scene files.
struct ViewOptions {
  int terms = kAllTerms;
  bool normalsView = false;  // the egg coloured by its shading normal (RGB = N*0.5+0.5)
  int solo = -1;             // index of the one light drawn, −1: all enabled lights
  bool probeMode = false;    // a plain left click probes (Ctrl+click always does)
  bool wireframe = false;
  bool normals = false;
  bool lightMarkers = true;
  // The comparison (README "The viewer"): how the frame is laid out and what each side shows.
  Layout layout = Layout::Single;
  SideShading left = SideShading::Gouraud, right = SideShading::Phong;
  double split = 0.5;  // the wipe's divider, a share of the scene area's width from its left
  int diffGain = kDefaultDiffGain;
  bool panelVisible = true;
  bool animateLights = false;
  Language language = Language::English;  // of the lessons
  bool operator==(const ViewOptions& o) const;
  bool operator!=(const ViewOptions& o) const { return !(*this == o); }
};

// A click that asks for the lighting probe, in window coordinates (screen points).
struct ProbeRequest {
  double x = 0, y = 0;
};

// The surface point the probe follows once picked: kept in world space (not as a pixel), so the
// breakdown follows the point as the camera and the lights move.
struct ProbeAnchor {
  glm::dvec3 position{0};  // on the mesh, world space
  glm::dvec3 normal{0};    // the shading normal found there at the pick
  double u = 0, v = 0;
  // The region it was picked in: side by side, the same point shows in both eggs, and it is
  // explained where it was picked.
  std::size_t region = 0;
  bool operator==(const ProbeAnchor& o) const {
    return position == o.position && normal == o.normal && u == o.u && v == o.v && region == o.region;
  }
};

// Window coordinates → the framebuffer pixel under them, counted from the top-left (a HiDPI
// framebuffer has more pixels than the window has points). False outside the framebuffer.
bool framebufferPixel(double x, double y, double windowWidth, double windowHeight, int framebufferWidth,
                      int framebufferHeight, int& px, int& py);

class ViewerState {
 public:
  // `scenePath`: the file the scene came from, empty for the built-in default.
  explicit ViewerState(Scene scene, std::string scenePath = {});

  Scene scene;  // the one scene: the panel edits it, the renderer reads it
  ViewOptions view;

  // --- input; `captured`: Dear ImGui wants the mouse (or keyboard) in the current frame -------
  void handle(const InputEvent& event, bool mouseCaptured, bool keyboardCaptured);
  void onMouseButton(const MouseButtonEvent& e, bool captured);
  void onCursor(const CursorEvent& e);
  void onScroll(const ScrollEvent& e, bool captured);
  void onKey(const KeyEvent& e, bool captured);
  // Window size in screen coordinates.
  void setWindowSize(double width, double height);
  // The part of the window (screen coordinates) where the egg is framed, beside the panel: the
  // divider and the sides are placed in it. Until set, the whole window.
  void setSceneArea(double x, double y, double width, double height);
  bool dragging() const { return drag_ != Drag::None && drag_ != Drag::Ignored; }
  // The panel as shown: hidden (H), folded to a bar (a small window), or whole.
  enum class PanelMode { Hidden, Bar, Whole };
  PanelMode panelMode() const;
  // The bar was clicked (or H pressed on it): the whole panel, even in a small window.
  void expandPanel() { panelExpanded_ = true; }
  // True while the pointer is over the wipe's divider: the cursor shape changes.
  bool overDivider(double x) const;
  double dividerX() const { return sceneX_ + view.split * sceneWidth_; }
  // Whether a comparison layout shows two sides (Side, Wipe, Difference).
  bool comparing() const { return view.layout != Layout::Single; }
  // The side of the comparison under window point x: 0 left, 1 right, −1 neither (outside the
  // scene area, or the difference view, which shows one picture of both).
  int sideAt(double x) const;

  // --- lights --------------------------------------------------------------------------------
  int selectedLight() const { return selected_; }  // −1 when there are no lights
  void selectLight(int index);
  bool addLight();  // false at kMaxLights
  void removeLight(int index);
  // Shows only light `index` (again: all lights); ignored for a light that does not exist. The
  // solo is a view option: the frame draws the other lights off, the scene is not changed.
  void toggleSolo(int index);

  // --- view modes ----------------------------------------------------------------------------
  void cycleTerms();  // all → ambient → diffuse → specular → all
  // G, P, F: the scene's shading, or in a comparison the shading of the side under the pointer
  // (both sides when it is over neither).
  void setShading(Shading shading);
  // C: side by side ↔ single; D: difference ↔ the layout before it.
  void toggleLayout(Layout layout);
  // What the frame plan needs from the view: terms, normals view, solo, the layout and its
  // sides, the scene area (converted to the framebuffer's pixels).
  FrameOptions frameOptions(int framebufferWidth, int framebufferHeight) const;

  // --- lighting probe ------------------------------------------------------------------------
  // The latest probe click since the last call (Ctrl+left click, or a left click in probe mode).
  std::optional<ProbeRequest> takeProbeRequest() { return std::exchange(probeRequest_, std::nullopt); }
  const std::optional<ProbeAnchor>& probe() const { return probe_; }
  void setProbe(const ProbeAnchor& anchor) { probe_ = anchor; }
  void clearProbe() { probe_.reset(); }
  // O: the panel opens the Scene section with its path field focused.
  bool takeOpenFocusRequest() { return std::exchange(openFocusRequested_, false); }

  // --- lessons ---------------------------------------------------------------------------------
  // Starts lesson `index` (0-based): its scene and view replace the current ones, which come back
  // when the lesson is left (starting another lesson keeps the scene from before the first).
  void startLesson(int index);
  void leaveLesson();
  int lesson() const { return lesson_; }  // −1: none

  // Advances the light orbit by `seconds` when view.animateLights is on.
  void animate(double seconds);

  // --- commands ------------------------------------------------------------------------------
  void resetCamera();
  void resetAll();  // the built-in default scene and view; the file name stays
  bool takeScreenshotRequest();
  void requestScreenshot() { screenshotRequested_ = true; }
  // Esc quits; with unsaved changes only a second Esc does (the first puts a notice up).
  bool quitRequested() const { return quit_; }
  void requestQuit() { quit_ = true; }

  // Everything of this state that what is on screen depends on: the loop draws again when it
  // differs from what the last frame showed, so no edit has to remember to ask for a redraw.
  struct Snapshot {
    Scene scene;
    ViewOptions view;
    int selected;
    std::optional<ProbeAnchor> probe;
    std::string notice, title;
    int lesson;
    PanelMode panel;
    bool operator==(const Snapshot& o) const {
      return scene == o.scene && view == o.view && selected == o.selected && probe == o.probe &&
             notice == o.notice && title == o.title && lesson == o.lesson && panel == o.panel;
    }
    bool operator!=(const Snapshot& o) const { return !(*this == o); }
  };
  Snapshot snapshot() const;

  // --- the scene file --------------------------------------------------------------------------
  const std::string& scenePath() const { return scenePath_; }
  // The user's own scene differs from the file's (in a lesson: the scene from before it).
  bool unsaved() const { return (lesson_ >= 0 ? beforeLesson_ : scene) != saved_; }
  // After a successful load or save: `path` is now the scene's file and nothing is unsaved.
  void setSaved(const std::string& path);
  void loaded(Scene newScene, const std::string& path);
  // Opens a scene file: on success it replaces the scene (as loaded()); on failure the scene,
  // its file name and its unsaved mark stay as they were and the one-line error is returned
  // (FILE: FIELD: what is allowed), for the panel to show.
  std::optional<std::string> openFile(const std::string& path);
  // "eggshade - NAME" with " *" when there are unsaved changes; NAME is the file's name or
  // "default scene".
  std::string windowTitle() const;

  // Most recent first, no duplicates, at most kMaxRecent.
  static constexpr std::size_t kMaxRecent = 8;
  const std::vector<std::string>& recentFiles() const { return recent_; }
  void setRecentFiles(std::vector<std::string> files);
  void addRecentFile(const std::string& path);

  // A line the panel shows until the next one (a value brought into range, a file error...).
  const std::string& notice() const { return notice_; }
  void setNotice(std::string text) { notice_ = std::move(text); }

 private:
  enum class Drag { None, Orbit, Light, Divider, Ignored };
  Drag drag_ = Drag::None;
  MouseButton dragButton_ = MouseButton::Left;
  double lastX_ = 0, lastY_ = 0;
  double windowWidth_ = 1, windowHeight_ = 1;
  double sceneX_ = 0, sceneY_ = 0, sceneWidth_ = 1, sceneHeight_ = 1;
  bool sceneAreaSet_ = false;
  bool panelExpanded_ = false;  // in a small window: the bar was opened
  Layout layoutBeforeDifference_ = Layout::Single;
  int lesson_ = -1;
  Scene beforeLesson_;
  ViewOptions viewBeforeLesson_;
  int selected_ = 0;
  bool screenshotRequested_ = false;
  bool quit_ = false;
  bool quitWarned_ = false;  // the unsaved-changes notice of the first Esc was shown
  bool openFocusRequested_ = false;
  std::optional<ProbeRequest> probeRequest_;
  std::optional<ProbeAnchor> probe_;
  std::string scenePath_;
  Scene saved_;
  std::vector<std::string> recent_;
  std::string notice_;
};

// Wraps an angle into [−180, 180): azimuths are any angle, this keeps the sliders readable.
double wrapDegrees(double degrees);

}  // namespace eggshade
