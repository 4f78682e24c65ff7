// The page's files: in its memory (the working directory), handed over as downloads.
#include "app/web/page_files.hpp"

#include "app/state/messages.hpp"
#include "app/cli/page_options.hpp"
#include "core/scene_json.hpp"
#include "platform/browser_page.hpp"
#include "platform/user_files.hpp"

namespace eggshade {

std::string PageFiles::write(const std::string& path, const Scene& scene) {
  saveSceneFile(path, scene);  // into the page's memory, then handed over as a download
  return handOverUserFile(path);
}

std::string PageFiles::shownName(const std::string& path) const {
  return path.substr(path.find_last_of('/') + 1);
}

void PageFiles::chooseFileToOpen() { browser::chooseFile(); }

std::string PageFiles::share(const ViewerState& state) {
  const ViewOptions& view = state.view;
  LinkView link;
  link.termMask = view.terms;
  link.layout = view.layout;
  link.left = view.left;
  link.right = view.right;
  link.diffGain = view.diffGain;
  link.language = languageCode(view.language);
  browser::shareLink(pageLink(browser::pageAddress(), state.scene, link));
  return tr("the link is under the page (and on the clipboard where the browser allows)");
}

}  // namespace eggshade
