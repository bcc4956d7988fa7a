# doe: design of experiments, knowing nothing of discharges: plans (Box-Behnken, factorial,
# central composite), resumable batch runs, quadratic response surfaces, ANOVA, desirability.
file(GLOB DOE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(bpm_doe ${DOE_SOURCES})
add_library(bpmcal::doe ALIAS bpm_doe)
# Boost.Math (header-only, Debian libboost-math-dev): the F distribution of the ANOVA.
find_package(Boost 1.74 REQUIRED)
target_link_libraries(bpm_doe PUBLIC bpmcal::util PRIVATE Boost::headers)
bpmcal_target_defaults(bpm_doe)
