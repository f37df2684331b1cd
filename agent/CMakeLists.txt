emnav_library(emnav_agent)
target_link_libraries(emnav_agent PUBLIC emnav_render ${TORCH_LIBRARIES} PRIVATE ${CMAKE_DL_LIBS})
if(TARGET emnav_sim)
  target_link_libraries(emnav_agent PUBLIC emnav_sim)
endif()
# Every torch translation unit costs ~15 s and ~1 GB to compile; one precompiled header
# shared by the library's sources cuts that to a few seconds each.
target_precompile_headers(emnav_agent PRIVATE <torch/torch.h>)
# Sources without torch skip it (loading the 570 MB header image costs more than they do).
set_source_files_properties(config.cpp vocabulary.cpp synthetic_world.cpp feature_file.cpp tensor_file.cpp view_images.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
set_source_files_properties(vision_config.cpp vision_dataset.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
set_source_files_properties(run_dir.cpp training_pool.cpp best_checkpoints.cpp selected_checkpoint.cpp bootstrap.cpp experiment_plan.cpp experiment_results.cpp experiment_tables.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
