// EGL display selection, config, and a GL 3.3 core (or compatibility) context with no surface.
#include "platform/egl_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace eggshade {
namespace {

bool hasExtension(const char* list, const char* name) {
  if (!list) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)); p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

template <typename F>
F load(const char* name) {
  return reinterpret_cast<F>(eglGetProcAddress(name));
}

// The first EGL device whose driver is not a software rasteriser (EGL_MESA_device_software).
EGLDisplay hardwareDeviceDisplay() {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!hasExtension(client, "EGL_EXT_device_enumeration") || !hasExtension(client, "EGL_EXT_platform_device"))
    return EGL_NO_DISPLAY;
  auto queryDevices = load<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
  auto queryDeviceString = load<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
  auto getPlatformDisplay = load<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  if (!queryDevices || !queryDeviceString || !getPlatformDisplay) return EGL_NO_DISPLAY;
  EGLint count = 0;
  if (!queryDevices(0, nullptr, &count) || count <= 0) return EGL_NO_DISPLAY;
  std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
  queryDevices(count, devices.data(), &count);
  for (EGLDeviceEXT device : devices) {
    const char* extensions = queryDeviceString(device, EGL_EXTENSIONS);
    if (hasExtension(extensions, "EGL_MESA_device_software")) continue;
    EGLDisplay display = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
    if (display != EGL_NO_DISPLAY) return display;
  }
  return EGL_NO_DISPLAY;
}

EGLDisplay surfacelessDisplay() {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!hasExtension(client, "EGL_MESA_platform_surfaceless")) return EGL_NO_DISPLAY;
  auto getPlatformDisplay = load<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  return getPlatformDisplay ? getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr)
                            : EGL_NO_DISPLAY;
}

std::string eglErrorText() {
  char text[32];
  std::snprintf(text, sizeof text, "EGL error 0x%04x", eglGetError());
  return text;
}

}  // namespace

const char* toString(EglPlatform p) {
  switch (p) {
    case EglPlatform::Device: return "EGL device";
    case EglPlatform::Surfaceless: return "EGL surfaceless (Mesa)";
    case EglPlatform::Default: return "EGL default display";
  }
  return "?";
}

struct HeadlessContext::State {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  EglPlatform platform = EglPlatform::Default;
};

HeadlessContext::HeadlessContext(const HeadlessOptions& options) : state_(std::make_unique<State>()) {
  const char* wanted = std::getenv("EGGSHADE_EGL_PLATFORM");
  const std::string choice = wanted ? wanted : "";
  if (choice.empty() || choice == "device") {
    state_->display = hardwareDeviceDisplay();
    state_->platform = EglPlatform::Device;
  }
  if (state_->display == EGL_NO_DISPLAY && (choice.empty() || choice == "surfaceless")) {
    state_->display = surfacelessDisplay();
    state_->platform = EglPlatform::Surfaceless;
  }
  if (state_->display == EGL_NO_DISPLAY && choice.empty()) {
    state_->display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    state_->platform = EglPlatform::Default;
  }
  if (state_->display == EGL_NO_DISPLAY)
    throw std::runtime_error("no EGL display for headless rendering" +
                             (choice.empty() ? std::string() : " (EGGSHADE_EGL_PLATFORM=" + choice + ")"));
  EGLint major = 0, minor = 0;
  if (!eglInitialize(state_->display, &major, &minor))
    throw std::runtime_error("eglInitialize failed: " + eglErrorText());
  if (!eglBindAPI(EGL_OPENGL_API)) throw std::runtime_error("EGL has no desktop OpenGL: " + eglErrorText());

  const EGLint configAttributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  const bool noConfig =
      hasExtension(eglQueryString(state_->display, EGL_EXTENSIONS), "EGL_KHR_no_config_context");
  if (!eglChooseConfig(state_->display, configAttributes, &config, 1, &configs) || configs == 0) {
    if (!noConfig) throw std::runtime_error("no EGL config with desktop OpenGL: " + eglErrorText());
    config = nullptr;  // EGL_NO_CONFIG_KHR
  }
  std::vector<EGLint> attributes = {EGL_CONTEXT_MAJOR_VERSION, options.compatibility ? 2 : 3,
                                    EGL_CONTEXT_MINOR_VERSION, options.compatibility ? 1 : 3};
  if (!options.compatibility)
    attributes.insert(attributes.end(),
                      {EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT});
  if (options.debug) attributes.insert(attributes.end(), {EGL_CONTEXT_OPENGL_DEBUG, EGL_TRUE});
  attributes.push_back(EGL_NONE);
  state_->context = eglCreateContext(state_->display, config, EGL_NO_CONTEXT, attributes.data());
  if (state_->context == EGL_NO_CONTEXT)
    throw std::runtime_error(std::string("cannot create an OpenGL ") +
                             (options.compatibility ? "2.1" : "3.3 core") +
                             " context through EGL: " + eglErrorText());
  makeCurrent();
}

HeadlessContext::~HeadlessContext() {
  eglMakeCurrent(state_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(state_->display, state_->context);
  // The display is left initialised: EGL displays are shared per process, and terminating it
  // would destroy any other context made on it (the tests make two).
}

void HeadlessContext::makeCurrent() {
  if (!eglMakeCurrent(state_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, state_->context))
    throw std::runtime_error("eglMakeCurrent (surfaceless) failed: " + eglErrorText());
}

EglPlatform HeadlessContext::platform() const { return state_->platform; }

void (*HeadlessContext::getProcAddress(const char* name))() { return eglGetProcAddress(name); }

}  // namespace eggshade
