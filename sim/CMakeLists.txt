emnav_library(emnav_sim)
# Bullet: collision only (BulletCollision + LinearMath). OMPL_LIBRARIES is filtered of boost
# in the top-level CMakeLists.
target_include_directories(emnav_sim SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS} ${OMPL_INCLUDE_DIRS})
target_link_libraries(emnav_sim PUBLIC emnav_render
                      PRIVATE ${BULLET_COLLISION_LIBRARY} ${BULLET_MATH_LIBRARY} ${OMPL_LIBRARIES})
target_link_libraries(emnav_sim PRIVATE gif)  # giflib: rollout GIFs (sim/gif_writer.cpp)
