#include "stegnav/results/report_files.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "stegnav/core/error.hpp"
#include "stegnav/results/report_html.hpp"

namespace stegnav::results {

namespace fs = std::filesystem;

void write_report_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw Error(cat(path, ": cannot write: ", std::strerror(errno)));
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) throw Error(cat(path, ": write failed"));
}

ReportImages::ReportImages(std::string run_site_dir) : run_site_dir_(std::move(run_site_dir)) {}

std::string ReportImages::path_for(const std::string& name, std::string* href) {
  const fs::path folder = fs::path(run_site_dir_) / "images";
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw Error(cat(folder.string(), ": cannot create: ", ec.message()));
  *href = "images/" + safe_file_name(name);
  return (folder / safe_file_name(name)).string();
}

std::string ReportImages::copy(const std::string& source, const std::string& name) {
  const auto done = copied_.find(source);
  if (done != copied_.end()) return done->second;
  std::error_code ec;
  if (!fs::is_regular_file(source, ec)) return "";
  std::string href;
  const std::string target = path_for(name, &href);
  fs::copy_file(source, target, fs::copy_options::overwrite_existing, ec);
  if (ec) throw Error(cat(target, ": cannot copy ", source, ": ", ec.message()));
  copied_[source] = href;
  return href;
}

}  // namespace stegnav::results
