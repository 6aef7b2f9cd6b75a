# adem_figures: the paper's figures and tables made from sweeps of depositions (adem figure; docs/reproduction.md),
# the plots of adem analyze (packing_plots), the diagram of adem equilibrium (equilibrium_plots) and the sensitivity
# table and figure of adem calibrate (calibration_plots), the contact-law demo of adem demo (contact_demo).
add_library(adem_figures figures.cpp packing_plots.cpp analysis_outputs.cpp equilibrium_plots.cpp calibration_plots.cpp
            contact_demo.cpp)
target_include_directories(adem_figures PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(adem_figures PUBLIC adem_analysis adem_equilibrium adem_workflow nlohmann_json::nlohmann_json adem_options
                      PRIVATE adem_warnings)
