// Listing a folder for the file browser, and its selection and choices.
#include "app/state/file_browser.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "core/ascii_case.hpp"

namespace eggshade {
namespace {

namespace fs = std::filesystem;

bool endsIn(const std::string& name, const std::string& extension) {
  return name.size() > extension.size() &&
         asciiLowercase(name.substr(name.size() - extension.size())) == extension;
}

bool isListedFileName(const std::string& name, BrowserFiles files) {
  if (files == BrowserFiles::Animations) return endsIn(name, ".gif") || endsIn(name, ".png");
  return endsIn(name, ".json");
}

fs::path normalised(const fs::path& path) {
  std::error_code error;
  const fs::path absolute = fs::absolute(path, error);
  fs::path p = (error ? path : absolute).lexically_normal();
  if (p.has_filename() || p == p.root_path()) return p;
  return p.parent_path();  // "dir/" is "dir"
}

}  // namespace

std::vector<BrowserEntry> listSceneFolder(const std::string& folder, std::string& error, std::size_t* omitted,
                                          BrowserFiles files) {
  error.clear();
  if (omitted) *omitted = 0;
  std::error_code ec;
  fs::directory_iterator it(folder, fs::directory_options::skip_permission_denied, ec);
  if (ec) {
    error = folder + ": cannot be listed: " + ec.message();
    return {};
  }
  struct Keyed {
    std::string key;  // lower case: the order
    BrowserEntry entry;
  };
  std::vector<Keyed> found;
  std::size_t scanned = 0, unread = 0;
  // increment(ec), not a range-for: its operator++ throws when reading the folder fails midway.
  for (const fs::directory_iterator end; !ec && it != end; it.increment(ec)) {
    if (++scanned > kMaxScannedNames) {
      unread = 1;  // at least one more: the folder was not read to its end
      break;
    }
    const std::string name = it->path().filename().string();
    if (name.empty() || name.front() == '.') continue;
    std::error_code typeError;
    if (it->is_directory(typeError))
      found.push_back({asciiLowercase(name), {name, true}});
    else if (isListedFileName(name, files))
      found.push_back({asciiLowercase(name), {name, false}});
  }
  if (ec) error = folder + ": cannot be listed: " + ec.message();  // what was read is shown
  std::sort(found.begin(), found.end(), [](const Keyed& a, const Keyed& b) {
    if (a.entry.folder != b.entry.folder) return a.entry.folder;
    return a.key != b.key ? a.key < b.key : a.entry.name < b.entry.name;
  });
  const std::size_t kept = std::min(found.size(), kMaxListedEntries);
  if (omitted) *omitted = found.size() - kept + unread;
  std::vector<BrowserEntry> entries;
  entries.reserve(kept);
  for (std::size_t k = 0; k < kept; ++k) entries.push_back(std::move(found[k].entry));
  return entries;
}

void FileBrowser::start(Mode mode, const std::string& folder, const std::string& initialName,
                        BrowserFiles files) {
  mode_ = mode;
  files_ = files;
  name = initialName;
  folder_ = normalised(folder.empty() ? "." : folder).string();
  reload();
}

void FileBrowser::reload() {
  entries_ = listSceneFolder(folder_, listError_, &omitted_, files_);
  selected_ = -1;
}

void FileBrowser::select(int index) {
  if (index < 0 || index >= static_cast<int>(entries_.size())) return;
  selected_ = index;
  if (!entries_[static_cast<std::size_t>(index)].folder)
    name = entries_[static_cast<std::size_t>(index)].name;
}

void FileBrowser::moveSelection(int step) {
  if (entries_.empty()) return;
  const int last = static_cast<int>(entries_.size()) - 1;
  select(selected_ < 0 ? (step > 0 ? 0 : last) : std::clamp(selected_ + step, 0, last));
}

void FileBrowser::enter(const std::string& folder) {
  folder_ = normalised(fs::path(folder_) / folder).string();  // an absolute `folder` replaces it
  name.clear();
  reload();
}

void FileBrowser::up() {
  folder_ = normalised(fs::path(folder_).parent_path()).string();
  reload();
}

std::optional<std::string> FileBrowser::accept(bool selectedEntry) {
  std::string typed = name;
  while (!typed.empty() && std::isspace(static_cast<unsigned char>(typed.back()))) typed.pop_back();
  if (selectedEntry || typed.empty()) {
    if (selected_ < 0) return std::nullopt;
    const BrowserEntry& entry = entries_[static_cast<std::size_t>(selected_)];
    if (entry.folder) {
      const std::string keep = mode_ == Mode::Save ? name : std::string();
      enter(entry.name);
      name = keep;  // Save: the name to save under stays while folders are chosen
      return std::nullopt;
    }
    typed = entry.name;
  }
  const fs::path path = normalised(fs::path(folder_) / typed);
  std::error_code error;
  if (fs::is_directory(path, error)) {
    enter(path.string());
    return std::nullopt;
  }
  std::string chosen = path.string();
  // ".json" alone is a name that is only an extension (refused by the panel), not "" + ".json".
  const std::string extension = files_ == BrowserFiles::Animations ? ".gif" : ".json";
  if (mode_ == Mode::Save && !path.has_extension() && asciiLowercase(path.filename().string()) != extension)
    chosen += extension;
  return chosen;
}

}  // namespace eggshade
