set(KERNEL_TEST_LIBS polyvox_voxel_state polyvox_test_support)
polyvox_add_test(NAME layout_agreement_test LABEL kernels SOURCES layout_agreement_test.cpp LIBS ${KERNEL_TEST_LIBS})
polyvox_add_test(NAME heap_init_test LABEL kernels SOURCES heap_init_test.cpp LIBS ${KERNEL_TEST_LIBS})
polyvox_add_test(NAME heap_alloc_test LABEL kernels SOURCES heap_alloc_test.cpp LIBS ${KERNEL_TEST_LIBS})
polyvox_add_test(NAME svo_lifecycle_test LABEL kernels SOURCES svo_lifecycle_test.cpp LIBS ${KERNEL_TEST_LIBS})
polyvox_add_test(NAME validator_device_test LABEL kernels SOURCES validator_device_test.cpp LIBS ${KERNEL_TEST_LIBS})
polyvox_add_test(NAME program_build_test LABEL kernels SOURCES program_build_test.cpp
                 LIBS polyvox_tool_executer ${KERNEL_TEST_LIBS})
polyvox_add_test(NAME tool_executer_test LABEL kernels SOURCES tool_executer_test.cpp
                 LIBS polyvox_tool_executer ${KERNEL_TEST_LIBS})
polyvox_add_test(NAME tool_property_test LABEL kernels SOURCES tool_property_test.cpp
                 LIBS polyvox_tool_executer polyvox_reference ${KERNEL_TEST_LIBS})
polyvox_add_test(NAME sculpt_tool_test LABEL kernels SOURCES sculpt_tool_test.cpp
                 LIBS polyvox_tool_executer polyvox_reference ${KERNEL_TEST_LIBS})
polyvox_add_test(NAME memory_manager_test LABEL kernels SOURCES memory_manager_test.cpp
                 LIBS polyvox_tool_executer ${KERNEL_TEST_LIBS})
polyvox_add_test(NAME stroke_transaction_test LABEL kernels SOURCES stroke_transaction_test.cpp
                 LIBS polyvox_interchange ${KERNEL_TEST_LIBS})
polyvox_add_test(NAME interchange_test LABEL kernels SOURCES interchange_test.cpp
                 LIBS polyvox_interchange polyvox_reference ${KERNEL_TEST_LIBS})
polyvox_add_test(NAME history_test LABEL kernels SOURCES history_test.cpp LIBS polyvox_interchange ${KERNEL_TEST_LIBS})
polyvox_add_test(NAME voxel_lookup_test LABEL kernels SOURCES voxel_lookup_test.cpp
                 LIBS polyvox_interchange ${KERNEL_TEST_LIBS})
polyvox_add_test(NAME scene_io_test LABEL kernels SOURCES scene_io_test.cpp
                 LIBS polyvox_scene PkgConfig::XXHASH ${KERNEL_TEST_LIBS})
polyvox_add_test(NAME tip_orientation_test LABEL kernels SOURCES tip_orientation_test.cpp
                 LIBS polyvox_interchange ${KERNEL_TEST_LIBS})
polyvox_add_test(NAME tip_ties_test LABEL kernels SOURCES tip_ties_test.cpp
                 LIBS polyvox_interchange ${KERNEL_TEST_LIBS})
polyvox_add_test(NAME command_rules_test LABEL kernels SOURCES command_rules_test.cpp
                 LIBS polyvox_scene ${KERNEL_TEST_LIBS})
polyvox_add_test(NAME script_engine_test LABEL kernels SOURCES script_engine_test.cpp
                 LIBS polyvox_interchange ${KERNEL_TEST_LIBS})
