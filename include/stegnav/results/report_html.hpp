#pragma once
// The HTML building blocks of `stegnav report` (report_site.hpp): escaping
// text taken from files, the frame every page shares, safe file names, and
// the paper's tables (table_format.hpp) as HTML tables.
#include <string>
#include <string_view>

#include "stegnav/results/table_format.hpp"

namespace stegnav::results {

// Text for an HTML element or a quoted attribute value: & < > " ' become
// entities; control characters other than tab, newline and carriage return
// (which HTML forbids) become U+FFFD.
std::string escape_html(std::string_view text);

// `value` with `decimals` digits after the point ("%.*f").
std::string fixed_text(double value, int decimals);

// A name safe in a file name and a URL: [A-Za-z0-9._-] kept, anything else '_';
// "_" when empty, never "." or "..".
std::string safe_file_name(std::string_view name);

// The frame of every page: doctype, <head> (UTF-8, title, no favicon request,
// `root`assets/report.css) and <body>; `root` leads from the page to the site
// folder ("" or "../").
std::string page_begin(std::string_view title, std::string_view root);
// Closes <main>, loads `root`assets/report.js, closes the document.
std::string page_end(std::string_view root);

// A paper table as <table class="paper">: its title and caption as the
// <caption>, the header groups as a colspan row, check and cross marks as
// ✓ and ✗, bold cells in <strong>, rules as a class on the row below.
std::string table_html(const Table& table);

}  // namespace stegnav::results
