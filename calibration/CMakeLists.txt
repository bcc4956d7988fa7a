# calibration: fertilizer block, compression test, instrument import, Ceres fit.
file(GLOB CALIBRATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
add_library(bpm_calibration ${CALIBRATION_SOURCES})
add_library(bpmcal::calibration ALIAS bpm_calibration)
target_include_directories(bpm_calibration PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(bpm_calibration PUBLIC bpmcal::bond_model Ceres::ceres
  SUNDIALS::cvode SUNDIALS::kinsol SUNDIALS::nvecserial SUNDIALS::sunlinsoldense SUNDIALS::sunmatrixdense)
bpmcal_target_defaults(bpm_calibration)
