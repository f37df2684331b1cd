emnav_library(emnav_sim_nav)
# Bullet: collision only (BulletCollision + LinearMath). OMPL_LIBRARIES is filtered of boost
# in the top-level CMakeLists.
target_include_directories(emnav_sim_nav SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS} ${OMPL_INCLUDE_DIRS})
target_link_libraries(emnav_sim_nav PUBLIC emnav_render emnav_assets emnav_core
                      PRIVATE ${BULLET_COLLISION_LIBRARY} ${BULLET_MATH_LIBRARY} ${OMPL_LIBRARIES})
