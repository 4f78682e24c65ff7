// Files written for the user (a screenshot, a saved scene): where they end up. On the desktop they
// stay where they were written; in the browser, whose files live in the page's memory, each is
// offered as a download (platform/browser_page.cpp) and removed.
#pragma once

#include <string>

namespace eggshade {

// Hands the complete file at `path` over to the user. Returns where they find it, for a message:
// the path itself on the desktop, "NAME (your downloads)" in the browser.
std::string handOverUserFile(const std::string& path);

}  // namespace eggshade
