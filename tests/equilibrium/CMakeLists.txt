adem_test(test_equilibrium unit adem_equilibrium SOURCES
  test_balance.cpp
  test_solver.cpp
  test_tally.cpp
  test_report.cpp
)
adem_test(test_equilibrium_dem validation adem_equilibrium SOURCES
  test_dem.cpp
)
add_test(NAME equilibrium_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_equilibrium.sh $<TARGET_FILE:adem>)
set_tests_properties(equilibrium_cli PROPERTIES LABELS regression)
