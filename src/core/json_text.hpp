// JSON text for diagnostics (the layout log, the probe log, `probe`, `bench`, --timings) that
// cannot fail on what a string holds: nlohmann's dump() throws type_error 316 on a string that is
// not UTF-8, as a file name may be (docs/robustness.md).
#pragma once

#include <limits>
#include <string>

#include "core/terminal_text.hpp"

namespace eggshade {

namespace detail {

// `value` with each string and key that is not valid UTF-8 written as terminalSafe() writes it
// (\xHH for each bad byte); the others unchanged.
template <class Json>
Json withValidStrings(const Json& value) {
  const auto valid = [](const std::string& text) {
    try {
      static_cast<void>(Json(text).dump());
      return text;
    } catch (const typename Json::type_error&) {
      return terminalSafe(text, std::numeric_limits<std::size_t>::max() / 2);  // escaped, never cut
    }
  };
  if (value.is_string()) return valid(value.template get<std::string>());
  if (value.is_array()) {
    Json out = Json::array();
    for (const Json& item : value) out.push_back(withValidStrings(item));
    return out;
  }
  if (value.is_object()) {
    Json out = Json::object();
    for (auto item = value.begin(); item != value.end(); ++item)
      out[valid(item.key())] = withValidStrings(item.value());
    return out;
  }
  return value;
}

}  // namespace detail

// value.dump(indent), where a string that is not UTF-8 is escaped as terminalSafe() does instead
// of ending the program. Every JSON eggshade writes goes through it.
template <class Json>
std::string jsonText(const Json& value, int indent = -1) {
  try {
    return value.dump(indent);
  } catch (const typename Json::type_error&) {
    return detail::withValidStrings(value).dump(indent);
  }
}

}  // namespace eggshade
