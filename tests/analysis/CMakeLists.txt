adem_test(test_analysis unit adem_analysis SOURCES
  test_structure.cpp
  test_profile.cpp
  test_forces.cpp
  test_ensemble.cpp
  test_readers.cpp
  test_calibration.cpp
  test_study.cpp
)
target_compile_definitions(test_analysis PRIVATE ADEM_ANALYSIS_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

# adem analyze as a user sees it: good input writes the files, bad input gives one stderr line, a non-zero exit
# and no output.
add_test(NAME analyze_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_analyze_cli.sh $<TARGET_FILE:adem>
         ${CMAKE_CURRENT_SOURCE_DIR}/data)
set_tests_properties(analyze_cli PROPERTIES LABELS unit)
