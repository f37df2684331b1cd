emnav_library(emnav_sim_rollout)
target_link_libraries(emnav_sim_rollout PUBLIC emnav_sim_episodes emnav_sim_eval emnav_sim_tasks emnav_sim_nav
                      emnav_render PRIVATE gif)  # giflib: rollout GIFs (gif_writer.cpp)
