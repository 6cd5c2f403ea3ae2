#pragma once
// The files of `stegnav report`'s site: text written whole, and pictures
// copied beside the pages, each source once.
#include <map>
#include <string>

namespace stegnav::results {

// Writes `text` to `path`; throws stegnav::Error naming the file when it cannot.
void write_report_file(const std::string& path, const std::string& text);

// The pictures of one run's folder in the site: copied into <run folder>/images/.
class ReportImages {
 public:
  explicit ReportImages(std::string run_site_dir);

  // Copies `source` to images/<name> (name made safe) the first time it is
  // asked for; returns "images/<name>", relative to the run's folder, or ""
  // when `source` is not a file. Throws stegnav::Error when the copy fails.
  std::string copy(const std::string& source, const std::string& name);
  // The href of a picture written into images/<name> by the caller
  // (the folder is created).
  std::string path_for(const std::string& name, std::string* href);

  size_t copied() const { return copied_.size(); }

 private:
  std::string run_site_dir_;
  std::map<std::string, std::string> copied_;  // source -> href
};

}  // namespace stegnav::results
