adem_test(test_scene regression adem_dem SOURCES
  test_config.cpp
  test_deposition.cpp
  test_flight_reach.cpp
)
adem_test(test_scene_energy regression adem_dem SOURCES test_energy.cpp)
