// stegnav report: sortable and filterable subtask tables (no library).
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
