#pragma once
// Where the harness's own data files are found (configs/: prompts, priors,
// profiles; share/report/: the report's templates), never the working
// directory. The data root is, in this order:
//   1. $STEGNAV_DATA_DIR, when set;
//   2. the installed share folder beside the binary, <exe>/../share/stegnav
//      (cmake --install puts configs/ and report/ there);
//   3. the source tree the binary was built from.
// A relative path in a config (prompts_dir, priors_path, ...) names a file
// under the data root; an absolute one is used as it is.
#include <string>

namespace stegnav {

// The data root (absolute, no trailing '/'); throws stegnav::Error when no
// candidate holds a configs/ folder, naming those tried.
std::string data_root();
// `path` when absolute, else data_root() + "/" + path.
std::string resolve_data_path(const std::string& path);

}  // namespace stegnav
