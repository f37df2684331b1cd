emnav_library(emnav_render)
target_link_libraries(emnav_render PUBLIC emnav_assets Threads::Threads
                      PRIVATE embree PkgConfig::OSMESA PNG::PNG PkgConfig::STB)
