# The recorded costs of sweep cases and the estimate of a run from them, against schedules worked by hand.
adem_test(test_workflow unit adem_workflow SOURCES test_costs.cpp)
target_compile_definitions(test_workflow PRIVATE ADEM_WORKFLOW_WORK="${CMAKE_CURRENT_BINARY_DIR}/work")
