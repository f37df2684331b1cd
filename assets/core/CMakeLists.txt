# emnav_core: what every layer uses and nothing of emnav's own below it: errors for bad input
# (error.h), checks for broken invariants (check.h), the exit codes of both (exit_codes.h), atomic
# output files, progress bars, the JSON field reader of config files and their field lists
# (config_fields.h).
emnav_library(emnav_core)
target_link_libraries(emnav_core PUBLIC nlohmann_json::nlohmann_json)
