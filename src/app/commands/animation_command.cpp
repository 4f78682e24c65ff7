// `eggshade render --animate`: K frames drawn headless as `render` draws one, each through the
// scene core/animation_export.hpp asks for, encoded as they come, and written atomically at the
// end (the viewer's File > Export animation goes through the same AnimationExport).
#include <utility>

#include "app/commands/commands.hpp"
#include "app/commands/headless_session.hpp"
#include "core/animation.hpp"
#include "core/animation_export.hpp"

namespace eggshade {

int runRenderAnimation(const Invocation& inv) {
  return guarded([&] {
    refuseOutputOverInput(inv.output, inv.common);
    const AnimationRequest& animation = *inv.animation;
    // The parser took only a .gif or a .png with --animate (docs/command-line.md, "Animations").
    const AnimationFormat format = animationFormatOf(inv.output).value_or(AnimationFormat::Apng);
    Scene scene = loadScene(inv.common);  // a bad scene file is said before the GL starts
    HeadlessSession session(inv.common);
    session.compileEquation(scene);
    AnimationExport exported(std::move(scene), animation.kind, animation.frames, animation.fps, format);
    while (!exported.complete()) {
      session.draw(session.plan(exported.nextScene()));
      exported.addFrame(session.target().read());
      session.checkGl("render --animate");  // a failed frame stops the export, with nothing written
    }
    exported.write(inv.output);
    return 0;
  });
}

}  // namespace eggshade
