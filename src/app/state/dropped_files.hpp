// What a file dropped on the window names: a local file URI (file:///path, file://localhost/path)
// or a plain absolute path, decoded strictly; anything else is refused with one line saying why.
#pragma once

#include <string>
#include <variant>

namespace eggshade {

struct DropRefusal {
  std::string message;  // "dropped ITEM: why" (the item terminal-safe), for a toast
};

// `item` is one line of a drop's text/uri-list (or a path the platform decoded). A file URI's host
// must be empty or "localhost"; its percent-escapes are two hexadecimal digits each and never %00
// (a NUL would cut the name: `good%00.json` must not open `good`); a `%` not followed by two hex
// digits is refused, not taken literally. Another scheme (http:, sftp:, smb:...) and a relative
// path are refused: they are not files on this computer.
std::variant<std::string, DropRefusal> localPathFromDrop(const std::string& item);

}  // namespace eggshade
