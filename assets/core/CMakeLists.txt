# emnav_core: what every layer uses and nothing of emnav's own below it: errors for bad input
# (error.h), checks for broken invariants (check.h), atomic output files, progress bars and the
# JSON field reader of config files.
emnav_library(emnav_core)
target_link_libraries(emnav_core PUBLIC nlohmann_json::nlohmann_json)
