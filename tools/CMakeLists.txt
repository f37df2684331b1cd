file(GLOB _tool_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT TARGET emnav_agent)
  # -DEMNAV_WITH_AGENT=OFF: a quicker build without LibTorch and without the agent's commands.
  list(FILTER _tool_src EXCLUDE REGEX "(bench_train|cmd_train|cmd_evaluate|cmd_features|cmd_demo|cmd_experiment|demo_training|experiment_runs)\\.cpp$")
endif()
add_executable(emnav ${_tool_src})
add_subdirectory(mesh_trial)
add_dependencies(emnav emnav-mesh-trial)  # the mesh precheck's trial program, next to emnav
target_include_directories(emnav PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(emnav PRIVATE emnav_render CLI11::CLI11 spdlog::spdlog)
foreach(lib emnav_scenes emnav_sim emnav_agent)
  if(TARGET ${lib})
    target_link_libraries(emnav PRIVATE ${lib})
  endif()
endforeach()
if(TARGET emnav_agent)
  # EMNAV_SOURCE_DIR: `emnav experiment` runs tools/plot_experiment.py from the source tree.
  target_compile_definitions(emnav PRIVATE EMNAV_WITH_AGENT=1 EMNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

option(EMNAV_WITH_PYTHON "Build the Python modules (tools/python/)" ON)
if(EMNAV_WITH_PYTHON)
  add_subdirectory(python)
endif()
