adem_test(test_contact unit adem_dem SOURCES
  test_jkr.cpp
  test_hertz_damping.cpp
  test_laws.cpp
  test_model.cpp
  test_pair.cpp
  test_scaling.cpp
  test_spelling.cpp
)
