# polyvox_core: what every module may use — where the data files are (data_root), BuildError,
# Overloaded, LayerId, finite(), safe input and atomic output files.
add_library(polyvox_core STATIC data_root.cpp files.cpp json_input.cpp)
# Compiled alone (not in a unity batch): tests/fuzz compiles these two again with the fuzzing
# flags and links this library too, which must then hold each as a member of its own.
set_source_files_properties(files.cpp json_input.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_include_directories(polyvox_core PUBLIC "${PROJECT_SOURCE_DIR}/include")
target_compile_definitions(polyvox_core PRIVATE POLYVOX_SOURCE_DIR="${POLYVOX_SOURCE_DIR}")
target_link_libraries(polyvox_core PUBLIC glm::glm nlohmann_json::nlohmann_json PRIVATE polyvox_warnings)
