#pragma once
// The style sheet and the script of `stegnav report`'s pages, written for
// this project (no library, nothing fetched when a page is viewed): they go
// to DIR/assets/report.css and DIR/assets/report.js.
#include <string>

namespace stegnav::eval {

// The CSS of every page.
const char* report_css();
// The JavaScript of every page: sorting a table.sortable by a click on a
// header button, and filtering its rows with the <select data-filter=KEY>
// controls of the .filters block naming it (data-table = the table's id):
// a row is shown when, for every control with a value, its data-KEY equals
// that value; the .shown-count element says how many rows are shown.
const char* report_js();

// Writes both into out_dir/assets/ (created); throws stegnav::Error naming the file.
void write_report_assets(const std::string& out_dir);

}  // namespace stegnav::eval
