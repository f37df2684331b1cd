# The program that makes the shipped example scene (two_rooms.glb + its sidecar, committed).
add_executable(emnav_make_example make_example.cpp)
target_link_libraries(emnav_make_example PRIVATE emnav_assets)
