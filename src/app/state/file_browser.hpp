// The in-window file browser's logic, without ImGui: a folder's sub-folders and scene files (or
// animation files, for File > Export animation), the selection moved by keys, and what a typed
// name means (a file to open or save, a folder to go into). The panel draws it (panel_files.cpp).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace eggshade {

struct BrowserEntry {
  std::string name;  // the file or folder name, without the folder
  bool folder = false;
  bool operator==(const BrowserEntry&) const = default;
};

// The files a browser lists besides folders, and the extension a Save name without one gets:
// scene files (*.json) or, exporting an animation, GIFs and APNGs (*.gif, *.png; a name without
// an extension gets .gif).
enum class BrowserFiles { Scenes, Animations };

// The most entries a listing keeps (and draws): past it the browser says how many are left out
// and a name can still be typed. Reading stops after kMaxScannedNames names (a folder of millions).
inline constexpr std::size_t kMaxListedEntries = 10000;
inline constexpr std::size_t kMaxScannedNames = 200000;

// The folders and the scene files (*.json, any case; or with `files` the animation files) of `folder`,
// folders first, each group in case-insensitive order (sorted once, here); hidden ones (".name") left out; at
// most kMaxListedEntries, the number left out in `omitted` (0 when the folder was read whole). A folder that
// cannot be read gives its error in `error` and no entries.
std::vector<BrowserEntry> listSceneFolder(const std::string& folder, std::string& error,
                                          std::size_t* omitted = nullptr,
                                          BrowserFiles files = BrowserFiles::Scenes);

class FileBrowser {
 public:
  enum class Mode { Open, Save };
  // Starts in `folder` (made absolute) with `name` in the name field (Save: the file's name),
  // listing `files`.
  void start(Mode mode, const std::string& folder, const std::string& name = {},
             BrowserFiles files = BrowserFiles::Scenes);
  Mode mode() const { return mode_; }
  BrowserFiles files() const { return files_; }
  const std::string& folder() const { return folder_; }
  const std::vector<BrowserEntry>& entries() const { return entries_; }
  const std::string& listError() const { return listError_; }
  // Entries of the folder not listed (past kMaxListedEntries): the browser says so.
  std::size_t omitted() const { return omitted_; }
  int selected() const { return selected_; }  // −1: none
  std::string name;  // the name field: a file name, or a path (absolute, or relative to the folder)

  // Up and Down: the selection moves by `step`, kept in the list; a selected file's name goes
  // into the name field.
  void moveSelection(int step);
  void select(int index);
  void enter(const std::string& folder);  // goes into `folder` (relative to the current one or absolute)
  void up();                              // the parent folder
  // Enter, double-click, the Open / Save button: what the choice means. `selectedEntry`: the
  // selected entry is chosen (a double-click, Enter in the list), otherwise the typed name (or the
  // selection when nothing is typed). A folder is entered here (nothing returned); a file's full
  // path is returned, with ".json" (".gif" for animations) added to a Save name that has no extension.
  // nullopt when nothing is chosen.
  std::optional<std::string> accept(bool selectedEntry = false);

 private:
  void reload();
  Mode mode_ = Mode::Open;
  BrowserFiles files_ = BrowserFiles::Scenes;
  std::string folder_;
  std::vector<BrowserEntry> entries_;
  std::string listError_;
  std::size_t omitted_ = 0;
  int selected_ = -1;
};

}  // namespace eggshade
