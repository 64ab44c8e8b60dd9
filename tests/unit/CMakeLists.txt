polyvox_add_test(NAME cl_check_test LABEL unit SOURCES cl_check_test.cpp LIBS polyvox_cl_runtime)
polyvox_add_test(NAME device_choice_test LABEL unit SOURCES device_choice_test.cpp LIBS polyvox_cl_runtime)
polyvox_add_test(NAME validator_test LABEL unit SOURCES validator_test.cpp LIBS polyvox_voxel_state)
