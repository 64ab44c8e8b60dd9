# The Voxel State (design 4.1): Data, Head and Heap Buffers, the segment journal, free-list
# rebuilding, the validator every test uses, and leaf voxels of a snapshot (for comparing the
# Tool Executer with the CPU reference, and for export).
add_library(polyvox_voxel_state STATIC voxel_state.cpp journal.cpp node_images.cpp free_lists.cpp validator.cpp leaf_voxels.cpp
            surface_voxels.cpp voxel_lookup.cpp content_bounds.cpp)
target_link_libraries(polyvox_voxel_state PUBLIC polyvox_cl PRIVATE polyvox_warnings)
