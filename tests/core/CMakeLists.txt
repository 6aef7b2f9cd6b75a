adem_test(test_core unit adem_dem SOURCES test_rigid_body.cpp test_rigid_dimer.cpp test_step_size.cpp test_pair_list.cpp)
