# One test executable per file: tests/<module>/test_<unit>.cc -> test_<module>_<unit>.
include(GoogleTest)
# Per-test time limit (s): the sanitizer build (scripts/test-sanitize) runs 5-20x slower and raises it.
set(BPMCAL_TEST_TIMEOUT 600 CACHE STRING "ctest time limit of each test, seconds")
# Scratch folder of the tests (BPMCAL_TEST_TMP); tests that write into it directly need it to exist
# whichever test runs first in a fresh build folder.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/test_tmp)
foreach(module util bond_model calibration discharge doe apps)
  file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/test_*.cc)
  foreach(src ${TEST_SOURCES})
    get_filename_component(unit ${src} NAME_WE)
    string(REGEX REPLACE "^test_" "" unit ${unit})
    set(target test_${module}_${unit})
    add_executable(${target} ${src})
    target_link_libraries(${target} PRIVATE bpmcal::calibration bpmcal::discharge bpmcal::doe
      GTest::gtest GTest::gtest_main)
    target_compile_definitions(${target} PRIVATE
      BPMCAL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
      BPMCAL_BINARY="$<TARGET_FILE:bpmcal>"
      BPMCAL_TEST_TMP="${CMAKE_BINARY_DIR}/test_tmp")
    add_dependencies(${target} bpmcal)
    bpmcal_target_defaults(${target})
    gtest_discover_tests(${target} DISCOVERY_MODE PRE_TEST
      WORKING_DIRECTORY ${CMAKE_BINARY_DIR} PROPERTIES TIMEOUT ${BPMCAL_TEST_TIMEOUT})
  endforeach()
endforeach()
# The browser test decodes chromium's screenshot with cairo (the PNG reader bpm_util links for
# plot_export.h); without cairo it builds and fails, saying so.
if(TARGET test_apps_report_html_browser AND TARGET PkgConfig::BPM_RSVG)
  target_link_libraries(test_apps_report_html_browser PRIVATE PkgConfig::BPM_RSVG)
  target_compile_definitions(test_apps_report_html_browser PRIVATE BPMCAL_TEST_HAVE_CAIRO=1)
endif()
