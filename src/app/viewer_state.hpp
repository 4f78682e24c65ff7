// The viewer's state and its pure logic: input events to camera and light changes, view options,
// the scene file's name and unsaved mark, redraw tracking. No GL, no GLFW: unit-tested alone.
#pragma once

#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/scene.hpp"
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
}  // namespace controls

// Which parts of the lighting equation are drawn: the same bits as the renderer's TermMask and
// `--terms` (ambient includes emission and the global ambient).
namespace terms {
inline constexpr int kAmbient = 1, kDiffuse = 2, kSpecular = 4, kAll = 7;
}  // namespace terms
// "all", "ambient", "diffuse", "specular" (or "custom" for any other mask).
const char* termsName(int mask);

// What is shown besides the scene itself; not saved in scene files.
struct ViewOptions {
  int terms = terms::kAll;
  bool normalsView = false;  // the egg coloured by its shading normal (RGB = N*0.5+0.5)
  int solo = -1;             // index of the one light drawn, −1: all enabled lights
  bool probeMode = false;    // a plain left click probes (Ctrl+click always does)
  bool wireframe = false;
  bool normals = false;
  bool lightMarkers = true;
  bool compare = false;  // split view: compareLeft | compareRight
  Shading compareLeft = Shading::Gouraud;
  Shading compareRight = Shading::Phong;
  double split = 0.5;  // divider position, share of the width from the left
  bool panelVisible = true;
  bool animateLights = false;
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
};

// Window coordinates → the framebuffer pixel under them, counted from the top-left (a HiDPI
// framebuffer has more pixels than the window has points). False outside the framebuffer.
bool framebufferPixel(double x, double y, double windowWidth, double windowHeight, int framebufferWidth,
                      int framebufferHeight, int& px, int& py);

// The scene as drawn: a copy in which every light but `solo` is disabled (solo < 0 or out of
// range: the scene unchanged). The user's scene is never edited, so its unsaved mark stays.
Scene soloScene(const Scene& scene, int solo);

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
  // Window size in screen coordinates, for the divider's position.
  void setWindowSize(double width, double height);
  bool dragging() const { return drag_ != Drag::None && drag_ != Drag::Ignored; }
  // True while the pointer is over (or dragging) the split divider: the cursor shape changes.
  bool overDivider(double x) const;
  double dividerX() const { return view.split * windowWidth_; }

  // --- lights --------------------------------------------------------------------------------
  int selectedLight() const { return selected_; }  // −1 when there are no lights
  void selectLight(int index);
  bool addLight();  // false at kMaxLights
  void removeLight(int index);
  // Shows only light `index` (again: all lights); ignored for a light that does not exist.
  void toggleSolo(int index);
  // The scene the renderer draws: with the solo applied.
  Scene drawnScene() const { return soloScene(scene, view.solo); }

  // --- view modes ----------------------------------------------------------------------------
  void cycleTerms();  // all → ambient → diffuse → specular → all
  // The framebuffer column where the split view's right half starts (the renderer and the
  // probe must agree on it).
  int splitPixel(int framebufferWidth) const;
  // The shading that framebuffer column shows: one of the split view's halves, or the scene's.
  Shading shadingAtPixel(int px, int framebufferWidth) const;

  // --- lighting probe ------------------------------------------------------------------------
  // The latest probe click since the last call (Ctrl+left click, or a left click in probe mode).
  std::optional<ProbeRequest> takeProbeRequest() { return std::exchange(probeRequest_, std::nullopt); }
  const std::optional<ProbeAnchor>& probe() const { return probe_; }
  void setProbe(const ProbeAnchor& anchor) {
    probe_ = anchor;
    redraw_ = true;
  }
  void clearProbe() {
    probe_.reset();
    redraw_ = true;
  }
  // O: the panel opens the Scene section with its path field focused.
  bool takeOpenFocusRequest() { return std::exchange(openFocusRequested_, false); }

  // Advances the light orbit by `seconds` when view.animateLights is on.
  void animate(double seconds);

  // --- commands ------------------------------------------------------------------------------
  void resetCamera();
  void resetAll();  // the built-in default scene and view; the file name stays
  bool takeScreenshotRequest();
  void requestScreenshot() {
    screenshotRequested_ = true;
    redraw_ = true;
  }
  // Esc quits; with unsaved changes only a second Esc does (the first puts a notice up).
  bool quitRequested() const { return quit_; }
  void requestQuit() { quit_ = true; }

  // --- redraw tracking: any change to what is drawn sets it; the loop clears it after drawing --
  void markChanged() { redraw_ = true; }
  bool needsRedraw() const { return redraw_ || view.animateLights; }
  void clearRedraw() { redraw_ = false; }

  // --- the scene file --------------------------------------------------------------------------
  const std::string& scenePath() const { return scenePath_; }
  bool unsaved() const { return scene != saved_; }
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
  void setNotice(std::string text) {
    notice_ = std::move(text);
    redraw_ = true;
  }

 private:
  enum class Drag { None, Orbit, Light, Divider, Ignored };
  Drag drag_ = Drag::None;
  MouseButton dragButton_ = MouseButton::Left;
  double lastX_ = 0, lastY_ = 0;
  double windowWidth_ = 1, windowHeight_ = 1;
  int selected_ = 0;
  bool redraw_ = true;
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

// --- bringing edited values into the contract's ranges (CONTRACT 3, scene.hpp limits) ---------
// Each returns a message saying what it changed, or nothing when the value was already allowed;
// the panel shows the message, so a typed value is never clamped silently.
std::optional<std::string> enforceRange(const std::string& field, double& value, double lo, double hi);
std::optional<std::string> enforceAtLeast(const std::string& field, double& value, double lo);
std::optional<std::string> enforceFinite(const std::string& field, double& value, double fallback);
std::optional<std::string> enforceColour(const std::string& field, Colour& colour);
// Even, 4–2048; an odd value is rounded up to the next even one.
std::optional<std::string> enforceSubdivisions(int& n);
// Coefficients 0 to 1e6 and not all below 1e-12 (README, "Robustness rules"): an edit that
// makes them all zero (or that small) is undone (back to `before`).
std::optional<std::string> enforceAttenuation(const std::string& field, Attenuation& value,
                                              const Attenuation& before);
// Every field of the scene, for a scene that did not come through the panel's widgets.
std::vector<std::string> enforceScene(Scene& scene);

// Wraps an angle into [−180, 180): azimuths are any angle, this keeps the sliders readable.
double wrapDegrees(double degrees);

}  // namespace eggshade
