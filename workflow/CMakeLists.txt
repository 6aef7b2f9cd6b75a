# adem_workflow: the plumbing of studies — sweep plans (with the profile of readings under them) and their merged tables, the process pool that runs their
# cases as `adem deposit` processes, the recorded costs of cases and the estimate of a run from them, the run
# summary (summary.json) of a deposition, and the gnuplot runner of every figure (scripts kept beside their PNGs).
add_library(adem_workflow sweep.cpp profile.cpp toml_keys.cpp sweep_runner.cpp costs.cpp run_summary.cpp gnuplot.cpp)
target_include_directories(adem_workflow PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(adem_workflow PUBLIC adem_scene adem_analysis nlohmann_json::nlohmann_json adem_options
                      PRIVATE adem_warnings tomlplusplus::tomlplusplus)
