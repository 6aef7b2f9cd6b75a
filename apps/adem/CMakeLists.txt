# Every cmd_*.cpp registers its own subcommand (commands.hpp); adding one needs no edit here.
file(GLOB ADEM_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(adem main.cpp commands.cpp cli_common.cpp
               ${ADEM_COMMAND_SOURCES})
adem_stamp_revision(adem ${CMAKE_CURRENT_SOURCE_DIR}/version.hpp.in
                    ${CMAKE_CURRENT_BINARY_DIR}/generated/adem_version.hpp)
target_include_directories(adem PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(adem PRIVATE adem_dem CLI11::CLI11 nlohmann_json::nlohmann_json adem_options adem_warnings)
foreach(module adem_equilibrium adem_analysis adem_workflow adem_validation adem_figures adem_bench)
  if(TARGET ${module})
    target_link_libraries(adem PRIVATE ${module})
  endif()
endforeach()
# adem figure finds the sweep plans of the source tree by default (--plans overrides).
target_compile_definitions(adem PRIVATE ADEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# cmake --install BUILD [--prefix P]: P/bin/adem and the figures' sweep plans in P/share/adem/plans (README).
include(GNUInstallDirs)
install(TARGETS adem RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/validation/plans/ DESTINATION ${CMAKE_INSTALL_DATADIR}/adem/plans
        FILES_MATCHING PATTERN "*.toml")
