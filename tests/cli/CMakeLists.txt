add_test(NAME cli_contract COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.sh $<TARGET_FILE:adem>)
set_tests_properties(cli_contract PROPERTIES LABELS regression)
add_test(NAME deposit_kill_resume COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_resume.sh $<TARGET_FILE:adem>)
set_tests_properties(deposit_kill_resume PROPERTIES LABELS regression)
add_test(NAME sweep_contract COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep.sh $<TARGET_FILE:adem>
         ${PROJECT_SOURCE_DIR}/validation/plans)
set_tests_properties(sweep_contract PROPERTIES LABELS regression)
add_test(NAME figure_contract COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_figure.sh $<TARGET_FILE:adem>
         ${CMAKE_CURRENT_SOURCE_DIR}/figure-plans)
set_tests_properties(figure_contract PROPERTIES LABELS regression)
add_test(NAME calibrate_contract COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_calibrate.sh $<TARGET_FILE:adem>)
set_tests_properties(calibrate_contract PROPERTIES LABELS regression)
# The README's tour: every example command run as shown, its printed lines compared with the README's (about
# 5 minutes of one core, most of it the r_p = 50 um deposit and the calibration sweep).
add_test(NAME readme_tour COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_readme_tour.sh $<TARGET_FILE:adem>
         ${PROJECT_SOURCE_DIR})
set_tests_properties(readme_tour PROPERTIES LABELS regression)
