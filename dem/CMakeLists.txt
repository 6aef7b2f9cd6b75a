# adem_dem: the DEM module — contact laws (pure functions), the two-body test bed, I/O.
add_library(adem_dem
  common/check.cpp
  contact/material.cpp
  contact/jkr.cpp
  contact/pair.cpp
  contact/timescales.cpp
  twobody/two_body.cpp
  twobody/experiments.cpp
  io/atomic_file.cpp
  io/h5.cpp
)
target_include_directories(adem_dem PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(adem_dem PUBLIC adem_options Eigen3::Eigen HDF5::HDF5 PRIVATE adem_warnings)
target_sources(adem_dem PRIVATE
  core/cell_grid.cpp
  core/rigid_body.cpp
  core/force_pass.cpp
  core/sleep.cpp
  core/flights.cpp
  io/checkpoint.cpp
  scene/config.cpp
  scene/deposition.cpp
  io/packing_writer.cpp
)
target_link_libraries(adem_dem PUBLIC nlohmann_json::nlohmann_json PRIVATE tomlplusplus::tomlplusplus)
