# sim/ by concern, each its own library with only the dependencies it needs (the layering is
# also checked by tools/check-tree.sh):
#   nav       physics (Bullet), nav-graph extraction (OMPL), NavGraph, connectivity, Simulator
#   tasks     the VLN (R2R) and NDH (CVDN) formats, predictions, tokens and vocabularies
#   eval      metrics and the reference agents (shortest, random, stop)
#   episodes  episode generation on houses: visibility, instructions, dialogs
#   rollout   image-log rollouts: per-step views, maps, GIFs, HTML
foreach(sub nav tasks eval episodes rollout)
  add_subdirectory(${sub})
endforeach()
# The whole simulator, for agent/, tools/ and tests/.
add_library(emnav_sim INTERFACE)
target_link_libraries(emnav_sim INTERFACE emnav_sim_nav emnav_sim_tasks emnav_sim_eval emnav_sim_episodes
                      emnav_sim_rollout)
