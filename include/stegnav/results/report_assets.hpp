#pragma once
// The templates of `stegnav report`'s pages, written for this project (no
// library, nothing fetched when a page is viewed), kept as files under the
// data root (core/data_paths.hpp), templates/report/: report.css and
// report.js (copied to DIR/assets/), page_begin.html and page_end.html (each
// page's head and tail, with {{title}} and {{root}} filled in).
#include <string>

namespace stegnav::results {

// The text of templates/report/<name>, read once a process; throws
// stegnav::Error naming the file when it is missing.
const std::string& report_template(const std::string& name);

// The CSS of every page.
const std::string& report_css();
// The JavaScript of every page: sorting a table.sortable by a click on a
// header button, and filtering its rows with the <select data-filter=KEY>
// controls of the .filters block naming it (data-table = the table's id):
// a row is shown when, for every control with a value, its data-KEY equals
// that value; the .shown-count element says how many rows are shown.
const std::string& report_js();

// Writes both into out_dir/assets/ (created); throws stegnav::Error naming the file.
void write_report_assets(const std::string& out_dir);

}  // namespace stegnav::results
