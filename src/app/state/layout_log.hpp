// Where things are on the viewer's screen: the panel, the Probe window, each region of the frame
// and the egg's outline in it, in window coordinates. EGGSHADE_LAYOUT_LOG=FILE makes the viewer
// write this as JSON whenever it changes, so the window tests ask the viewer where to look
// instead of hard-coding pixel boxes.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/difference.hpp"
#include "core/frame_plan.hpp"

namespace eggshade {

// A rectangle in window coordinates (screen points, from the top-left).
struct ScreenRect {
  double x = 0, y = 0, width = 0, height = 0;
  bool operator==(const ScreenRect&) const = default;
};

// A text the viewer wrote on the canvas, with its box (the label's backing included).
struct CanvasText {
  std::string text;
  ScreenRect rect;
};

struct ScreenLayout {
  double windowWidth = 0, windowHeight = 0;
  int framebufferWidth = 0, framebufferHeight = 0;
  std::optional<ScreenRect> panel, probeWindow;  // when shown
  struct Region {
    ScreenRect rect;  // the region's part of the window
    Shading shading;
    bool reference = false, difference = false;
    std::optional<ScreenRect> egg;  // the egg's bounding box in it, when any of it shows
  };
  std::vector<Region> regions;
  std::optional<ScreenRect> sceneArea;        // where the egg is framed, beside the panel
  std::optional<DifferenceStats> difference;  // the difference view's numbers, when shown
  // What the panel draws besides itself: a modal dialog (the unsaved-changes dialog, the file
  // browser), named widgets the tests click ("menu.file", "dialog.discard"...), the toasts'
  // texts, how far each window's content reached past its right edge (0: no text cut), the UI
  // scale.
  std::optional<ScreenRect> dialog;
  std::map<std::string, ScreenRect> widgets;
  std::vector<std::string> toasts;
  std::map<std::string, double> overflow;
  double uiScale = 1;
  // The texts written on the canvas (the eggs' labels, the view's note, a lesson's title...).
  std::vector<CanvasText> canvasTexts;
  // The strings shown so far in a language that has no entry for them (app/state/messages.hpp): the
  // window tests want none.
  std::vector<std::string> untranslated;
  // The lights drawn: where their markers show (none when hidden) and the arrows at the views'
  // edges for those that do not (a unit direction, y down), by the light's index in the scene.
  struct Marker {
    int light = 0;
    double x = 0, y = 0;
  };
  struct Arrow {
    int light = 0;
    double x = 0, y = 0, dx = 0, dy = 0;
  };
  std::vector<Marker> markers;
  std::vector<Arrow> arrows;
  std::vector<Light> lights;  // the scene's, for their positions (azimuth, elevation, distance)
  Camera camera;              // the scene's: a test renders what the window shows
  // The quality the scene's image shown was drawn at: 1 and multisampled when full, less in a
  // progressive frame (docs/performance.md "Progressive frames").
  double sceneScale = 1;
  bool sceneFull = true;
};

// The regions of `plan` (framebuffer pixels) in window coordinates, with the egg's outline.
ScreenLayout screenLayout(const FramePlan& plan, double windowWidth, double windowHeight);
std::string layoutJson(const ScreenLayout& layout);

}  // namespace eggshade
