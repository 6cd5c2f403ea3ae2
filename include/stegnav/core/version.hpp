#pragma once
#include <string>

namespace stegnav {

// "0.1.0 (git abc1234)": the version recorded in every result manifest.
std::string version_string();
std::string git_revision();

}  // namespace stegnav
