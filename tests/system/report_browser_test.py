#!/usr/bin/env python3
"""The report site in a real browser (tests/system/report_browser.cmake).

Generates a tiny split in a temporary folder (one small house, one GOAT
episode), evaluates STEGNav on it with the offline reasoner and
--trace-images, runs `stegnav report`, then opens the site from file:// in
headless Chromium through selenium and checks:
  - the index loads with no SEVERE console entry;
  - its subtask table has exactly one row per line of subtasks.jsonl;
  - choosing an error category in the filter shows exactly the failed
    subtasks of that category (and "none" exactly the successes);
  - a header click sorts the table by SPL;
  - a subtask page shows each decision of its trace and each prompt image,
    and every <img> on it has loaded (naturalWidth > 0);
  - a screenshot of each page is not blank (more than one colour).
Exit 0 when every check passes, 1 at the first that fails, 77 (skipped)
when chromium, chromedriver or selenium is missing.
"""
import argparse
import json
import os
import struct
import subprocess
import sys
import tempfile
import time
import zlib

SKIP = 77
CHROMIUM = "/usr/bin/chromium"
CHROMEDRIVER = "/usr/bin/chromedriver"
WAIT_SECONDS = 20          # every wait for the page
COMMAND_SECONDS = 300      # every stegnav command


class CheckFailed(Exception):
    pass


def check(condition, message):
    if not condition:
        raise CheckFailed(message)


def log(message):
    print("report-browser: " + message, flush=True)


def run(stegnav, source_dir, *arguments):
    started = time.monotonic()
    result = subprocess.run([stegnav, *arguments], cwd=source_dir, capture_output=True, text=True,
                            timeout=COMMAND_SECONDS)
    seconds = time.monotonic() - started
    if result.returncode != 0:
        raise CheckFailed("stegnav %s exited %d: %s" % (arguments[0], result.returncode, result.stderr.strip()))
    log("stegnav %s: %.1f s" % (arguments[0], seconds))
    return seconds


def read_jsonl(path):
    with open(path, encoding="utf-8") as f:
        return [json.loads(line) for line in f if line.strip()]


def png_pixels(data):
    """Decodes an 8-bit RGB or RGBA PNG (what Chromium's screenshots are) into rows of pixel tuples."""
    check(data[:8] == b"\x89PNG\r\n\x1a\n", "the screenshot is not a PNG")
    pos, idat, width, height, channels = 8, b"", 0, 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            check(depth == 8 and colour in (2, 6) and interlace == 0, "unexpected PNG format %d/%d" % (depth, colour))
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * channels
    previous = bytearray(stride)
    rows = []
    for y in range(height):
        start = y * (stride + 1)
        kind, line = raw[start], bytearray(raw[start + 1:start + 1 + stride])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = previous[i]
            c = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + a) & 0xFF
            elif kind == 2:
                line[i] = (line[i] + b) & 0xFF
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 0xFF
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 0xFF
        rows.append(bytes(line))
        previous = line
    return width, height, channels, rows


def check_not_blank(driver, name, out_dir):
    png = driver.get_screenshot_as_png()
    with open(os.path.join(out_dir, name + ".png"), "wb") as f:
        f.write(png)
    width, height, channels, rows = png_pixels(png)
    counts = {}
    for row in rows[::4]:  # every fourth row and pixel is plenty
        for x in range(0, width * channels, 4 * channels):
            pixel = row[x:x + 3]
            counts[pixel] = counts.get(pixel, 0) + 1
    total = sum(counts.values())
    most = max(counts.values())
    check(len(counts) > 1, "%s: the screenshot is one colour" % name)
    check(total - most >= 0.005 * total, "%s: the screenshot is almost blank (%d of %d pixels not background)"
          % (name, total - most, total))
    log("%s: screenshot %dx%d, %d colours, %.1f%% not background" % (name, width, height, len(counts),
                                                                     100.0 * (total - most) / total))


def check_console(driver, page):
    severe = [entry for entry in driver.get_log("browser") if entry.get("level") == "SEVERE"]
    check(not severe, "%s: console errors: %s" % (page, severe))


def load(driver, url, ready_script):
    from selenium.common.exceptions import TimeoutException
    from selenium.webdriver.support.ui import WebDriverWait
    driver.get(url)
    try:
        WebDriverWait(driver, WAIT_SECONDS).until(
            lambda d: d.execute_script("return document.readyState") == "complete" and d.execute_script(ready_script))
    except TimeoutException:
        raise CheckFailed("%s did not finish loading within %d s" % (url, WAIT_SECONDS))


def visible_keys(driver):
    keys = set()
    for row in driver.find_elements("css selector", "table.subtasks tbody tr"):
        if row.is_displayed():
            keys.add((row.get_attribute("data-episode"), int(row.get_attribute("data-index"))))
    return keys


def choose_filter(driver, key, value, expected):
    from selenium.common.exceptions import TimeoutException
    from selenium.webdriver.support.ui import Select, WebDriverWait
    Select(driver.find_element("css selector", "select[data-filter=%s]" % key)).select_by_value(value)
    try:
        WebDriverWait(driver, WAIT_SECONDS).until(lambda d: visible_keys(d) == expected)
    except TimeoutException:
        raise CheckFailed("filter %s = %r shows %s, expected %s" % (key, value, sorted(visible_keys(driver)),
                                                                  sorted(expected)))


def check_index(driver, site, lines):
    load(driver, "file://" + os.path.join(site, "index.html"),
         "var c = document.querySelector('.shown-count'); return !!c && / of /.test(c.textContent);")
    check_console(driver, "index.html")
    rows = driver.find_elements("css selector", "table.subtasks tbody tr")
    check(len(rows) == len(lines), "the subtask table has %d rows for %d lines of subtasks.jsonl"
          % (len(rows), len(lines)))
    every = {(line["episode"], line["index"]) for line in lines}
    check(visible_keys(driver) == every, "the rows are not the subtasks of subtasks.jsonl")
    log("index: %d rows for %d subtask lines" % (len(rows), len(lines)))

    # the error filter: each category shows exactly its failed subtasks
    options = [o.get_attribute("value") for o in
               driver.find_elements("css selector", "select[data-filter=error] option") if o.get_attribute("value")]
    failed = {}
    for line in lines:
        if not line["success"]:
            failed.setdefault(line["error_category"], set()).add((line["episode"], line["index"]))
    checked = 0
    for category in options:
        if category == "none":
            expected = {(l["episode"], l["index"]) for l in lines if l["success"]}
        else:
            expected = failed.get(category, set())
        choose_filter(driver, "error", category, expected)
        checked += bool(expected)
    check(checked > 0, "no error category had a subtask to show")
    for category in failed:
        check(category in options, "the error filter offers no %s" % category)
    choose_filter(driver, "error", "", every)
    log("index: error filter checked for %d categories (%d with subtasks)" % (len(options), checked))

    # a header click sorts by SPL, ascending then descending
    header = driver.find_element("xpath", "//table[contains(@class,'subtasks')]//th[button[text()='SPL (%)']]/button")
    spl_column = [th.text for th in driver.find_elements("css selector", "table.subtasks thead th")].index("SPL (%)")

    def spl_values():
        return [float(row.find_elements("css selector", "td")[spl_column].get_attribute("data-sort"))
                for row in driver.find_elements("css selector", "table.subtasks tbody tr")]
    header.click()
    check(spl_values() == sorted(spl_values()), "a click on SPL did not sort ascending")
    header.click()
    check(spl_values() == sorted(spl_values(), reverse=True), "a second click on SPL did not sort descending")
    check_not_blank(driver, "index", site)


def check_subtask_page(driver, site, run_dir, lines):
    # the first failed subtask (else the first), through its link in the table
    line = next((l for l in lines if not l["success"]), lines[0])
    row = driver.find_element("css selector", "table.subtasks tbody tr[data-episode='%s'][data-index='%d']"
                              % (line["episode"], line["index"]))
    href = row.find_element("css selector", "a").get_attribute("href")
    scene_stem = os.path.splitext(os.path.basename(line["scene"]))[0]
    with open(os.path.join(run_dir, "traces", "%s__%s.json" % (scene_stem, line["episode"])), encoding="utf-8") as f:
        trace = json.load(f)
    entry = next(s for s in trace["subtasks"] if s["index"] == line["index"])
    images = sum(len(p.get("image_files", [])) for d in entry["decisions"] for p in d["prompts"])
    load(driver, href, "return Array.prototype.every.call(document.images, function (i) { return i.complete; });")
    check_console(driver, href)
    decisions = driver.find_elements("css selector", "section.decision")
    check(len(decisions) == len(entry["decisions"]), "%s shows %d decisions of %d in the trace"
          % (href, len(decisions), len(entry["decisions"])))
    thumbs = driver.find_elements("css selector", "section.decision .thumbs img")
    check(images > 0, "the trace of that subtask names no prompt image (was --trace-images given?)")
    check(len(thumbs) == images, "%s shows %d prompt images of %d in the trace" % (href, len(thumbs), images))
    broken = driver.execute_script(
        "return Array.prototype.filter.call(document.images, function (i) { return !(i.naturalWidth > 0); })"
        ".map(function (i) { return i.getAttribute('src'); });")
    check(not broken, "%s: images that did not load: %s" % (href, broken[:5]))
    maps = driver.find_elements("css selector", ".maps img")
    check(len(maps) == 2, "%s shows %d maps, expected the trajectory map and the agent's map" % (href, len(maps)))
    log("subtask page: %d decisions, %d prompt images, %d images loaded"
        % (len(decisions), len(thumbs), driver.execute_script("return document.images.length")))
    check_not_blank(driver, "subtask", site)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--stegnav", required=True, help="the built stegnav binary")
    parser.add_argument("--source-dir", required=True, help="the source tree (configs/ is read from it)")
    parser.add_argument("--keep", help="build the split, run and site in this folder and keep them")
    args = parser.parse_args()

    missing = [path for path in (CHROMIUM, CHROMEDRIVER) if not os.access(path, os.X_OK)]
    try:
        import selenium  # noqa: F401
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service
    except ImportError:
        missing.append("python3-selenium (for %s)" % sys.executable)
    if missing:
        print("SKIPPED: the report's browser test needs chromium, chromium-driver and python3-selenium "
              "(scripts/deps.sh browser); missing: " + ", ".join(missing), flush=True)
        return SKIP

    started = time.monotonic()
    with tempfile.TemporaryDirectory(prefix="stegnav-report-browser-") as scratch:
        root = os.path.abspath(args.keep) if args.keep else scratch
        os.makedirs(root, exist_ok=True)
        stegnav, source = os.path.abspath(args.stegnav), args.source_dir
        run_dir, site = os.path.join(root, "run"), os.path.join(root, "site")
        run(stegnav, source, "gen-scenes", "--out", root, "--count", "1", "--seed", "11", "--min-rooms", "3",
            "--max-rooms", "4")
        run(stegnav, source, "gen-episodes", "--scenes", os.path.join(root, "scenes", "val"), "--out",
            os.path.join(root, "episodes"), "--kind", "goat", "--episodes-per-scene", "1", "--seed", "3")
        run(stegnav, source, "eval", "--config", "configs/default.json", "--scenes", os.path.join(root, "scenes"),
            "--episodes", os.path.join(root, "episodes"), "--out", run_dir, "--threads", "1", "--trace-images")
        report_seconds = run(stegnav, source, "report", run_dir, "--out", site)
        lines = read_jsonl(os.path.join(run_dir, "subtasks.jsonl"))
        check(lines, "the run wrote no subtask lines")

        options = webdriver.ChromeOptions()
        for argument in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
                         "--disable-component-update", "--disable-sync", "--no-first-run",
                         "--window-size=1280,900", "--user-data-dir=" + os.path.join(scratch, "chromium-profile")):
            options.add_argument(argument)
        options.binary_location = CHROMIUM
        options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
        browser_started = time.monotonic()
        driver = webdriver.Chrome(service=Service(executable_path=CHROMEDRIVER), options=options)
        try:
            driver.set_page_load_timeout(60)
            check_index(driver, site, lines)
            check_subtask_page(driver, site, run_dir, lines)
        finally:
            driver.quit()
        log("report generation %.1f s, browser checks %.1f s, total %.1f s"
            % (report_seconds, time.monotonic() - browser_started, time.monotonic() - started))
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except CheckFailed as failure:
        print("report-browser: FAILED: %s" % failure, flush=True)
        sys.exit(1)
