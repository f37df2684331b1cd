emnav_library(emnav_assets)
target_link_libraries(emnav_assets PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json spdlog::spdlog
                      PRIVATE assimp::assimp PkgConfig::STB)
