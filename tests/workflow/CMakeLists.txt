# The recorded costs of sweep cases and the estimate of a run from them, against schedules worked by hand; the
# figures' protocol and the plans that carry it; the readings and the profile under the plans.
adem_test(test_workflow unit adem_workflow SOURCES test_costs.cpp test_protocol.cpp test_heartbeat.cpp test_profile.cpp)
target_compile_definitions(test_workflow PRIVATE ADEM_WORKFLOW_WORK="${CMAKE_CURRENT_BINARY_DIR}/work"
                           ADEM_PLANS_DIR="${PROJECT_SOURCE_DIR}/validation/plans")
