// The page's files: in its memory (the working directory), handed over as downloads.
#include "app/web/page_files.hpp"

#include "app/cli/page_options.hpp"
#include "app/state/lessons.hpp"
#include "app/state/messages.hpp"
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

LinkView linkView(const ViewerState& state) {
  LinkView link;
  link.comparison = state.view.comparison;
  link.language = languageCode(state.view.language);
  if (state.lesson() >= 0) {
    link.lesson = state.lesson() + 1;
    ViewOptions lessonView;  // the lesson's scene and view as it starts them: one read of its example
    link.baseScene = lessonScene(state.lesson(), &lessonView);
    link.baseline = lessonView.comparison;
  }
  return link;
}

void sharePageLink(const ViewerState& state) {
  const SharedLink shared = sharedLink(browser::pageAddress(), state.scene, linkView(state));
  // Too long with the equation in it: said in the link box, with what to do instead.
  const std::string leftOut =
      shared.equationLeftOut
          ? std::string(" ") + tr("(without your equation, too long for a link: save the scene "
                                  "as a file to share it)")
          : "";
  browser::shareLink(
      shared.link, {tr("Copying the link…"), tr("Link copied to the clipboard:") + leftOut,
                    tr("Copy this link (the browser did not allow the clipboard):") + leftOut, tr("close")});
}

std::string PageFiles::share(const ViewerState& state) {
  sharePageLink(state);
  return tr("the link is under the page (and on the clipboard where the browser allows)");
}

}  // namespace eggshade
