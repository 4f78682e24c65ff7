// `eggshade render --animate`: K frames drawn headless as `render` draws one, each through the
// scene core/animation.hpp makes of it, encoded as they come, and written atomically at the end.
#include "app/commands/commands.hpp"
#include "app/commands/headless_session.hpp"
#include "core/animation.hpp"
#include "core/animation_file.hpp"
#include "core/atomic_file.hpp"

namespace eggshade {

int runRenderAnimation(const Invocation& inv) {
  return guarded([&] {
    refuseOutputOverInput(inv.output, inv.common);
    const AnimationRequest& animation = *inv.animation;
    // The parser took only a .gif or a .png with --animate (docs/command-line.md, "Animations").
    const AnimationFormat format = animationFormatOf(inv.output).value_or(AnimationFormat::Apng);
    const Scene scene = loadScene(inv.common);
    HeadlessSession session(inv.common);
    session.compileEquation(scene);
    const std::unique_ptr<AnimationEncoder> encoder =
        makeAnimationEncoder(format, animation.frames, animation.fps);
    for (int k = 0; k < animation.frames; ++k) {
      session.draw(session.plan(animationFrame(scene, animation.kind, k, animation.frames)));
      encoder->addFrame(session.target().read());
      session.checkGl("render --animate");  // a failed frame stops the export, with nothing written
    }
    writeFileAtomically(inv.output, encoder->finish());
    return 0;
  });
}

}  // namespace eggshade
