#include "stegnav/eval/report_assets.hpp"

#include <filesystem>

#include "stegnav/core/error.hpp"
#include "stegnav/eval/report_files.hpp"

namespace stegnav::eval {

const char* report_css() {
  return R"CSS(/* stegnav report */
:root { --ink: #1d1f24; --muted: #5b6270; --line: #d8dce3; --panel: #f5f7fa; --accent: #2456a6;
        --ok: #1c7c3a; --bad: #b3261e; --warn: #8a5a00; }
* { box-sizing: border-box; }
body { margin: 0; font: 15px/1.45 system-ui, -apple-system, "Segoe UI", Roboto, sans-serif; color: var(--ink);
       background: #fff; }
main { max-width: 1180px; margin: 0 auto; padding: 18px 22px 48px; }
h1 { font-size: 1.5em; margin: 0.2em 0 0.4em; }
h2 { font-size: 1.25em; margin: 1.6em 0 0.5em; border-bottom: 1px solid var(--line); padding-bottom: 0.2em; }
h3 { font-size: 1.05em; margin: 1.2em 0 0.4em; }
a { color: var(--accent); }
nav.crumbs { font-size: 0.92em; margin-bottom: 0.6em; }
nav.crumbs a { margin-right: 1em; }
.note { background: #fff6e0; border-left: 4px solid var(--warn); padding: 6px 10px; margin: 8px 0; }
.muted { color: var(--muted); }
.ok { color: var(--ok); font-weight: 600; }
.bad { color: var(--bad); font-weight: 600; }
.badge { display: inline-block; padding: 0 7px; border-radius: 9px; font-size: 0.82em; background: var(--panel);
         border: 1px solid var(--line); margin-left: 4px; }
.badge.bad { background: #fdecea; border-color: #f3b8b3; }
.badge.ok { background: #e8f5ec; border-color: #b2dbbf; }
dl.facts { display: grid; grid-template-columns: max-content 1fr; gap: 2px 14px; margin: 0.4em 0; }
dl.facts dt { color: var(--muted); }
dl.facts dd { margin: 0; overflow-wrap: anywhere; }
table { border-collapse: collapse; margin: 0.6em 0 1em; font-size: 0.92em; }
th, td { border-bottom: 1px solid var(--line); padding: 3px 8px; text-align: left; vertical-align: top; }
thead th { background: var(--panel); }
tr.rule td { border-top: 2px solid #9aa3b1; }
table.paper caption { caption-side: top; text-align: left; padding: 4px 0; color: var(--muted); max-width: 1100px; }
table.paper td:not(:first-child) { text-align: right; }
.mark-yes { color: var(--ok); }
.mark-no { color: var(--bad); }
table.sortable th button { font: inherit; font-weight: 600; background: none; border: 0; padding: 0; cursor: pointer;
                           color: var(--ink); }
table.sortable th[aria-sort="ascending"] button::after { content: " \25B2"; }
table.sortable th[aria-sort="descending"] button::after { content: " \25BC"; }
table.subtasks td.num { text-align: right; font-variant-numeric: tabular-nums; }
table.subtasks tr[hidden] { display: none; }
.filters { display: flex; flex-wrap: wrap; gap: 12px; align-items: center; margin: 0.5em 0; }
.filters label { font-size: 0.92em; color: var(--muted); }
.filters select { font: inherit; margin-left: 4px; max-width: 16em; }
.chart { margin: 0.5em 0 1em; max-width: 640px; }
.chart .bar-row { display: grid; grid-template-columns: 230px 1fr 40px; gap: 8px; align-items: center; margin: 3px 0; }
.chart .bar { background: #c0392b; height: 16px; border-radius: 2px; min-width: 1px; }
.chart .bar.zero { background: transparent; }
.chart .count { text-align: right; font-variant-numeric: tabular-nums; }
figure { margin: 0.6em 0; }
figure.chart-figure img { max-width: 640px; }
table.glance td.num { text-align: right; }
figure img { max-width: 100%; border: 1px solid var(--line); }
figcaption { font-size: 0.88em; color: var(--muted); }
.maps { display: flex; flex-wrap: wrap; gap: 18px; align-items: flex-start; }
.maps figure { flex: 1 1 420px; }
section.decision { border: 1px solid var(--line); border-radius: 6px; padding: 6px 12px 10px; margin: 12px 0; }
section.decision.chosen-target { border-left: 5px solid var(--ok); }
section.decision.chosen-other { border-left: 5px solid var(--bad); }
section.decision h3 { margin: 0.3em 0; }
.call { border-top: 1px dashed var(--line); margin-top: 8px; padding-top: 6px; }
pre { background: var(--panel); border: 1px solid var(--line); padding: 6px 8px; white-space: pre-wrap;
      overflow-wrap: anywhere; font-size: 0.85em; max-height: 420px; overflow: auto; margin: 4px 0; }
.thumbs { display: flex; flex-wrap: wrap; gap: 6px; margin: 4px 0; }
.thumbs figure { margin: 0; }
.thumbs img { width: 150px; height: auto; display: block; }
.query-image { max-width: 360px; }
details > summary { cursor: pointer; color: var(--accent); }
)CSS";
}

const char* report_js() {
  return R"JS(// stegnav report: sortable and filterable subtask tables (no library).
(function () {
  'use strict';

  function sortKey(cell) {
    var raw = cell.hasAttribute('data-sort') ? cell.getAttribute('data-sort') : cell.textContent.trim();
    var number = Number(raw);
    return { text: raw.toLowerCase(), number: raw !== '' && !isNaN(number) ? number : null };
  }

  function compareKeys(a, b) {
    if (a.number !== null && b.number !== null) return a.number - b.number;
    return a.text < b.text ? -1 : a.text > b.text ? 1 : 0;
  }

  function sortTable(table, column, th) {
    var body = table.tBodies[0];
    var ascending = th.getAttribute('aria-sort') !== 'ascending';
    var rows = Array.prototype.slice.call(body.rows).map(function (row, position) {
      return { row: row, key: sortKey(row.cells[column]), position: position };
    });
    rows.sort(function (a, b) {
      var order = compareKeys(a.key, b.key);
      if (order === 0) return a.position - b.position;
      return ascending ? order : -order;
    });
    rows.forEach(function (item) { body.appendChild(item.row); });
    Array.prototype.forEach.call(table.tHead.querySelectorAll('th'), function (other) {
      other.removeAttribute('aria-sort');
    });
    th.setAttribute('aria-sort', ascending ? 'ascending' : 'descending');
  }

  function makeSortable(table) {
    var headers = table.tHead.rows[table.tHead.rows.length - 1].cells;
    Array.prototype.forEach.call(headers, function (th, column) {
      var button = th.querySelector('button');
      if (!button) return;
      button.addEventListener('click', function () { sortTable(table, column, th); });
    });
  }

  function applyFilters(block) {
    var table = document.getElementById(block.getAttribute('data-table'));
    if (!table) return;
    var selects = block.querySelectorAll('select[data-filter]');
    var shown = 0;
    Array.prototype.forEach.call(table.tBodies[0].rows, function (row) {
      var visible = true;
      Array.prototype.forEach.call(selects, function (select) {
        if (select.value !== '' && row.getAttribute('data-' + select.getAttribute('data-filter')) !== select.value) {
          visible = false;
        }
      });
      row.hidden = !visible;
      if (visible) shown += 1;
    });
    var count = block.querySelector('.shown-count');
    if (count) count.textContent = shown + ' of ' + table.tBodies[0].rows.length + ' subtasks shown';
  }

  function makeFilterable(block) {
    Array.prototype.forEach.call(block.querySelectorAll('select[data-filter]'), function (select) {
      select.addEventListener('change', function () { applyFilters(block); });
    });
    applyFilters(block);
  }

  document.addEventListener('DOMContentLoaded', function () {
    Array.prototype.forEach.call(document.querySelectorAll('table.sortable'), makeSortable);
    Array.prototype.forEach.call(document.querySelectorAll('.filters[data-table]'), makeFilterable);
  });
})();
)JS";
}

void write_report_assets(const std::string& out_dir) {
  const std::string folder = out_dir + "/assets";
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw Error(cat(folder, ": cannot create: ", ec.message()));
  write_report_file(folder + "/report.css", report_css());
  write_report_file(folder + "/report.js", report_js());
}

}  // namespace stegnav::eval
