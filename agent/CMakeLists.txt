# agent/ by concern, each its own library with only the dependencies it needs (the layering is
# also checked by tools/check-tree.sh):
#   formats      plain structs and file formats, no LibTorch: configs, the run spec, feature and
#                view-image files, the checkpoint container's check, the vocabulary, episodes,
#                a job's environment, the actor-learner's messages and their replay. Built even
#                without the agent, so that the fuzz build (tools/fuzz.sh) reads them.
#   experiment   `emnav experiment`'s plan, result tables and bootstrap, no LibTorch
#   model        the LibTorch model and its fused kernels
#   train        the actor-learner training loop, its environments and checkpoints
#   vision       the view CNN's dataset, pre-training and features
#   distributed  the asynchronous actor-learner over processes
#   run          a training run on disk: train, evaluate, decode, the demo's policy
# emnav_agent is all of them, for tools/ and tests/.
function(emnav_agent_library sub)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/*.cpp)
  add_library(emnav_agent_${sub} STATIC ${_src})
  target_include_directories(emnav_agent_${sub} PUBLIC ${PROJECT_SOURCE_DIR})
endfunction()

emnav_agent_library(formats)
find_package(ZLIB REQUIRED)  # the checkpoints' seal (formats/checkpoint_file.h)
find_package(HDF5 REQUIRED COMPONENTS C)  # feature export (formats/feature_export.h)
target_link_libraries(emnav_agent_formats PUBLIC emnav_sim_tasks emnav_assets emnav_core PRIVATE ZLIB::ZLIB HDF5::HDF5)
emnav_agent_library(experiment)
target_link_libraries(emnav_agent_experiment PUBLIC emnav_core)
if(NOT EMNAV_WITH_AGENT)
  return()
endif()

emnav_agent_library(model)
target_link_libraries(emnav_agent_model PUBLIC emnav_agent_formats ${TORCH_LIBRARIES})
# Every torch translation unit costs ~15 s and ~1 GB to compile; one precompiled header,
# built once here and reused by the other torch libraries, cuts that to a few seconds each.
target_precompile_headers(emnav_agent_model PRIVATE <torch/torch.h>)

emnav_agent_library(train)
target_link_libraries(emnav_agent_train PUBLIC emnav_agent_model emnav_sim_nav emnav_sim_tasks PRIVATE ${CMAKE_DL_LIBS})
emnav_agent_library(vision)
target_link_libraries(emnav_agent_vision PUBLIC emnav_agent_model emnav_sim_episodes emnav_render emnav_assets)
emnav_agent_library(distributed)
target_link_libraries(emnav_agent_distributed PUBLIC emnav_agent_train)
emnav_agent_library(run)
target_link_libraries(emnav_agent_run PUBLIC emnav_agent_distributed emnav_agent_vision emnav_agent_train
                      emnav_sim_eval emnav_sim_episodes emnav_sim_rollout)
foreach(sub train vision distributed run)
  target_precompile_headers(emnav_agent_${sub} REUSE_FROM emnav_agent_model)
endforeach()

# Sources without torch skip the header (loading the 570 MB header image costs more than they do).
set_source_files_properties(
  train/synthetic_world.cpp train/training_pool.cpp vision/vision_dataset.cpp
  run/run_dir.cpp run/best_checkpoints.cpp run/selected_checkpoint.cpp
  PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
# The optimiser's element loop vectorises only without errno (train/adam_kernel.h); torch-free.
set_source_files_properties(train/adam_kernel.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON COMPILE_OPTIONS -fno-math-errno)

add_library(emnav_agent INTERFACE)
target_link_libraries(emnav_agent INTERFACE emnav_agent_run emnav_agent_experiment)
