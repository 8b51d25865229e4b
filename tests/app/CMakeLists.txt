# The app layer: tournament statistics, planning, files and merging, and the two subcommands run
# in-process (their sources are compiled in, as the vsss binary does).
find_package(nlohmann_json 3 REQUIRED)  # the tests read summary.json
vsss_test(test_app LABEL app
  SOURCES
    test_stats.cpp
    test_tournament.cpp
    test_tournament_files.cpp
    test_cmd_tournament.cpp
    test_calibrate.cpp
    ${PROJECT_SOURCE_DIR}/app/src/cmd_tournament.cpp
    ${PROJECT_SOURCE_DIR}/app/src/cmd_merge.cpp
  LIBS vsss_app nlohmann_json::nlohmann_json)
target_include_directories(test_app PRIVATE ${PROJECT_SOURCE_DIR}/app/src)

# Calibration against FIRASim: each trace in tests/data/firasim is a test of the default physics
# (every figure within 10 % of FIRASim's, RMS position errors within 1 cm / 2 cm).
file(GLOB firasim_traces CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/data/firasim/*.csv)
foreach(trace IN LISTS firasim_traces)
  get_filename_component(stem ${trace} NAME_WE)
  get_filename_component(name ${trace} NAME)
  string(REGEX REPLACE "\\.csv$" "" name ${name})
  add_test(NAME "calibrate: ${name}" COMMAND vsss calibrate --physics firasim ${trace})
  set_tests_properties("calibrate: ${name}" PROPERTIES LABELS "calibrate")
endforeach()
