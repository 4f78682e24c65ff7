// The viewer's state and its pure logic: input events to camera and light changes, view options,
// the scene file's name and unsaved mark. No GL, no GLFW: unit-tested alone.
#pragma once

#include <algorithm>
#include <functional>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/state/controls.hpp"
#include "app/state/equation_editor.hpp"
#include "app/state/lessons.hpp"
#include "app/state/slice_anchor.hpp"
#include "app/state/toasts.hpp"
#include "app/state/typed_values.hpp"
#include "app/state/undo_history.hpp"
#include "core/frame_plan.hpp"
#include "core/scene.hpp"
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
// What the panel's sliders show, and so what a mouse drag or the wheel stores (docs/viewer.md).
inline constexpr int kAngleDecimals = 1, kDistanceDecimals = 2, kColourDecimals = 3;
// Below this window size (screen points) the panel folds to a narrow bar, so the egg keeps room.
inline constexpr double kPanelMinWindowWidth = 720, kPanelMinWindowHeight = 420;
}  // namespace controls

// What is shown besides the scene itself; not saved in scene files.
struct ViewOptions {
  // Terms, layout, sides, gain (docs/viewer.md "The comparison"): from the command line, then edited.
  ComparisonOptions comparison;
  bool normalsView = false;  // the egg coloured by its shading normal (RGB = N*0.5+0.5)
  int solo = -1;             // index of the one light drawn, −1: all enabled lights
  bool probeMode = false;    // a plain left click probes (Ctrl+click always does)
  // The intensity slice (docs/viewer.md "Teaching tools"): its window and line shown; a plain left
  // drag draws the line (Shift+drag always does); what its plot shows.
  bool slice = false;
  bool sliceTool = false;
  SliceChannel sliceChannel = SliceChannel::Luminance;
  // The scene's light whose specular lobe the Probe window plots (its chooser), −1: the selected
  // light when it lights the point, else the one brightest in specular there.
  int lobeLight = -1;
  bool wireframe = false;
  bool normals = false;
  bool lightMarkers = true;
  double split = 0.5;  // the wipe's divider, a share of the scene area's width from its left
  bool panelVisible = true;
  bool animateLights = false;
  Language language = Language::English;  // of the lessons
  bool operator==(const ViewOptions&) const = default;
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
  bool operator==(const ProbeAnchor&) const = default;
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

  // --- input; `captured`: Dear ImGui has the mouse (for a press: the panel is where it was
  // pressed) or the keyboard. `marker`: the light whose marker a press is on (−1: none); a left
  // press there grabs that light, a left press elsewhere orbits.
  void handle(const InputEvent& event, bool mouseCaptured, bool keyboardCaptured, int marker = -1);
  void onMouseButton(const MouseButtonEvent& e, bool captured, int marker = -1);
  void onCursor(const CursorEvent& e);
  void onScroll(const ScrollEvent& e, bool captured);
  void onKey(const KeyEvent& e, bool captured);
  // Window size in screen coordinates, and the framebuffer's in pixels (more of them on a HiDPI
  // screen; until given, one pixel a point).
  void setWindowSize(double width, double height);
  // The screen's scale (the monitor's content scale, a page's devicePixelRatio): whether the
  // window is too small for the whole panel is decided in its units, so a phone's 1170×2532
  // pixels at 3× are the 390×844 they look. (The user's own UI scale does not fold the panel: a
  // larger panel in the same window is what was asked for.)
  void setScreenScale(double scale) { screenScale_ = std::max(scale, 0.25); }
  void setFramebufferSize(int width, int height) { framebufferWidth_ = width, framebufferHeight_ = height; }
  // The part of the window (screen coordinates) where the egg is framed, beside the panel: the
  // divider and the sides are placed in it. Until set, the whole window.
  void setSceneArea(double x, double y, double width, double height);
  bool dragging() const { return drag_ != Drag::None && drag_ != Drag::Ignored; }
  int draggedLight() const { return drag_ == Drag::Light ? selected_ : -1; }
  // The light whose marker a left drag holds (−1: none). At each pointer move the placer (given by
  // the loop, which knows the camera) says at which azimuth and elevation (degrees) that light
  // shows at window point (x, y); nothing: it stays.
  int grabbedLight() const { return grabbed_ ? draggedLight() : -1; }
  using MarkerPlacer = std::function<std::optional<glm::dvec2>(int light, double x, double y)>;
  void setMarkerPlacer(MarkerPlacer placer) { markerPlacer_ = std::move(placer); }
  // The panel as shown: hidden (H), folded to a bar (a small window, presenting), whole, or
  // opened from its bar in a small window taller than wide (a phone held upright): a sheet over
  // the bottom half, the eggs above it (docs/browser.md "Phones and touch").
  enum class PanelMode { Hidden, Bar, Whole, Sheet };
  PanelMode panelMode() const;
  static const char* panelModeName(PanelMode mode);  // "hidden", "bar", "whole", "sheet"
  // The bar was clicked (or H pressed on it): the whole panel, even in a small window.
  void expandPanel() { panelExpanded_ = true; }
  // The opened bar folded again (H, the sheet's title bar, the page's Panel button).
  void foldPanel() { panelExpanded_ = false; }
  // True while the pointer is over the wipe's divider: the cursor shape changes.
  bool overDivider(double x) const;
  double dividerX() const { return sceneX_ + view.split * sceneWidth_; }
  // Whether a comparison layout shows two sides (Side, Wipe, Difference).
  bool comparing() const { return view.comparison.layout != Layout::Single; }
  // The side of the comparison under window point (x, y): 0 the left (or upper) egg, 1 the right
  // (or lower) one, −1 neither (outside both eggs' frames, as over the panel, or the difference
  // view, which shows one picture of both). The frame's plan says (FramePlan::regionAt): side by
  // side in a tall area stacks the halves.
  int sideAt(double x, double y) const;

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
  // --- the intensity slice ----------------------------------------------------------------------
  // The line drawn (Shift+drag, or a drag with the slice tool); none: the default line, through
  // the probed point or the brightest highlight.
  const std::optional<SliceAnchor>& sliceLine() const { return sliceLine_; }
  void clearSliceLine() { sliceLine_.reset(); }
  // O: the panel opens the Scene section with its path field focused.
  bool takeOpenFocusRequest() { return std::exchange(openFocusRequested_, false); }

  // --- lessons ---------------------------------------------------------------------------------
  // Starts lesson `index` (0-based): its scene and view replace the current ones, which come back
  // when the lesson is left (starting another lesson keeps the scene from before the first). A
  // lesson has its own undo history; leaving it gives the user's back.
  void startLesson(int index);
  void leaveLesson();
  int lesson() const { return lesson_; }  // −1: none
  // In a lesson, `lessonScene` is its scene from now on, where its undo starts (a link's scene).
  void adoptLessonScene(const Scene& lessonScene);

  // --- presentation mode and the lessons' steps (docs/viewer.md "Presentation mode") ----------
  // F11: the loop makes the window fullscreen and the type large; the panel folds to its bar (a
  // click on it or H opens it) and the canvas shows the lesson step's caption.
  bool presenting() const { return presenting_; }
  void setPresenting(bool on);
  int step() const { return lesson_ >= 0 ? step_ : -1; }  // the lesson's step, 0-based; −1: none
  // Lesson `lessonIndex` at step `stepIndex`: the lesson's scene and view with the step's changes
  // (its own undo history, as startLesson).
  void goToStep(int lessonIndex, int stepIndex);
  // PgDn (Space), PgUp (Backspace), Home, End: the steps of all the lessons as one sequence, from
  // lesson 1's first to the last lesson's last; outside a lesson PgDn starts lesson 1 and PgUp
  // does nothing. At either end they stay (a toast says so).
  void nextStep();
  void previousStep();
  void firstStep();
  void lastStep();
  // Esc with nothing else open (no popup, menu, edit or dialog): the toasts go, or with none
  // shown presentation mode ends (docs/viewer.md "Esc and quitting"). Never quits.
  void escapeOutermost();
  // The lights orbit, or the step's N grows: the loop draws on without input.
  bool animating() const { return view.animateLights || growth_.has_value(); }

  // Advances the light orbit by `seconds` when view.animateLights is on. The orbit is a view
  // state: the scene's lights stay where they are (nothing unsaved) and come back when it stops.
  void animate(double seconds);
  // The scene as the frame draws it: the lights turned by the animation while it runs.
  Scene drawnScene() const;

  // --- commands ------------------------------------------------------------------------------
  // What a key or a menu item does (app/state/controls.hpp's table); `light` for SelectLight and
  // SoloLight (0-based; one the scene lacks does nothing).
  void run(Action action, int light = -1);
  // Whether a command's toggle is on (the menus' check marks); nullopt for a plain command.
  std::optional<bool> isOn(Action action) const;
  void resetCamera();
  void resetLights();  // Shift+R: the report's red and blue lights
  void resetAll();     // the built-in default scene and view, one undo step "reset all"; the file name stays
  bool takeScreenshotRequest();
  void requestScreenshot() { screenshotRequested_ = true; }
  // Ctrl+Q, File > Quit and the window's close button ask requestClose() (Esc never does):
  // it quits, or with unsaved changes opens the unsaved-changes dialog first.
  bool quitRequested() const { return quit_; }
  void requestQuit() { quit_ = true; }
  void requestClose();

  // --- undo and redo (app/state/undo_history.hpp) ----------------------------------------------------
  // Called by the loop once a frame, after the input and the panel: a change of the scene that is
  // finished (no drag under way, no widget held: `interacting` false) becomes one undo step.
  void commitChange(bool interacting, double now);
  // Names the change being made (a preset, a rig): its step is called this instead of the part
  // of the scene that changed.
  void nameChange(std::string name) { changeName_ = std::move(name); }
  // Ctrl+Z, Ctrl+Shift+Z / Ctrl+Y: false when there is nothing to take back (or a drag is under way).
  bool undo();
  bool redo();
  const UndoHistory& history() const { return history_; }

  // --- the unsaved-changes dialog and the file commands ------------------------------------------
  // What waits for the dialog's answer: quitting, or opening another file.
  struct PendingAction {
    enum class Kind { Quit, Open } kind = Kind::Quit;
    std::string path;  // Open
    bool operator==(const PendingAction&) const = default;
  };
  enum class DialogAnswer { Save, Discard, Cancel };
  const std::optional<PendingAction>& unsavedDialog() const { return dialog_; }
  // S, D and Esc while the dialog is open, or its buttons. Save saves first (Save As when the scene
  // has no file) and goes on once the save succeeded (saveFailed() drops the action).
  void answerUnsavedDialog(DialogAnswer answer);
  // Opens `path` (dropped on the window, a recent file, the file browser's choice): at once, or
  // through the dialog when there are unsaved changes.
  void requestOpen(const std::string& path);
  // A file dropped on the window: the first item, if it names a local file (app/state/dropped_files.hpp),
  // is opened as requestOpen() does; otherwise a toast says why not.
  void openDropped(const DropEvent& drop);
  // What the panel is asked to do with files (it shows the outcome): Ctrl+S, Ctrl+Shift+S, Ctrl+O,
  // a requested open.
  // What a save writes (docs/viewer.md "Your scene and the lessons"): the user's own scene, or in a lesson a
  // copy of the lesson's scene under a new name (never over the user's file).
  enum class SaveTarget { UserScene, LessonCopy };
  struct FileRequest {
    enum class Kind { Save, SaveAs, Browse, Open } kind = Kind::Save;
    std::string path;  // Open
    SaveTarget target = SaveTarget::UserScene;
  };
  std::optional<FileRequest> takeFileRequest() { return std::exchange(fileRequest_, std::nullopt); }
  void requestFile(FileRequest request) { fileRequest_ = std::move(request); }
  // Ctrl+S / File > Save (`saveAs` false) and Ctrl+Shift+S / Save As (true): the user's scene
  // (Save As when it has no file), or in a lesson a copy of the lesson's scene (always Save As).
  void requestSave(bool saveAs);
  // A save (or Save As) failed or was cancelled: an action waiting for it does not happen.
  void saveFailed() { afterSave_.reset(); }
  // Ctrl+= / Ctrl+- / Ctrl+0: the UI scale steps asked for since the last call (+1 bigger, −1
  // smaller; `reset`: from 100 %), several presses between two frames adding up.
  struct UiScaleRequest {
    bool reset = false;
    int steps = 0;
  };
  std::optional<UiScaleRequest> takeUiScaleRequest() { return std::exchange(uiScaleRequest_, std::nullopt); }
  void requestUiScale(int step);  // 0: back to 100 %

  // Notifications in the window's corner (app/state/toasts.hpp).
  Toasts toasts;
  // The Your equation section's draft, problems and watchdog (app/state/equation_editor.hpp).
  EquationEditor equation;

  // Everything of this state that what is on screen depends on: the loop draws again when it
  // differs from what the last frame showed, so no edit has to remember to ask for a redraw.
  struct Snapshot {
    Scene scene;
    ViewOptions view;
    int selected;
    std::optional<ProbeAnchor> probe;
    std::optional<SliceAnchor> slice;
    std::string notice, title;
    int lesson;
    PanelMode panel;
    // What the panel's menus, the dialog and the toasts show.
    std::optional<PendingAction> dialog;
    std::size_t undoSteps = 0, redoSteps = 0;
    Toasts toasts;
    double lightOrbit = 0;
    bool presenting = false;
    int step = -1;
    EquationEditor equation;
    bool operator==(const Snapshot&) const = default;
  };
  Snapshot snapshot() const;

  // --- the scene file --------------------------------------------------------------------------
  const std::string& scenePath() const { return scenePath_; }
  // The user's own scene: in a lesson the one from before it, which leaving the lesson brings back.
  // The scene file, the unsaved mark and the unsaved-changes dialog's Save are about this one.
  const Scene& userScene() const { return lesson_ >= 0 ? beforeLesson_ : scene; }
  // The user's scene differs from its file in what a user calls their work: the camera and the
  // shading mode (G/P/F) are the view, saved with the scene but not marking it unsaved.
  bool unsaved() const { return !sameWork(userScene(), saved_); }
  static bool sameWork(const Scene& a, const Scene& b);
  // After a successful load or save of the user's scene: `path` is now its file, nothing unsaved.
  void setSaved(const std::string& path);
  // After a lesson's copy was saved to `path`: a recent file; the user's scene and file stay.
  void savedLessonCopy(const std::string& path) { addRecentFile(path); }
  void loaded(Scene newScene, const std::string& path);
  // Opens a scene file: on success it replaces the scene (as loaded()); on failure the scene,
  // its file name and its unsaved mark stay as they were and the one-line error is returned
  // (FILE: FIELD: what is allowed), for the panel to show.
  std::optional<std::string> openFile(const std::string& path);
  // "eggshade - NAME" with " *" when there are unsaved changes; NAME is the file's name or
  // "default scene".
  std::string windowTitle() const;

  // Most recent first, no duplicates, at most kMaxRecent; absolute paths (a relative one is made
  // absolute against the working directory when added, so the list works from anywhere).
  static constexpr std::size_t kMaxRecent = 8;
  const std::vector<std::string>& recentFiles() const { return recent_; }
  void setRecentFiles(std::vector<std::string> files);
  void addRecentFile(const std::string& path);

  // The last warning (a log that cannot be written...): shown as a toast, without moving the panel.
  const std::string& notice() const { return notice_; }
  void setNotice(std::string text);

 private:
  enum class Drag { None, Orbit, Light, Divider, Slice, Ignored };
  // The plan the frame draws with this state and the framebuffer pixel under window point (x, y).
  bool framebufferPoint(double x, double y, FramePlan& plan, int& px, int& py) const;
  void moveSliceEnd(double x, double y);
  void onDialogKey(const KeyEvent& e);  // while the unsaved-changes dialog is open
  void perform(const PendingAction& action);
  void afterHistoryJump(const Scene& scene);
  void advanceGrowth(double seconds);  // the step's N growing (app/state/presentation.cpp)
  int grownSubdivisions() const;       // the N it has reached: an even number
  Drag drag_ = Drag::None;
  // A drag's angles before rounding: the scene gets them rounded to what the sliders show
  // (controls::kAngleDecimals), and the rounding never accumulates.
  double dragAzimuth_ = 0, dragElevation_ = 0;
  MouseButton dragButton_ = MouseButton::Left;
  bool grabbed_ = false;  // the light drag is a grabbed marker's
  MarkerPlacer markerPlacer_;
  double lastX_ = 0, lastY_ = 0;
  double windowWidth_ = 1, windowHeight_ = 1;
  double screenScale_ = 1;
  // Too small for the whole panel (in the panel's units).
  bool smallWindow() const {
    return windowWidth_ / screenScale_ < controls::kPanelMinWindowWidth ||
           windowHeight_ / screenScale_ < controls::kPanelMinWindowHeight;
  }
  // The panel is its bar until opened (a small window, presenting), and H folds it again.
  bool panelFolds() const { return smallWindow() || presenting_; }
  int framebufferWidth_ = 0, framebufferHeight_ = 0;  // 0: as the window, a pixel a point
  double sceneX_ = 0, sceneY_ = 0, sceneWidth_ = 1, sceneHeight_ = 1;
  bool sceneAreaSet_ = false;
  bool panelExpanded_ = false;  // in a small window: the bar was opened
  Layout layoutBeforeDifference_ = Layout::Single;
  int lesson_ = -1;
  Scene beforeLesson_;
  ViewOptions viewBeforeLesson_;
  std::optional<UndoHistory> historyBeforeLesson_;  // the user's steps, back when the lesson is left
  int selected_ = 0;
  bool screenshotRequested_ = false;
  bool quit_ = false;
  bool openFocusRequested_ = false;
  std::optional<ProbeRequest> probeRequest_;
  std::optional<ProbeAnchor> probe_;
  std::optional<SliceAnchor> sliceLine_;
  std::string scenePath_;
  Scene saved_;
  std::vector<std::string> recent_;
  std::string notice_;
  UndoHistory history_;
  std::string changeName_;
  bool scrolled_ = false;  // wheel steps since the last commit (they merge into one step)
  std::optional<PendingAction> dialog_, afterSave_;
  std::optional<FileRequest> fileRequest_;
  std::optional<UiScaleRequest> uiScaleRequest_;
  double lightOrbit_ = 0;  // degrees the animation has turned the lights (a view state)
  bool presenting_ = false;
  int step_ = 0;  // in a lesson
  // A step's N growing from `from` to the scene's subdivisions (a view: the drawn scene's N).
  struct Growth {
    int from = 4, to = 64;
    double seconds = 1, elapsed = 0;
  };
  std::optional<Growth> growth_;
};

// Wraps an angle into [−180, 180): azimuths are any angle, this keeps the sliders readable.
double wrapDegrees(double degrees);
// The UI scale settings Ctrl+= and Ctrl+- step through (docs/viewer.md), 75 % to 300 %.
inline constexpr float kUiScales[] = {0.75f, 0.875f, 1.0f, 1.25f, 1.5f, 1.75f, 2.0f, 2.5f, 3.0f};
// The setting `step` steps from `current` (+1 bigger, −1 smaller, 0: back to 1), kept in range.
float steppedUiScale(float current, int step);
// The UI scale setting presentation mode starts at on a monitor `heightPixels` high (its video
// mode) and `heightMm` tall (0: unknown, as under Xvfb), for text `textPixels` high at scale 1 and
// content scale `contentScale` (docs/viewer.md "Presentation mode"): text about 1/60 of the
// screen's height (18 pixels at 1080 lines: the rule where the size is unknown), at least 4.5 mm
// where the size is known (a small screen is looked at from as far), at most 1/30 of the height;
// the nearest of kUiScales, at least 100 %.
float presentationUiScale(int heightPixels, int heightMm, float contentScale, float textPixels);

// `value` rounded to `decimals` places, as the nearest double to that decimal (so a scene file
// says 12.3, not 12.300000000000011), never −0.
double roundToDecimals(double value, int decimals);

}  // namespace eggshade
