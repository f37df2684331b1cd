# The mesh precheck's trial program (assets/mesh_precheck.h), built next to `emnav`, where the
# precheck looks for it.
add_executable(emnav-mesh-trial main.cpp)
target_include_directories(emnav-mesh-trial PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(emnav-mesh-trial PRIVATE emnav_assets)
set_target_properties(emnav-mesh-trial PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)
