// The desktop's user files: written in place, nothing more to do.
#include "platform/user_files.hpp"

namespace eggshade {

std::string handOverUserFile(const std::string& path) { return path; }

}  // namespace eggshade
