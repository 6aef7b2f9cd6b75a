cmake_minimum_required(VERSION 3.25)
project(adem VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Adhesive discrete-element packings of micro-particles")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ADEM_WERROR    "Treat compiler warnings as errors" OFF)
option(ADEM_SANITIZE  "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(ADEM_TESTS     "Build the Catch2 test suite" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(ProjectOptions)   # adem_options / adem_warnings INTERFACE targets
include(Dependencies)     # find_package of the Debian packages
include(GitRevision)      # adem_stamp_revision: the git revision in every output (provenance)

# One library per module: adem_dem (its layers: dem/CMakeLists.txt), adem_equilibrium, adem_analysis, adem_workflow,
# adem_validation, adem_figures (in dependency order; README, "Architecture").
foreach(module dem equilibrium analysis workflow validation figures)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
add_subdirectory(bench)  # adem_bench (the bench's matrices and statistics) and the kernel benchmarks
add_subdirectory(apps)

if(ADEM_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
