# One folder a module, in the order of the dependency graph (docs/design.md; enforced by
# scripts/check-layering): core <- cl <- voxel_state <- yggdrasil <- interchange <- app,
# gl <- render, input <- xr, input + gl <- ui.
# Unity builds: each library's sources are compiled a few files at a time, so the heavy headers
# they share (GLM, nlohmann/json, Assimp, Dear ImGui, the standard library) are parsed once per
# batch instead of once per file. On CI's two cores that is most of the build. A file that must
# stay alone says so with SKIP_UNITY_BUILD_INCLUSION.
option(POLYVOX_UNITY_BUILD "Compile each library's sources in batches" ON)
set(CMAKE_UNITY_BUILD ${POLYVOX_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 6)

add_subdirectory(core)
add_subdirectory(cl)
add_subdirectory(voxel_state)
add_subdirectory(yggdrasil)
add_subdirectory(gl)
add_subdirectory(render)
add_subdirectory(input)
add_subdirectory(xr)
add_subdirectory(ui)
add_subdirectory(interchange)
add_subdirectory(app)
