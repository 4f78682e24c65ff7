// Drops a text/uri-list on an X11 window as a file manager does (the XDND protocol, version 5):
// XdndEnter, XdndPosition, XdndDrop, then the list handed over through the XdndSelection
// selection. xdotool cannot drag between clients, so the window tests use this to drop exactly
// the bytes a source may send (`good%00.json`, `http://...`). Usage:
// xdnd_drop WINDOW_ID X Y URI-LIST (window coordinates; the list's lines separated by "\r\n").
#include <X11/Xatom.h>
#include <X11/Xlib.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>

namespace {

Display* display = nullptr;

Atom atom(const char* name) { return XInternAtom(display, name, False); }

void sendClientMessage(Window target, Atom type, long l0, long l1, long l2, long l3, long l4) {
  XEvent event{};
  event.xclient.type = ClientMessage;
  event.xclient.window = target;
  event.xclient.message_type = type;
  event.xclient.format = 32;
  event.xclient.data.l[0] = l0;
  event.xclient.data.l[1] = l1;
  event.xclient.data.l[2] = l2;
  event.xclient.data.l[3] = l3;
  event.xclient.data.l[4] = l4;
  XSendEvent(display, target, False, NoEventMask, &event);
  XFlush(display);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: xdnd_drop WINDOW_ID X Y URI-LIST\n");
    return 2;
  }
  display = XOpenDisplay(nullptr);
  if (!display) {
    std::fprintf(stderr, "xdnd_drop: cannot open the display\n");
    return 1;
  }
  const Window target = static_cast<Window>(std::strtoul(argv[1], nullptr, 10));
  const std::string list = argv[4];
  const Window root = DefaultRootWindow(display);
  const Window source = XCreateSimpleWindow(display, root, 0, 0, 1, 1, 0, 0, 0);
  const Atom selection = atom("XdndSelection"), uriList = atom("text/uri-list");
  XSetSelectionOwner(display, selection, source, CurrentTime);
  int rootX = 0, rootY = 0;
  Window child = 0;
  XTranslateCoordinates(display, target, root, std::atoi(argv[2]), std::atoi(argv[3]), &rootX, &rootY,
                        &child);

  const long version = 5;
  sendClientMessage(target, atom("XdndEnter"), static_cast<long>(source), version << 24,
                    static_cast<long>(uriList), 0, 0);
  sendClientMessage(target, atom("XdndPosition"), static_cast<long>(source), 0, (rootX << 16) | rootY,
                    CurrentTime, static_cast<long>(atom("XdndActionCopy")));
  bool dropped = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (std::chrono::steady_clock::now() < deadline) {
    if (!XPending(display)) {
      struct timespec pause {
        0, 20 * 1000 * 1000
      };
      nanosleep(&pause, nullptr);
      continue;
    }
    XEvent event;
    XNextEvent(display, &event);
    if (event.type == ClientMessage && event.xclient.message_type == atom("XdndStatus") && !dropped) {
      if (!(event.xclient.data.l[1] & 1)) {
        std::fprintf(stderr, "xdnd_drop: the window does not accept the drop\n");
        return 1;
      }
      sendClientMessage(target, atom("XdndDrop"), static_cast<long>(source), 0, CurrentTime, 0, 0);
      dropped = true;
    } else if (event.type == SelectionRequest) {
      // The target asks for the list: written into its property, then told so.
      const XSelectionRequestEvent& request = event.xselectionrequest;
      XEvent reply{};
      reply.xselection.type = SelectionNotify;
      reply.xselection.requestor = request.requestor;
      reply.xselection.selection = request.selection;
      reply.xselection.target = request.target;
      reply.xselection.time = request.time;
      reply.xselection.property = None;
      if (request.target == uriList) {
        XChangeProperty(display, request.requestor, request.property, uriList, 8, PropModeReplace,
                        reinterpret_cast<const unsigned char*>(list.data()), static_cast<int>(list.size()));
        reply.xselection.property = request.property;
      }
      XSendEvent(display, request.requestor, False, NoEventMask, &reply);
      XFlush(display);
    } else if (event.type == ClientMessage && event.xclient.message_type == atom("XdndFinished")) {
      XCloseDisplay(display);
      return 0;
    }
  }
  std::fprintf(stderr, "xdnd_drop: no %s within 30 s\n", dropped ? "XdndFinished" : "XdndStatus");
  return 1;
}
