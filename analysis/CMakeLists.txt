# adem_analysis: packing analysis — readers (packing.h5, CSV, XYZ, LAMMPS dump), structure (φ, Z, P(Z), g(r),
# network), height profiles φ(z), Z(z) and the readings of the slab φ, force distributions and tail fits, ensemble
# fits over runs, reports (JSON, tables, CSV), the (E, e) calibration against a sweep (surrogate fit + NLopt).
add_library(adem_analysis
  packing.cpp
  neighbours.cpp
  least_squares.cpp
  structure.cpp
  profile.cpp
  forces.cpp
  ensemble.cpp
  readers.cpp
  report.cpp
  calibration.cpp
  study.cpp
  scene_packing.cpp
)
target_include_directories(adem_analysis PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(adem_analysis PUBLIC adem_dem GSL::gsl NLopt::nlopt_cxx nlohmann_json::nlohmann_json adem_options
                      PRIVATE adem_warnings)
