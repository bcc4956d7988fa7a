# util: what every module may use and that knows nothing of DEM: the error type, atomic and
# partial files, run-folder locks, SHA-256, strict TOML reading, run manifests, Vec3, SVG plots
# and their axes.
file(GLOB UTIL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(bpm_util ${UTIL_SOURCES})
add_library(bpmcal::util ALIAS bpm_util)
target_include_directories(bpm_util PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated>)
target_link_libraries(bpm_util PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  tomlplusplus::tomlplusplus)
bpmcal_target_defaults(bpm_util)
# PNG and PDF beside the SVG plots (plot_export.h): librsvg renders the SVG through cairo, so all
# three come from one drawing. Optional: without librsvg2-dev/libcairo2-dev only SVG is written.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(BPM_RSVG QUIET IMPORTED_TARGET GLOBAL librsvg-2.0>=2.52 cairo-pdf cairo-png)
endif()
if(BPM_RSVG_FOUND)
  target_link_libraries(bpm_util PRIVATE PkgConfig::BPM_RSVG)
  target_compile_definitions(bpm_util PRIVATE BPMCAL_HAVE_RSVG=1)
else()
  message(STATUS "librsvg/cairo not found: plots are written as SVG only (scripts/setup installs them)")
endif()
