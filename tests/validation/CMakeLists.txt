# adem validate --quick: every quick case must pass (the command exits non-zero on any failed check).
add_test(NAME validate_quick COMMAND adem validate --quick --out ${CMAKE_CURRENT_BINARY_DIR}/validate-quick)
set_tests_properties(validate_quick PROPERTIES LABELS validation)

# The estimate of a validation run from recorded costs and the record it leaves; the known differences.
adem_test(test_validation unit adem_validation SOURCES
  test_estimate.cpp
  test_known.cpp
)
