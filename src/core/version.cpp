#include "stegnav/core/version.hpp"

namespace stegnav {

std::string version_string() { return std::string(STEGNAV_VERSION) + " (git " + STEGNAV_GIT_REVISION + ")"; }
std::string git_revision() { return STEGNAV_GIT_REVISION; }

}  // namespace stegnav
