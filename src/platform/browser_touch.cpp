// Touch on the canvas as the viewer's mouse (browser::acceptTouch, as docs/browser.md
// "Phones and touch" says): Emscripten 3.1.6's GLFW takes a touch for a press where the mouse
// last was, so the page turns touches into the mouse events GLFW does read. No `//` comments
// inside EM_JS: its code is one line.
#include <emscripten.h>

#include "platform/browser_page.hpp"

namespace eggshade::browser {
namespace {

// The EM_JS body is JavaScript, which clang-format would lay out as C++.
// clang-format off
/* Each touch is turned into the mouse events GLFW listens for, on the canvas (docs/browser.md
   "Phones and touch"). One finger is the left button at the finger. Two fingers are, by how they
   first move (8 CSS pixels decide): apart or together, the wheel at their middle, one notch per
   ninth of their distance's change, so that the camera's distance follows the fingers' (the
   viewer's notch is ×0.9, docs/viewer.md); side by side in one direction, the right button
   dragged with their middle, which moves the selected light. A gesture keeps its kind until the
   fingers lift, so a zoom never nudges the light nor a light's move the zoom. */
EM_JS(void, jsAcceptTouch, (), {
  const canvas = Module["canvas"];
  let fingers = 0, pressing = null, two = null;
  const mouse = function(type, x, y, button, buttons) {
    canvas.dispatchEvent(new MouseEvent(type, {clientX: x, clientY: y, screenX: x, screenY: y, button: button,
                                               buttons: buttons, bubbles: true, cancelable: true, view: window}));
  };
  const middle = function(touches) {
    const a = touches[0], b = touches[1];
    return {x: (a.clientX + b.clientX) / 2, y: (a.clientY + b.clientY) / 2,
            d: Math.hypot(a.clientX - b.clientX, a.clientY - b.clientY)};
  };
  const wheel = function(at, notches) {
    canvas.dispatchEvent(new WheelEvent("wheel", {clientX: at.x, clientY: at.y, deltaMode: 0, deltaY: -100 * notches,
                                                  bubbles: true, cancelable: true, view: window}));
  };
  const twoFingers = function(event, touches) {
    const now = middle(touches);
    if (!two) {
      two = {start: now, kind: null, pinch: now, at: now};
      return;
    }
    if (event.type != "touchmove") return;
    if (!two.kind) {
      const spread = Math.abs(now.d - two.start.d);
      const slide = Math.hypot(now.x - two.start.x, now.y - two.start.y);
      if (Math.max(spread, slide) < 8) return;
      two.kind = spread > slide ? "pinch" : "slide";
      if (two.kind == "slide") {
        mouse("mousemove", two.start.x, two.start.y, 0, 0);
        mouse("mousedown", two.start.x, two.start.y, 2, 2);
      }
    }
    two.at = now;
    if (two.kind == "slide") {
      mouse("mousemove", now.x, now.y, 0, 2);
    } else if (two.pinch.d > 0) {
      const steps = Math.trunc(Math.log(now.d / two.pinch.d) / Math.log(1 / 0.9));
      if (steps != 0) {
        wheel(now, steps);
        two.pinch = {d: two.pinch.d * Math.pow(1 / 0.9, steps)};  /* the rest carried */
      }
    }
  };
  const onTouch = function(event) {
    if (event.target != canvas) return;
    /* GLFW's own touch listeners (on the canvas) take a touch for a press where the mouse last
       was: they never see it. */
    event.stopImmediatePropagation();
    event.preventDefault();
    const touches = event.touches, first = event.changedTouches[0];
    if (event.type == "touchstart" && touches.length == 1) {
      /* The pointer is shown where the finger is a frame before the press, as a mouse's would be
         (the panel's widgets are hovered first). */
      fingers = 1;
      const x = first.clientX, y = first.clientY;
      mouse("mousemove", x, y, 0, 0);
      const press = {cancelled: false};
      pressing = press;
      requestAnimationFrame(function() {
        if (pressing == press) pressing = null;
        if (!press.cancelled) mouse("mousedown", x, y, 0, 1);
      });
    } else if (touches.length == 2) {
      if (fingers == 1) {
        /* A second finger: the first one's left button is let go (or never pressed). */
        if (pressing) pressing.cancelled = true, pressing = null;
        else mouse("mouseup", first.clientX, first.clientY, 0, 0);
      }
      fingers = 2;
      twoFingers(event, touches);
    } else if (event.type == "touchmove" && fingers == 1 && !pressing) {
      mouse("mousemove", first.clientX, first.clientY, 0, 1);
    } else if (event.type == "touchend" || event.type == "touchcancel") {
      /* A tap's press and release come between two display frames; the viewer's frame sees the
         buttons' state, so the release waits two frames: the press is seen first, as a click's. */
      const x = first.clientX, y = first.clientY;
      if (fingers == 1 && touches.length == 0)
        requestAnimationFrame(function() { requestAnimationFrame(function() {
          requestAnimationFrame(function() { mouse("mouseup", x, y, 0, 0); }); }); });
      if (fingers == 2 && two && touches.length < 2) {
        if (two.kind == "slide") mouse("mouseup", two.at.x, two.at.y, 2, 0);
        two = null;
      }
      if (touches.length == 0) fingers = 0;
    }
  };
  ["touchstart", "touchmove", "touchend", "touchcancel"].forEach(function(type) {
    window.addEventListener(type, onTouch, {passive: false, capture: true});
  });
  canvas.style.touchAction = "none";
});
// clang-format on

}  // namespace

void acceptTouch() { jsAcceptTouch(); }

}  // namespace eggshade::browser
