// How every command reports a failure: one line on stderr that starts with "eggshade: error: ".
#pragma once

#include <string>

namespace eggshade {

// "eggshade: error: TEXT" on stderr; a multi-line TEXT (a GLSL compiler log) keeps its first line
// on the error line and the rest below it. Each line goes through terminalSafe(), bounded.
void reportError(const std::string& text);

// "eggshade: warning: TEXT" on stderr, one line through terminalSafe(): a problem the program
// goes on after (a debugging log that cannot be written).
void reportWarning(const std::string& text);

}  // namespace eggshade
