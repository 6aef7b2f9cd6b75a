# The DEM module, one library per layer (README, "Architecture"; scripts/check-layers.sh enforces the includes):
#   adem_contact  dem/common + dem/contact: the contact laws as pure functions (Eigen only)
#   adem_core     dem/core: the engine's rooms — force pass, integrator, sleep and wake, flights
#   adem_twobody  dem/twobody: the two-body test bed on the production force pass and integrator
#   adem_io       dem/io: HDF5, atomic files, checkpoints, the packing.h5 schema
#   adem_scene    dem/scene: the deposition protocol, the scene keys (TOML), packing.h5 of a run
# adem_dem is all of them.
add_library(adem_contact
  common/check.cpp
  common/spelling.cpp
  contact/material.cpp
  contact/jkr.cpp
  contact/pair.cpp
  contact/timescales.cpp
)
target_include_directories(adem_contact PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(adem_contact PUBLIC adem_options Eigen3::Eigen PRIVATE adem_warnings)

set(ADEM_CORE_SOURCES core/cell_grid.cpp core/rigid_body.cpp core/force_pass.cpp core/sleep.cpp core/flights.cpp)
add_library(adem_core ${ADEM_CORE_SOURCES})
target_link_libraries(adem_core PUBLIC adem_contact PRIVATE adem_warnings OpenMP::OpenMP_CXX)

set(ADEM_TWOBODY_SOURCES twobody/two_body.cpp twobody/experiments.cpp)
add_library(adem_twobody ${ADEM_TWOBODY_SOURCES} twobody/report.cpp)
target_link_libraries(adem_twobody PUBLIC adem_core nlohmann_json::nlohmann_json PRIVATE adem_warnings)

if(ADEM_TESTS)
  # The same two layers with a deliberate fault in the force pass (the reaction on j halved): the two-body tests
  # run on it must fail (tests/twobody/CMakeLists.txt), which shows that they test the production pass.
  add_library(adem_core_faulty STATIC EXCLUDE_FROM_ALL ${ADEM_CORE_SOURCES})
  target_compile_definitions(adem_core_faulty PRIVATE ADEM_FAULT_HALF_REACTION)
  target_link_libraries(adem_core_faulty PUBLIC adem_contact PRIVATE adem_warnings OpenMP::OpenMP_CXX)
  add_library(adem_twobody_faulty STATIC EXCLUDE_FROM_ALL ${ADEM_TWOBODY_SOURCES})
  target_link_libraries(adem_twobody_faulty PUBLIC adem_core_faulty PRIVATE adem_warnings)
endif()

add_library(adem_io io/atomic_file.cpp io/h5.cpp io/checkpoint.cpp)
target_link_libraries(adem_io PUBLIC adem_core HDF5::HDF5 PRIVATE adem_warnings)

add_library(adem_scene scene/config.cpp scene/deposition.cpp scene/packing_file.cpp)
target_link_libraries(adem_scene PUBLIC adem_core adem_io nlohmann_json::nlohmann_json
                      PRIVATE adem_warnings tomlplusplus::tomlplusplus)

add_library(adem_dem INTERFACE)
target_link_libraries(adem_dem INTERFACE adem_contact adem_core adem_twobody adem_io adem_scene)
