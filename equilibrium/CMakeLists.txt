# adem_equilibrium: two-particle mechanical equilibrium (closed forms, NLopt solver, diagram, DEM cross-check).
add_library(adem_equilibrium
  balance.cpp
  solver.cpp
  diagram.cpp
  dynamics.cpp
)
target_link_libraries(adem_equilibrium PUBLIC adem_twobody adem_io adem_options NLopt::nlopt_cxx PRIVATE adem_warnings)
