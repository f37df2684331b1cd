emnav_library(emnav_assets)
# assets/core: what every layer may use (EMNAV_CHECK).
file(GLOB _core CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
target_sources(emnav_assets PRIVATE ${_core})
target_link_libraries(emnav_assets PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json spdlog::spdlog
                      PRIVATE assimp::assimp PkgConfig::STB)
