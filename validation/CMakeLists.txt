# adem_validation: the named validation cases of docs/validation.md, their reports and estimates (adem validate),
# and the held-out verification of a calibration (adem calibrate --verify).
add_library(adem_validation cases.cpp packing_cases.cpp known_differences.cpp runner.cpp estimate.cpp held_out.cpp)
target_link_libraries(adem_validation PUBLIC adem_dem adem_equilibrium adem_analysis adem_workflow adem_options
                      PRIVATE adem_warnings tomlplusplus::tomlplusplus)
