# The report's browser test (tests/system/report_browser_test.py): a tiny
# split (one small house, one episode) evaluated by STEGNav with the offline
# reasoner and --trace-images, `stegnav report` on it, then the site checked
# in headless Chromium over WebDriver. Debian's python3-selenium lives in
# /usr/lib/python3/dist-packages, which only /usr/bin/python3 sees, so that
# interpreter comes first. Without chromium, chromium-driver or
# python3-selenium (scripts/deps.sh browser) the script exits 77: skipped.
find_program(STEGNAV_REPORT_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT STEGNAV_REPORT_PYTHON3)
  find_program(STEGNAV_REPORT_PYTHON3 python3)
endif()
if(STEGNAV_REPORT_PYTHON3)
  set(stegnav_report_browser_test "system: report opens in headless Chromium, filters and shows subtask pages")
  add_test(NAME "${stegnav_report_browser_test}"
           COMMAND ${STEGNAV_REPORT_PYTHON3} ${CMAKE_CURRENT_LIST_DIR}/report_browser_test.py
                   --stegnav $<TARGET_FILE:stegnav> --source-dir ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties("${stegnav_report_browser_test}" PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS system)
else()
  message(STATUS "python3 not found: the report's browser test is not added")
endif()
