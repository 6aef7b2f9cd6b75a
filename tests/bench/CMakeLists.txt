# adem bench --quick as a user runs it: the table's JSON structure, the Pareto front (non-empty, consistent), the
# full rows integrating everything, bad input refused without output.
adem_test(test_bench regression nlohmann_json::nlohmann_json SOURCES test_bench.cpp)
target_compile_definitions(test_bench PRIVATE ADEM_BINARY="$<TARGET_FILE:adem>"
                                              ADEM_BENCH_WORK="${CMAKE_CURRENT_BINARY_DIR}/work")
add_dependencies(test_bench adem)

# The bench's statistics against values worked by hand (the error of a setting, the score, the fronts).
adem_test(test_bench_statistics unit adem_bench SOURCES test_statistics.cpp)
