# End-to-end tests of the report page in headless Chromium (driven by playwright-core).
# run.sh installs what it needs when it can and otherwise skips with a message. The pages,
# screenshots and frame timings stay in <build>/tests/browser/artifacts.
add_executable(choreoseg_report_fixture report_fixture.cpp)
target_link_libraries(choreoseg_report_fixture PRIVATE choreoseg_cli)
choreoseg_target_defaults(choreoseg_report_fixture)

add_test(NAME browser.report
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run.sh
                 --choreoseg $<TARGET_FILE:choreoseg>
                 --fixture $<TARGET_FILE:choreoseg_report_fixture>
                 --out ${CMAKE_CURRENT_BINARY_DIR}/artifacts
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# COST: one of the longest tests (npm, Chromium), so a cold ctest -j starts it first instead of
# leaving it alone at the end.
set_tests_properties(browser.report PROPERTIES LABELS browser TIMEOUT 300 COST 1000
                     SKIP_REGULAR_EXPRESSION "browser tests skipped")
