add_subdirectory(core)
emnav_library(emnav_assets)
target_link_libraries(emnav_assets PUBLIC emnav_core Eigen3::Eigen nlohmann_json::nlohmann_json spdlog::spdlog
                      PRIVATE assimp::assimp PkgConfig::STB PkgConfig::TINYXML2 PkgConfig::MINIZIP PkgConfig::GLU)
