# Two libraries. emnav_agent_formats: the agent's parts without LibTorch (its file formats:
# feature and view-image files, RUN/config.json, the vocabulary, the checkpoint container's
# check; a job's environment variables; the actor-learner's messages and their replay), built
# even without the agent, so that the fuzz build (tools/fuzz.sh) reads them. emnav_agent: the rest, every .cpp of this folder not listed here.
set(_formats config.cpp vocabulary.cpp task_episodes.cpp run_spec.cpp tensor_file.cpp feature_file.cpp view_images.cpp
    training_messages.cpp trajectory_replay.cpp
    checkpoint_file.cpp job_environment.cpp)
add_library(emnav_agent_formats STATIC ${_formats})
target_include_directories(emnav_agent_formats PUBLIC ${PROJECT_SOURCE_DIR})
find_package(ZLIB REQUIRED)  # the checkpoints' seal (checkpoint_file.h)
target_link_libraries(emnav_agent_formats PUBLIC emnav_sim_tasks emnav_assets PRIVATE ZLIB::ZLIB)
if(NOT EMNAV_WITH_AGENT)
  return()
endif()

file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(TRANSFORM _formats PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
list(REMOVE_ITEM _src ${_formats})
add_library(emnav_agent STATIC ${_src})
target_include_directories(emnav_agent PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(emnav_agent PUBLIC emnav_agent_formats emnav_render ${TORCH_LIBRARIES} PRIVATE ${CMAKE_DL_LIBS})
if(TARGET emnav_sim)
  target_link_libraries(emnav_agent PUBLIC emnav_sim)
endif()
# Every torch translation unit costs ~15 s and ~1 GB to compile; one precompiled header
# shared by the library's sources cuts that to a few seconds each.
target_precompile_headers(emnav_agent PRIVATE <torch/torch.h>)
# Sources without torch skip it (loading the 570 MB header image costs more than they do).
set_source_files_properties(synthetic_world.cpp vision_config.cpp vision_dataset.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
# The optimiser's element loop vectorises only without errno (adam_kernel.h); torch-free.
set_source_files_properties(adam_kernel.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON COMPILE_OPTIONS -fno-math-errno)
set_source_files_properties(run_dir.cpp training_pool.cpp best_checkpoints.cpp selected_checkpoint.cpp bootstrap.cpp experiment_plan.cpp experiment_results.cpp experiment_tables.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
