cmake_minimum_required(VERSION 3.18)
project(emnav VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Several build trees of one checkout (and CI re-builds) share object files through ccache.
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-maybe-uninitialized)
endif()

option(EMNAV_WITH_AGENT "Build the LibTorch agent (agent/)" ON)
# tools/fuzz.sh's build: every library with libFuzzer's coverage and ASan + UBSan (clang), and
# one fuzz target per reader (tests/fuzz).
option(EMNAV_FUZZ "libFuzzer targets of emnav's readers (clang; tests/fuzz)" OFF)
if(EMNAV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "EMNAV_FUZZ needs clang (CC=clang CXX=clang++); tools/fuzz.sh sets it")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
# `tools/test.sh --sanitize`: the whole suite built with AddressSanitizer and UBSan (gcc).
option(EMNAV_SANITIZE "Build with -fsanitize=address,undefined (tools/test.sh --sanitize)" OFF)
if(EMNAV_SANITIZE AND NOT EMNAV_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_package(embree 3 REQUIRED)
find_package(Bullet REQUIRED)
find_package(ompl REQUIRED)
# OMPL 1.5.2's config lists boost libraries Debian does not install; OMPL only needs them
# for its own build, so drop them.
list(FILTER OMPL_LIBRARIES EXCLUDE REGEX "libboost_")
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# Sweet Home 3D import: Home.xml (tinyxml2), .sh3d zips (minizip), room polygons (GLU's tessellator).
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
pkg_check_modules(MINIZIP REQUIRED IMPORTED_TARGET minizip)
pkg_check_modules(GLU REQUIRED IMPORTED_TARGET glu)
if(EMNAV_WITH_AGENT)
  find_package(Torch REQUIRED)
endif()

# Every folder is one library target of its own .cpp files (assets/core: emnav_core, sim/nav:
# emnav_sim_nav, ...); lower layers never include higher ones, which tools/check-tree.sh checks
# (a test): assets/core <- assets <- render <- scenes, sim/{nav <- tasks <- eval <- episodes <-
# rollout} <- agent <- tools.
function(emnav_library name)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  add_library(${name} STATIC ${_src})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
endfunction()

add_subdirectory(assets)
add_subdirectory(render)
if(EXISTS ${PROJECT_SOURCE_DIR}/scenes/example/CMakeLists.txt)
  add_subdirectory(scenes/example)
endif()  # the program that makes the shipped example scene
foreach(dir scenes sim)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
# agent/ without EMNAV_WITH_AGENT builds only its torch-free formats (agent/CMakeLists.txt).
if(EXISTS ${PROJECT_SOURCE_DIR}/agent/CMakeLists.txt)
  add_subdirectory(agent)
endif()
add_subdirectory(tools)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(EMNAV_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
