# adem_equilibrium: two-particle mechanical equilibrium (closed forms, NLopt solver, diagram, DEM cross-check,
# the reports of adem equilibrium).
add_library(adem_equilibrium
  balance.cpp
  solver.cpp
  diagram.cpp
  dynamics.cpp
  report.cpp
)
target_link_libraries(adem_equilibrium PUBLIC adem_twobody adem_io adem_options NLopt::nlopt_cxx
                      nlohmann_json::nlohmann_json PRIVATE adem_warnings)
