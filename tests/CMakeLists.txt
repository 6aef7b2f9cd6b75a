# Catch2 tests in tiers, labelled for ctest: unit (pure laws vs analytics), regression (fixed scenes, golden
# numbers, CLI contracts), validation (physics scenarios; the quick ones run in CI). Each folder mirrors a
# module and declares its own executables with adem_test().
include(Catch)

add_library(adem_test_main OBJECT test_main.cpp)
target_link_libraries(adem_test_main PUBLIC Catch2::Catch2)

# adem_test(<name> <label> <libraries...> SOURCES <files...>)
function(adem_test name label)
  cmake_parse_arguments(T "" "" "SOURCES" ${ARGN})
  add_executable(${name} ${T_SOURCES} $<TARGET_OBJECTS:adem_test_main>)
  target_link_libraries(${name} PRIVATE ${T_UNPARSED_ARGUMENTS} Catch2::Catch2 adem_options adem_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # --warn NoTests: a test whose name filter matches nothing fails instead of passing silently.
  catch_discover_tests(${name} EXTRA_ARGS --warn NoTests PROPERTIES LABELS ${label})
endfunction()

foreach(sub contact twobody core scene io equilibrium analysis workflow validation cli bench stress)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()

# The layers (README, "Architecture"): no upward include, no cycle between folders.
add_test(NAME layers COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-layers.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(layers PROPERTIES LABELS regression)
