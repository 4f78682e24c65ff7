// Input to scene changes, selection, the unsaved mark and the checks of typed values.
#include "app/state/viewer_state.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <type_traits>
#include <utility>
#include <variant>

#include "app/state/messages.hpp"
#include "core/egg.hpp"
#include "core/scene_json.hpp"

namespace eggshade {
namespace {

// `path` made absolute against the working directory and normalised ("a/../b" is "b").
std::string absolutePath(const std::string& path) {
  std::error_code error;
  const std::filesystem::path p = std::filesystem::absolute(path, error);
  return error ? path : p.lexically_normal().string();
}

std::string baseName(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

ViewerState::ViewerState(Scene s, std::string path)
    : scene(std::move(s)), scenePath_(std::move(path)), saved_(scene), history_(scene) {
  selected_ = scene.lights.empty() ? -1 : 0;
}

void ViewerState::handle(const InputEvent& event, bool mouseCaptured, bool keyboardCaptured, int marker) {
  std::visit(
      [&](const auto& e) {
        using T = std::decay_t<decltype(e)>;
        if constexpr (std::is_same_v<T, MouseButtonEvent>)
          onMouseButton(e, mouseCaptured, marker);
        else if constexpr (std::is_same_v<T, CursorEvent>)
          onCursor(e);
        else if constexpr (std::is_same_v<T, ScrollEvent>)
          onScroll(e, mouseCaptured);
        else if constexpr (std::is_same_v<T, KeyEvent>)
          onKey(e, keyboardCaptured);
        else if constexpr (std::is_same_v<T, CloseEvent>)
          requestClose();  // the close button asks as Ctrl+Q does
        else if constexpr (std::is_same_v<T, DropEvent>)
          openDropped(e);
        // A ResizeEvent changes nothing here: the loop reads the new sizes.
      },
      event);
}

void ViewerState::setWindowSize(double width, double height) {
  windowWidth_ = std::max(1.0, width);
  windowHeight_ = std::max(1.0, height);
  if (!sceneAreaSet_) sceneWidth_ = windowWidth_, sceneHeight_ = windowHeight_;
  if (!smallWindow()) panelExpanded_ = false;  // folded again next time the window gets small
}

ViewerState::PanelMode ViewerState::panelMode() const {
  if (!view.panelVisible) return PanelMode::Hidden;
  // Presenting too, the panel is its bar until opened (a click on it, or H).
  if (panelFolds() && !panelExpanded_) return PanelMode::Bar;
  return smallWindow() && windowHeight_ > windowWidth_ ? PanelMode::Sheet : PanelMode::Whole;
}

void ViewerState::setSceneArea(double x, double y, double width, double height) {
  sceneX_ = x, sceneY_ = y;
  sceneWidth_ = std::max(1.0, width), sceneHeight_ = std::max(1.0, height);
  sceneAreaSet_ = true;
}

bool ViewerState::overDivider(double x) const {
  return view.comparison.layout == Layout::Wipe && std::abs(x - dividerX()) <= controls::kDividerGrabPoints;
}

bool ViewerState::framebufferPoint(double x, double y, FramePlan& plan, int& px, int& py) const {
  const int width = framebufferWidth_ > 0 ? framebufferWidth_ : static_cast<int>(std::lround(windowWidth_));
  const int height =
      framebufferHeight_ > 0 ? framebufferHeight_ : static_cast<int>(std::lround(windowHeight_));
  if (!framebufferPixel(x, y, windowWidth_, windowHeight_, width, height, px, py)) return false;
  // The plan the frame draws with this state: where each egg is, whatever the layout decided.
  plan = planFrame(drawnScene(), frameOptions(width, height), width, height);
  return true;
}

int ViewerState::sideAt(double x, double y) const {
  FramePlan plan;
  int px = 0, py = 0;
  if (!comparing() || !framebufferPoint(x, y, plan, px, py)) return -1;
  const ViewRegion* region = plan.regionAt(px, py);
  if (plan.regions.size() != 2 || !region || !region->shows(px, py)) return -1;
  return static_cast<int>(region - plan.regions.data());
}

// The end of the slice's line being drawn follows the pointer, kept inside its egg's viewport.
void ViewerState::moveSliceEnd(double x, double y) {
  FramePlan plan;
  int px = 0, py = 0;
  if (!sliceLine_ || !framebufferPoint(x, y, plan, px, py) || sliceLine_->region >= plan.regions.size())
    return;
  const PixelRect& v = plan.regions[sliceLine_->region].viewport;
  if (v.width <= 0 || v.height <= 0) return;
  sliceLine_->to = glm::clamp(glm::dvec2((px - v.x + 0.5) / v.width, (py - v.y + 0.5) / v.height), 0.0, 1.0);
}

void ViewerState::setShading(Shading shading) {
  if (!comparing()) {
    scene.shading = shading;
    return;
  }
  const int side = sideAt(lastX_, lastY_);
  // A side keeps its own specular model (lesson 6 compares two).
  if (side != 1) view.comparison.left.shading = sideOf(shading);
  if (side != 0) view.comparison.right.shading = sideOf(shading);
}

void ViewerState::toggleLayout(Layout layout) {
  if (layout == Layout::Difference) {
    if (view.comparison.layout == Layout::Difference) {
      view.comparison.layout = layoutBeforeDifference_;
    } else {
      layoutBeforeDifference_ = view.comparison.layout;
      view.comparison.layout = Layout::Difference;
    }
    return;
  }
  view.comparison.layout = view.comparison.layout == layout ? Layout::Single : layout;
}

void ViewerState::onMouseButton(const MouseButtonEvent& e, bool captured, int marker) {
  if (!e.pressed) {
    // Any release ends the drag that its button started, wherever the pointer is now.
    if (drag_ != Drag::None && e.button == dragButton_) {
      // A click without a drag: the row through the point, across its egg's view.
      if (drag_ == Drag::Slice && sliceLine_ && glm::length(sliceLine_->to - sliceLine_->from) < 1e-3)
        sliceLine_->from.x = 0, sliceLine_->to.x = 1;
      drag_ = Drag::None;
    }
    return;
  }
  if (drag_ != Drag::None) return;  // a second button during a drag changes nothing
  dragButton_ = e.button;
  lastX_ = e.x;
  lastY_ = e.y;
  // Decided once, at the press: a press on the panel never becomes an orbit, even when the
  // pointer later leaves the panel.
  if (captured)
    drag_ = Drag::Ignored;
  else if (e.button == MouseButton::Left && (e.mods.shift || view.sliceTool) && !e.mods.ctrl &&
           !overDivider(e.x)) {
    // The slice's line starts on the egg under the press (elsewhere the press does nothing).
    FramePlan plan;
    int px = 0, py = 0;
    std::size_t region = 0;
    const auto share =
        framebufferPoint(e.x, e.y, plan, px, py) ? viewportShare(plan, px, py, region) : std::nullopt;
    if (share) {
      sliceLine_ = SliceAnchor{*share, *share, region};
      view.slice = true;
      drag_ = Drag::Slice;
    } else {
      drag_ = Drag::Ignored;
    }
  } else if (e.button == MouseButton::Left && (e.mods.ctrl || view.probeMode) && !overDivider(e.x)) {
    // A probe click picks a point; it is not the start of an orbit.
    probeRequest_ = ProbeRequest{e.x, e.y};
    drag_ = Drag::Ignored;
  } else if (e.button == MouseButton::Left && overDivider(e.x))
    drag_ = Drag::Divider;
  else if ((e.button == MouseButton::Left && marker >= 0 && marker < int(scene.lights.size())) ||
           (e.button == MouseButton::Right && selected_ >= 0)) {
    // A right drag moves the selected light; a left press on a light's marker grabs that one.
    if (e.button == MouseButton::Left) selected_ = marker;
    drag_ = Drag::Light;
    grabbed_ = e.button == MouseButton::Left;
    const Light& l = scene.lights[static_cast<std::size_t>(selected_)];
    dragAzimuth_ = l.azimuth, dragElevation_ = l.elevation;
  } else if (e.button == MouseButton::Left) {
    drag_ = Drag::Orbit;
    dragAzimuth_ = scene.camera.azimuth, dragElevation_ = scene.camera.elevation;
  } else
    drag_ = Drag::Ignored;
}

void ViewerState::onCursor(const CursorEvent& e) {
  const double dx = e.x - lastX_, dy = e.y - lastY_;
  lastX_ = e.x;
  lastY_ = e.y;
  switch (drag_) {
    case Drag::Orbit: {
      // Dragging right turns the egg to the right (the camera goes left); dragging down shows
      // more of its top (the camera goes up), as a grabbed object would move.
      Camera& c = scene.camera;
      dragAzimuth_ = wrapDegrees(dragAzimuth_ - dx * controls::kOrbitDegreesPerPoint);
      dragElevation_ = std::clamp(dragElevation_ + dy * controls::kOrbitDegreesPerPoint,
                                  rules::kCameraElevation.min, rules::kCameraElevation.max);
      c.azimuth = roundToDecimals(dragAzimuth_, controls::kAngleDecimals);
      c.elevation = roundToDecimals(dragElevation_, controls::kAngleDecimals);
      break;
    }
    case Drag::Light: {
      Light& l = scene.lights[static_cast<std::size_t>(selected_)];
      if (grabbed_) {  // a grabbed marker: where the placer (through the camera) says it shows here
        const auto angles = markerPlacer_ ? markerPlacer_(selected_, e.x, e.y) : std::nullopt;
        if (!angles) break;
        dragAzimuth_ = angles->x, dragElevation_ = angles->y;
      } else {  // the light follows the pointer on screen when it is in front of the camera
        dragAzimuth_ += dx * controls::kLightDegreesPerPoint,
            dragElevation_ -= dy * controls::kLightDegreesPerPoint;
      }
      dragAzimuth_ = wrapDegrees(dragAzimuth_);
      dragElevation_ = std::clamp(dragElevation_, rules::kLightElevation.min, rules::kLightElevation.max);
      l.azimuth = roundToDecimals(dragAzimuth_, controls::kAngleDecimals);
      l.elevation = roundToDecimals(dragElevation_, controls::kAngleDecimals);
      break;
    }
    case Drag::Divider:
      view.split = std::clamp((e.x - sceneX_) / sceneWidth_, controls::kSplitMin, controls::kSplitMax);
      break;
    case Drag::Slice: moveSliceEnd(e.x, e.y); break;
    case Drag::None:
    case Drag::Ignored: break;
  }
}

void ViewerState::onScroll(const ScrollEvent& e, bool captured) {
  if (captured || e.dy == 0) return;
  const double factor = std::pow(controls::kZoomPerNotch, e.dy);  // wheel away: closer
  const int decimals = controls::kDistanceDecimals;
  if (e.mods.ctrl) {
    if (selected_ < 0) return;
    Light& l = scene.lights[static_cast<std::size_t>(selected_)];
    l.distance = roundToDecimals(
        std::clamp(l.distance * factor, controls::kLightDistanceMin, controls::kLightDistanceMax), decimals);
  } else {
    Camera& c = scene.camera;
    c.distance = roundToDecimals(
        std::clamp(c.distance * factor, rules::kCameraDistance.min, rules::kCameraDistance.max), decimals);
  }
  scrolled_ = true;
}

void ViewerState::onKey(const KeyEvent& e, bool captured) {
  if (captured) return;
  if (dialog_) return onDialogKey(e);  // the dialog takes every key until it is answered
  if (e.key == Key::Escape) {
    // The loop has already given Esc to an open popup, menu or text edit (the innermost first).
    // What is left open are the toasts: Esc dismisses them. It never quits (docs/viewer.md
    // "Esc and quitting"): a student pressing it to get rid of a message must not lose the session.
    if (!e.repeat) escapeOutermost();
    return;
  }
  // Every other key is the controls table's (app/state/controls.hpp).
  if (const std::optional<KeyAction> k = actionForKey(e, presenting_)) run(k->command, k->light);
}

void ViewerState::selectLight(int index) {
  if (index < 0 || index >= static_cast<int>(scene.lights.size())) return;
  selected_ = index;
}

bool ViewerState::addLight() {
  if (static_cast<int>(scene.lights.size()) >= kMaxLights) return false;
  const int index = static_cast<int>(scene.lights.size());
  Light light = defaultLight(index);
  // Spread new lights around the egg instead of stacking them on the first two.
  light.azimuth = wrapDegrees(-45 + 90.0 * index + (index >= 4 ? 45 : 0));
  scene.lights.push_back(light);
  selected_ = index;
  return true;
}

void ViewerState::toggleSolo(int index) {
  if (index < 0 || index >= static_cast<int>(scene.lights.size())) return;
  view.solo = view.solo == index ? -1 : index;
}

void ViewerState::cycleTerms() { view.comparison.terms = nextTerms(view.comparison.terms); }

FrameOptions ViewerState::frameOptions(int framebufferWidth, int framebufferHeight) const {
  FrameOptions o;
  o.comparison = view.comparison;
  o.surface = view.normalsView ? SurfaceView::Normals : SurfaceView::Lit;
  o.solo = view.solo;
  o.wipeSplit = view.split;
  o.equationSuspended = equation.suspended;
  if (sceneAreaSet_) {
    // Window points to framebuffer pixels (a HiDPI framebuffer has more of them), rounded inwards.
    const double sx = framebufferWidth / windowWidth_, sy = framebufferHeight / windowHeight_;
    const int x0 = std::clamp(static_cast<int>(std::ceil(sceneX_ * sx)), 0, framebufferWidth);
    const int y0 = std::clamp(static_cast<int>(std::ceil(sceneY_ * sy)), 0, framebufferHeight);
    const int x1 =
        std::clamp(static_cast<int>(std::floor((sceneX_ + sceneWidth_) * sx)), x0, framebufferWidth);
    const int y1 =
        std::clamp(static_cast<int>(std::floor((sceneY_ + sceneHeight_) * sy)), y0, framebufferHeight);
    o.sceneArea = {x0, y0, x1 - x0, y1 - y0};
  }
  return o;
}

ViewerState::Snapshot ViewerState::snapshot() const {
  return {scene,
          view,
          selected_,
          probe_,
          sliceLine_,
          notice_,
          windowTitle(),
          lesson_,
          panelMode(),
          dialog_,
          history_.undoCount(),
          history_.redoCount(),
          toasts,
          view.animateLights ? lightOrbit_ : 0.0,
          presenting_,
          step(),
          equation};
}

void ViewerState::removeLight(int index) {
  if (index < 0 || index >= static_cast<int>(scene.lights.size())) return;
  scene.lights.erase(scene.lights.begin() + index);
  // The solo follows its light; soloing a removed light ends the solo.
  if (view.solo == index)
    view.solo = -1;
  else if (view.solo > index)
    --view.solo;
  const int count = static_cast<int>(scene.lights.size());
  if (selected_ >= count) selected_ = count - 1;
  if (drag_ == Drag::Light) drag_ = Drag::Ignored;
}

void ViewerState::animate(double seconds) {
  advanceGrowth(seconds);
  if (!view.animateLights) lightOrbit_ = 0;  // stopped: the lights are back where they were
  if (!view.animateLights || seconds <= 0) return;
  lightOrbit_ = wrapDegrees(lightOrbit_ + controls::kAnimationDegreesPerSecond * seconds);
}

void ViewerState::resetCamera() { scene.camera = Camera{}; }

void ViewerState::resetAll() {
  const Language language = view.language;
  scene = defaultScene();
  view = ViewOptions{};
  view.language = language;
  lesson_ = -1;
  // Out of a lesson, the reset is a step of the user's own history.
  if (historyBeforeLesson_) history_ = *std::exchange(historyBeforeLesson_, std::nullopt);
  probe_.reset();
  probeRequest_.reset();
  selected_ = 0;
  drag_ = Drag::None;
  nameChange(tr("reset all"));  // Edit > Undo says what it takes back, wherever the reset was asked
}

bool ViewerState::takeScreenshotRequest() { return std::exchange(screenshotRequested_, false); }

bool ViewerState::sameWork(const Scene& a, const Scene& b) {
  Scene viewless = a;
  viewless.camera = b.camera;
  viewless.shading = b.shading;
  return viewless == b;
}

void ViewerState::setSaved(const std::string& path) {
  scenePath_ = path;
  saved_ = userScene();
  addRecentFile(path);
  // "Save" in the unsaved-changes dialog: what waited for the save goes ahead now.
  if (auto action = std::exchange(afterSave_, std::nullopt)) perform(*action);
}

void ViewerState::loaded(Scene newScene, const std::string& path) {
  lesson_ = -1;  // an opened file ends the lesson: the file's scene is what the user asked for
  historyBeforeLesson_.reset();
  scene = std::move(newScene);
  selected_ = scene.lights.empty() ? -1 : 0;
  // Another egg: the solo's light and the probed point belonged to the old scene.
  view.solo = -1;
  probe_.reset();
  drag_ = Drag::None;
  history_.reset(scene);  // another document: its own history
  changeName_.clear();
  setSaved(path);
}

std::optional<std::string> ViewerState::openFile(const std::string& path) {
  Scene next;
  try {
    next = loadSceneFile(path);  // parsed and validated in full before anything is replaced
  } catch (const std::exception& e) {
    return std::string(e.what());
  }
  loaded(std::move(next), path);
  return std::nullopt;
}

std::string ViewerState::windowTitle() const {
  std::string title = "eggshade - " +
                      (scenePath_.empty() ? std::string("default scene") : baseName(scenePath_)) +
                      (unsaved() ? " *" : "");
  if (lesson_ >= 0)
    title +=
        " - lesson " + std::to_string(lesson_ + 1) + ": " + eggshade::lesson(lesson_).title.in(view.language);
  return title;
}

void ViewerState::setRecentFiles(std::vector<std::string> files) {
  recent_.clear();
  for (auto it = files.rbegin(); it != files.rend(); ++it) addRecentFile(*it);
}

void ViewerState::addRecentFile(const std::string& relativeOrAbsolute) {
  if (relativeOrAbsolute.empty()) return;
  const std::string path = absolutePath(relativeOrAbsolute);
  recent_.erase(std::remove(recent_.begin(), recent_.end(), path), recent_.end());
  recent_.insert(recent_.begin(), path);
  if (recent_.size() > kMaxRecent) recent_.resize(kMaxRecent);
}

bool framebufferPixel(double x, double y, double windowWidth, double windowHeight, int framebufferWidth,
                      int framebufferHeight, int& px, int& py) {
  if (!(windowWidth > 0) || !(windowHeight > 0) || framebufferWidth <= 0 || framebufferHeight <= 0)
    return false;
  if (!(x >= 0 && x < windowWidth && y >= 0 && y < windowHeight)) return false;
  px = std::min(framebufferWidth - 1, static_cast<int>(std::floor(x * framebufferWidth / windowWidth)));
  py = std::min(framebufferHeight - 1, static_cast<int>(std::floor(y * framebufferHeight / windowHeight)));
  return true;
}

double wrapDegrees(double degrees) {
  if (!std::isfinite(degrees)) return 0;
  double a = std::fmod(degrees + 180.0, 360.0);
  if (a < 0) a += 360.0;
  return a - 180.0;
}

}  // namespace eggshade
