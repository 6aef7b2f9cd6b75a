# adem_bench: the bench's matrices, their statistics (the error of a setting, the score, the Pareto fronts) and the
# runs that fill them (adem bench; docs/benchmarks.md).
add_library(adem_bench matrices.cpp statistics.cpp matrix_run.cpp)
target_include_directories(adem_bench PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(adem_bench PUBLIC adem_dem adem_analysis adem_workflow nlohmann_json::nlohmann_json adem_options
                      PRIVATE adem_warnings)

# Kernel benchmarks (Google Benchmark, Debian package libbenchmark-dev): ns per contact evaluation, per JKR a(δ)
# inversion, per particle update and per engine particle-step; memory per particle and per contact.
# Built only when the package is installed; run build-dir/bench/adem_kernels.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(adem_kernels kernels.cpp)
  target_link_libraries(adem_kernels PRIVATE adem_dem benchmark::benchmark adem_options adem_warnings)
  # OpenMP (GCC's libgomp) for the two-thread pair loop only; the engine itself runs a scene on one core.
  find_package(OpenMP QUIET)
  if(OpenMP_CXX_FOUND)
    target_link_libraries(adem_kernels PRIVATE OpenMP::OpenMP_CXX)
  endif()
else()
  message(STATUS "Google Benchmark not found: bench/adem_kernels is not built (apt-get install libbenchmark-dev)")
endif()
