adem_test(test_twobody validation adem_dem SOURCES
  test_collision.cpp
  test_pulloff.cpp
  test_threshold.cpp
  test_bed.cpp
  test_report.cpp
)

# Fault injection: the collision tests built on a force pass with the reaction on j halved
# (dem/CMakeLists.txt, adem_core_faulty) must fail, and for the reason the fault gives (the restitution).
add_executable(test_twobody_faulty test_collision.cpp $<TARGET_OBJECTS:adem_test_main>)
target_link_libraries(test_twobody_faulty PRIVATE adem_twobody_faulty Catch2::Catch2 adem_options adem_warnings)
add_test(NAME twobody_fault_injection
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_fault_injection.sh $<TARGET_FILE:test_twobody_faulty>
                 $<TARGET_FILE:test_twobody>)
set_tests_properties(twobody_fault_injection PROPERTIES LABELS regression)
