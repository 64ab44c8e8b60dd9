# The Interchange (design 4.5): the main loop between OpenXR, the UI and Yggdrasil. So far: the
# retry loop on the engine's memory flags for one stroke segment.
add_library(polyvox_interchange STATIC paint_segment.cpp)
target_link_libraries(polyvox_interchange PUBLIC polyvox_tool_executer PRIVATE polyvox_warnings)
