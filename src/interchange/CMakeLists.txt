# The Interchange (design 4.5): the main loop between OpenXR, the UI and Yggdrasil: commands as
# plain data, the pure control function, layers, the engine that runs commands, the memory retry
# loop, and replay of scripts.
add_library(polyvox_interchange STATIC paint_segment.cpp layer.cpp commands.cpp controls.cpp engine.cpp replay.cpp main_loop.cpp)
target_link_libraries(polyvox_interchange PUBLIC polyvox_tool_executer polyvox_xr glm::glm nlohmann_json::nlohmann_json
  PRIVATE polyvox_warnings)
