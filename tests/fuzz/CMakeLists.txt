# One libFuzzer target per reader of user files: tests/fuzz/fuzz_<reader>.cpp -> fuzz_<reader>
# (run by tools/fuzz.sh, which keeps each target's corpus between runs).
file(GLOB _targets CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${_targets})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE emnav_agent_formats emnav_sim_tasks emnav_sim_nav emnav_assets)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
