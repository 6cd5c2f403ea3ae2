#include "stegnav/results/report_assets.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "stegnav/core/data_paths.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/results/report_files.hpp"

namespace stegnav::results {

const std::string& report_template(const std::string& name) {
  static std::mutex mutex;
  static std::map<std::string, std::string> texts;
  std::lock_guard<std::mutex> lock(mutex);
  const auto found = texts.find(name);
  if (found != texts.end()) return found->second;
  const std::string path = resolve_data_path("templates/report/" + name);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(cat(path, ": cannot open the report template"));
  std::stringstream text;
  text << in.rdbuf();
  return texts.emplace(name, text.str()).first->second;
}

const std::string& report_css() { return report_template("report.css"); }
const std::string& report_js() { return report_template("report.js"); }

void write_report_assets(const std::string& out_dir) {
  const std::string folder = out_dir + "/assets";
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw Error(cat(folder, ": cannot create: ", ec.message()));
  write_report_file(folder + "/report.css", report_css());
  write_report_file(folder + "/report.js", report_js());
}

}  // namespace stegnav::results
