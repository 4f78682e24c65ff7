// The viewer's shortcuts that a browser binds too (Ctrl+S saves the page, Ctrl+O opens a file,
// Ctrl+= / Ctrl+- / Ctrl+0 zoom, F12 opens the developer tools): the page keeps the browser
// from acting on them as well. Built for the browser only (cmake/Web.cmake).
#pragma once

#include <string>

namespace eggshade {

// The controls table's keys that the page handles and a browser binds, in the form of
// browser::guardShortcutKeys ("ctrl+s ctrl+shift+s ctrl+= f12 ..."). Not Ctrl+Q: the page
// cannot quit, so it stays the browser's.
std::string pageShortcutChords();

}  // namespace eggshade
