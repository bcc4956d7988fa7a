# discharge: spiral grooved wheel geometry, discharge runs, metrics, design of experiments.
file(GLOB DISCHARGE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
add_library(bpm_discharge ${DISCHARGE_SOURCES})
add_library(bpmcal::discharge ALIAS bpm_discharge)
target_include_directories(bpm_discharge PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(bpm_discharge PUBLIC bpmcal::bond_model)
bpmcal_target_defaults(bpm_discharge)
