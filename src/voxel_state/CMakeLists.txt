# The Voxel State (design 4.1): Data, Head and Heap Buffers, and the validator every test uses.
add_library(polyvox_voxel_state STATIC voxel_state.cpp journal.cpp free_lists.cpp validator.cpp)
target_link_libraries(polyvox_voxel_state PUBLIC polyvox_cl_runtime PRIVATE polyvox_warnings)
# Leaf voxels of one SVO from a snapshot: for comparing the Tool Executer with the CPU reference.
target_sources(polyvox_voxel_state PRIVATE leaf_voxels.cpp)
