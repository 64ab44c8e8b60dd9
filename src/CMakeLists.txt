# One folder a module, in the order of the dependency graph (docs/design.md; enforced by
# scripts/check-layering): core <- cl <- voxel_state <- yggdrasil <- interchange <- app,
# gl <- render, input <- xr, input + gl <- ui.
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
