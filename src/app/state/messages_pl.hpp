// The Polish table's parts (app/state/messages_pl.cpp joins them into polishTranslations()).
#pragma once

#include <vector>

#include "app/state/messages.hpp"

namespace eggshade {

// The controls table's words, the refusals and the canvas (app/state/messages_pl_controls.cpp).
const std::vector<Translation>& polishControlWords();
// File > Export animation's dialog, refusals and outcome (app/state/messages_pl_export.cpp).
const std::vector<Translation>& polishExportWords();

}  // namespace eggshade
