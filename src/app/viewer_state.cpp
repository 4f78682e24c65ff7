// Input to scene changes, selection, dirty tracking and range enforcement for the viewer.
#include "app/viewer_state.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <type_traits>
#include <utility>
#include <variant>

#include "core/egg.hpp"
#include "core/scene_json.hpp"

namespace eggshade {
namespace {

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

std::string baseName(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

ViewerState::ViewerState(Scene s, std::string path)
    : scene(std::move(s)), scenePath_(std::move(path)), saved_(scene) {
  selected_ = scene.lights.empty() ? -1 : 0;
}

void ViewerState::handle(const InputEvent& event, bool mouseCaptured, bool keyboardCaptured) {
  std::visit(
      [&](const auto& e) {
        using T = std::decay_t<decltype(e)>;
        if constexpr (std::is_same_v<T, MouseButtonEvent>)
          onMouseButton(e, mouseCaptured);
        else if constexpr (std::is_same_v<T, CursorEvent>)
          onCursor(e);
        else if constexpr (std::is_same_v<T, ScrollEvent>)
          onScroll(e, mouseCaptured);
        else if constexpr (std::is_same_v<T, KeyEvent>)
          onKey(e, keyboardCaptured);
        else if constexpr (std::is_same_v<T, ResizeEvent>)
          redraw_ = true;
        else if constexpr (std::is_same_v<T, CloseEvent>)
          quit_ = true;
      },
      event);
}

void ViewerState::setWindowSize(double width, double height) {
  windowWidth_ = std::max(1.0, width);
  windowHeight_ = std::max(1.0, height);
}

bool ViewerState::overDivider(double x) const {
  return view.compare && std::abs(x - dividerX()) <= controls::kDividerGrabPoints;
}

void ViewerState::onMouseButton(const MouseButtonEvent& e, bool captured) {
  if (!e.pressed) {
    // Any release ends the drag that its button started, wherever the pointer is now.
    if (drag_ != Drag::None && e.button == dragButton_) drag_ = Drag::None;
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
  else if (e.button == MouseButton::Left && (e.mods.ctrl || view.probeMode) && !overDivider(e.x)) {
    // A probe click picks a point; it is not the start of an orbit.
    probeRequest_ = ProbeRequest{e.x, e.y};
    drag_ = Drag::Ignored;
    redraw_ = true;
  } else if (e.button == MouseButton::Left && overDivider(e.x))
    drag_ = Drag::Divider;
  else if (e.button == MouseButton::Left)
    drag_ = Drag::Orbit;
  else if (e.button == MouseButton::Right && selected_ >= 0)
    drag_ = Drag::Light;
  else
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
      c.azimuth = wrapDegrees(c.azimuth - dx * controls::kOrbitDegreesPerPoint);
      c.elevation = std::clamp(c.elevation + dy * controls::kOrbitDegreesPerPoint,
                               -limits::kCameraElevationMax, limits::kCameraElevationMax);
      redraw_ = true;
      break;
    }
    case Drag::Light: {
      // The light follows the pointer on screen when it is in front of the camera.
      Light& l = scene.lights[static_cast<std::size_t>(selected_)];
      l.azimuth = wrapDegrees(l.azimuth + dx * controls::kLightDegreesPerPoint);
      l.elevation = std::clamp(l.elevation - dy * controls::kLightDegreesPerPoint,
                               -limits::kLightElevationMax, limits::kLightElevationMax);
      redraw_ = true;
      break;
    }
    case Drag::Divider:
      view.split = std::clamp(e.x / windowWidth_, controls::kSplitMin, controls::kSplitMax);
      redraw_ = true;
      break;
    case Drag::None:
    case Drag::Ignored: break;
  }
}

void ViewerState::onScroll(const ScrollEvent& e, bool captured) {
  if (captured || e.dy == 0) return;
  const double factor = std::pow(controls::kZoomPerNotch, e.dy);  // wheel away: closer
  if (e.mods.ctrl) {
    if (selected_ < 0) return;
    Light& l = scene.lights[static_cast<std::size_t>(selected_)];
    l.distance = std::clamp(l.distance * factor, controls::kLightDistanceMin, controls::kLightDistanceMax);
  } else {
    Camera& c = scene.camera;
    c.distance = std::clamp(c.distance * factor, limits::kCameraDistanceMin, limits::kCameraDistanceMax);
  }
  redraw_ = true;
}

void ViewerState::onKey(const KeyEvent& e, bool captured) {
  if (captured) return;
  if (e.key == Key::Escape) {
    // Unsaved edits are not thrown away by one key press: the first Esc says so, a second quits.
    if (unsaved() && !quitWarned_) {
      quitWarned_ = true;
      setNotice("unsaved changes: press Esc again to quit without saving (Save is in the Scene section)");
      return;
    }
    quit_ = true;
    return;
  }
  if (e.key == Key::F12) {
    if (!e.repeat) requestScreenshot();
    return;
  }
  if (e.key != Key::Character || e.mods.ctrl || e.mods.alt) return;
  if (e.repeat) return;  // holding a toggle key must not make it flicker
  const char c = e.character;
  if (c >= '1' && c <= '8') {
    const int index = c - '1';
    if (index >= static_cast<int>(scene.lights.size())) return;
    if (e.mods.shift)
      toggleSolo(index);  // the key's own character: Shift+1 arrives as '1'
    else
      selectLight(index);
    return;
  }
  switch (c) {
    case 'g': scene.shading = Shading::Gouraud; break;
    case 'p': scene.shading = Shading::Phong; break;
    case 'f': scene.shading = Shading::Flat; break;
    case 'c': view.compare = !view.compare; break;
    case 'w': view.wireframe = !view.wireframe; break;
    case 'n': view.normals = !view.normals; break;
    case 'l': view.lightMarkers = !view.lightMarkers; break;
    case 'r': resetCamera(); break;
    case 'h': view.panelVisible = !view.panelVisible; break;
    case 't': cycleTerms(); break;
    case 'v': view.normalsView = !view.normalsView; break;
    case 'o':
      view.panelVisible = true;
      openFocusRequested_ = true;
      break;
    default: return;
  }
  redraw_ = true;
}

void ViewerState::selectLight(int index) {
  if (index < 0 || index >= static_cast<int>(scene.lights.size())) return;
  selected_ = index;
  redraw_ = true;  // the marker's rim and the panel's highlight move
}

bool ViewerState::addLight() {
  if (static_cast<int>(scene.lights.size()) >= kMaxLights) return false;
  const int index = static_cast<int>(scene.lights.size());
  Light light = defaultLight(index);
  // Spread new lights around the egg instead of stacking them on the first two.
  light.azimuth = wrapDegrees(-45 + 90.0 * index + (index >= 4 ? 45 : 0));
  scene.lights.push_back(light);
  selected_ = index;
  redraw_ = true;
  return true;
}

void ViewerState::toggleSolo(int index) {
  if (index < 0 || index >= static_cast<int>(scene.lights.size())) return;
  view.solo = view.solo == index ? -1 : index;
  redraw_ = true;
}

void ViewerState::cycleTerms() {
  switch (view.terms) {
    case terms::kAll: view.terms = terms::kAmbient; break;
    case terms::kAmbient: view.terms = terms::kDiffuse; break;
    case terms::kDiffuse: view.terms = terms::kSpecular; break;
    default: view.terms = terms::kAll; break;
  }
  redraw_ = true;
}

int ViewerState::splitPixel(int framebufferWidth) const {
  if (framebufferWidth < 2) return framebufferWidth;
  return std::clamp(static_cast<int>(std::lround(view.split * framebufferWidth)), 1, framebufferWidth - 1);
}

Shading ViewerState::shadingAtPixel(int px, int framebufferWidth) const {
  if (!view.compare) return scene.shading;
  return px < splitPixel(framebufferWidth) ? view.compareLeft : view.compareRight;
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
  redraw_ = true;
}

void ViewerState::animate(double seconds) {
  if (!view.animateLights || seconds <= 0) return;
  for (Light& l : scene.lights)
    l.azimuth = wrapDegrees(l.azimuth + controls::kAnimationDegreesPerSecond * seconds);
  redraw_ = true;
}

void ViewerState::resetCamera() {
  scene.camera = Camera{};
  redraw_ = true;
}

void ViewerState::resetAll() {
  scene = defaultScene();
  view = ViewOptions{};
  probe_.reset();
  probeRequest_.reset();
  selected_ = 0;
  drag_ = Drag::None;
  redraw_ = true;
}

bool ViewerState::takeScreenshotRequest() { return std::exchange(screenshotRequested_, false); }

void ViewerState::setSaved(const std::string& path) {
  scenePath_ = path;
  saved_ = scene;
  addRecentFile(path);
  redraw_ = true;
}

void ViewerState::loaded(Scene newScene, const std::string& path) {
  scene = std::move(newScene);
  selected_ = scene.lights.empty() ? -1 : 0;
  // Another egg: the solo's light and the probed point belonged to the old scene.
  view.solo = -1;
  probe_.reset();
  drag_ = Drag::None;
  setSaved(path);
}

std::optional<std::string> ViewerState::openFile(const std::string& path) {
  Scene next;
  try {
    next = loadSceneFile(path);  // parsed and validated in full before anything is replaced
  } catch (const std::exception& e) {
    redraw_ = true;  // the panel shows the message
    return std::string(e.what());
  }
  loaded(std::move(next), path);
  return std::nullopt;
}

std::string ViewerState::windowTitle() const {
  return "eggshade - " + (scenePath_.empty() ? std::string("default scene") : baseName(scenePath_)) +
         (unsaved() ? " *" : "");
}

void ViewerState::setRecentFiles(std::vector<std::string> files) {
  recent_.clear();
  for (auto it = files.rbegin(); it != files.rend(); ++it) addRecentFile(*it);
}

void ViewerState::addRecentFile(const std::string& path) {
  if (path.empty()) return;
  recent_.erase(std::remove(recent_.begin(), recent_.end(), path), recent_.end());
  recent_.insert(recent_.begin(), path);
  if (recent_.size() > kMaxRecent) recent_.resize(kMaxRecent);
}

const char* termsName(int mask) {
  switch (mask) {
    case terms::kAll: return "all";
    case terms::kAmbient: return "ambient";
    case terms::kDiffuse: return "diffuse";
    case terms::kSpecular: return "specular";
    default: return "custom";
  }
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

Scene soloScene(const Scene& scene, int solo) {
  Scene copy = scene;
  if (solo < 0 || solo >= static_cast<int>(copy.lights.size())) return copy;
  for (int i = 0; i < static_cast<int>(copy.lights.size()); ++i)
    if (i != solo) copy.lights[static_cast<std::size_t>(i)].enabled = false;
  return copy;
}

double wrapDegrees(double degrees) {
  if (!std::isfinite(degrees)) return 0;
  double a = std::fmod(degrees + 180.0, 360.0);
  if (a < 0) a += 360.0;
  return a - 180.0;
}

std::optional<std::string> enforceFinite(const std::string& field, double& value, double fallback) {
  if (std::isfinite(value)) return std::nullopt;
  value = fallback;
  return field + ": must be a finite number; set to " + number(fallback);
}

std::optional<std::string> enforceRange(const std::string& field, double& value, double lo, double hi) {
  if (auto m = enforceFinite(field, value, lo)) return m;
  if (value >= lo && value <= hi) return std::nullopt;
  const double typed = value;
  value = std::clamp(value, lo, hi);
  return field + ": " + number(typed) + " is outside " + number(lo) + " to " + number(hi) + "; set to " +
         number(value);
}

std::optional<std::string> enforceAtLeast(const std::string& field, double& value, double lo) {
  if (auto m = enforceFinite(field, value, lo)) return m;
  if (value >= lo) return std::nullopt;
  const double typed = value;
  value = lo;
  return field + ": " + number(typed) + " is below the least allowed, " + number(lo) + "; set to " +
         number(lo);
}

std::optional<std::string> enforceColour(const std::string& field, Colour& colour) {
  bool changed = false, large = false;
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(colour[k]) || colour[k] < 0) {
      colour[k] = 0;
      changed = true;
    } else if (colour[k] > limits::kColourMax) {  // the scene file's limit: floats overflow beyond
      colour[k] = limits::kColourMax;
      changed = large = true;
    }
  }
  if (!changed) return std::nullopt;
  if (large) return field + ": colour components must be 0 to 1e6 (more overflows the renderer); set to 1e6";
  return field + ": colour components must be finite and at least 0; negative ones set to 0";
}

std::optional<std::string> enforceSubdivisions(int& n) {
  if (isValidSubdivisions(n)) return std::nullopt;
  const int typed = n;
  n = std::clamp(n, kMinSubdivisions, kMaxSubdivisions);
  if (n % 2) ++n;
  return "subdivisions: " + std::to_string(typed) + " is not an even number from " +
         std::to_string(kMinSubdivisions) + " to " + std::to_string(kMaxSubdivisions) + "; set to " +
         std::to_string(n);
}

std::optional<std::string> enforceAttenuation(const std::string& field, Attenuation& a,
                                              const Attenuation& before) {
  std::optional<std::string> message;
  for (auto [name, value] : {std::pair{"constant", &a.constant}, std::pair{"linear", &a.linear},
                             std::pair{"quadratic", &a.quadratic}})
    if (auto m = enforceRange(field + "." + name, *value, 0, limits::kAttenuationMax)) message = m;
  auto tooWeak = [](const Attenuation& x) {
    return std::max({x.constant, x.linear, x.quadratic}) < limits::kAttenuationLargestMin;
  };
  if (tooWeak(a)) {
    a = before;
    if (tooWeak(a)) a.constant = 1;
    message = field +
              ": the coefficients cannot all be 0, nor all below 1e-12 (the light would be infinitely "
              "bright); change undone";
  }
  return message;
}

std::vector<std::string> enforceScene(Scene& s) {
  std::vector<std::string> messages;
  auto keep = [&](std::optional<std::string> m) {
    if (m) messages.push_back(*m);
  };
  keep(enforceSubdivisions(s.subdivisions));
  keep(enforceColour("material.ambient", s.material.ambient));
  keep(enforceColour("material.diffuse", s.material.diffuse));
  keep(enforceColour("material.specular", s.material.specular));
  keep(enforceColour("material.emission", s.material.emission));
  keep(
      enforceRange("material.shininess", s.material.shininess, limits::kShininessMin, limits::kShininessMax));
  keep(enforceColour("ambient", s.ambient));
  keep(enforceColour("background", s.background));
  if (s.lights.size() > static_cast<std::size_t>(kMaxLights)) {
    s.lights.resize(kMaxLights);
    messages.push_back("lights: at most " + std::to_string(kMaxLights) + "; the others removed");
  }
  for (std::size_t i = 0; i < s.lights.size(); ++i) {
    Light& l = s.lights[i];
    const std::string f = "lights[" + std::to_string(i) + "]";
    keep(enforceColour(f + ".ambient", l.ambient));
    keep(enforceColour(f + ".diffuse", l.diffuse));
    keep(enforceColour(f + ".specular", l.specular));
    keep(enforceFinite(f + ".azimuth", l.azimuth, 0));
    keep(
        enforceRange(f + ".elevation", l.elevation, -limits::kLightElevationMax, limits::kLightElevationMax));
    if (!(l.distance > 0) || !std::isfinite(l.distance)) {
      l.distance = controls::kLightDistanceMin;
      messages.push_back(f + ".distance: must be above 0; set to " + number(l.distance));
    } else if (l.distance > limits::kLightDistanceMax) {
      l.distance = limits::kLightDistanceMax;
      messages.push_back(f + ".distance: must be at most 1e6; set to 1e6");
    }
    keep(enforceAttenuation(f + ".attenuation", l.attenuation, Attenuation{}));
  }
  Camera& c = s.camera;
  keep(enforceFinite("camera.azimuth", c.azimuth, 0));
  keep(enforceRange("camera.elevation", c.elevation, -limits::kCameraElevationMax,
                    limits::kCameraElevationMax));
  keep(enforceRange("camera.distance", c.distance, limits::kCameraDistanceMin, limits::kCameraDistanceMax));
  keep(enforceRange("camera.fov", c.fov, limits::kFovMin, limits::kFovMax));
  return messages;
}

}  // namespace eggshade
