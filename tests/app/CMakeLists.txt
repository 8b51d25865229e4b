# The app layer: tournament statistics, planning, files and merging, and the two subcommands run
# in-process (their sources are compiled in, as the vsss binary does).
find_package(nlohmann_json 3 REQUIRED)  # the tests read summary.json
vsss_test(test_app LABEL app
  SOURCES
    test_stats.cpp
    test_tournament.cpp
    test_tournament_files.cpp
    test_cmd_tournament.cpp
    test_extending.cpp
    test_cmd_pairings.cpp
    test_policies.cpp
    test_match_statistics.cpp
    ${PROJECT_SOURCE_DIR}/app/src/cmd_tournament.cpp
    ${PROJECT_SOURCE_DIR}/app/src/cmd_merge.cpp
  LIBS vsss_app nlohmann_json::nlohmann_json)
target_include_directories(test_app PRIVATE ${PROJECT_SOURCE_DIR}/app/src)
