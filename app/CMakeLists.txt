add_subdirectory(net)  # vsss_net: the league's protocols over UDP (docs/NETWORK.md)

# vsss_app: the wiring layer (policy registry, scenario runner, tournament); vsss: the CLI.
vsss_library(vsss_app
  SOURCES
    src/calibration.cpp
    src/calibration_fit.cpp
    src/cli.cpp
    src/frames.cpp
    src/html.cpp
    src/input.cpp
    src/match_report.cpp
    src/output_dir.cpp
    src/physics_file.cpp
    src/policies.cpp
    src/scenario_model.cpp
    src/scenario_parse.cpp
    src/scenario_report.cpp
    src/scenario_run.cpp
    src/stats.cpp
    src/text_file.cpp
    src/tournament.cpp
    src/tournament_files.cpp
    src/tournament_report.cpp
    src/tournament_summary.cpp
  PUBLIC_LIBS vsss_sim vsss_strategy vsss_render cxxopts::cxxopts
  PRIVATE_LIBS yaml-cpp Eigen3::Eigen Boost::headers nlohmann_json::nlohmann_json Threads::Threads)

# The subcommands, one file each (app/src/commands.h), as a library: the vsss binary and the tests
# that run a subcommand in-process link the same objects.
add_library(vsss_commands STATIC
  src/cmd_bt.cpp
  src/cmd_calibrate.cpp
  src/cmd_match.cpp
  src/cmd_merge.cpp
  src/cmd_render.cpp
  src/cmd_replay.cpp
  src/cmd_scenario.cpp
  src/cmd_sim.cpp
  src/cmd_tournament.cpp
  src/cmd_serve.cpp
  src/cmd_referee.cpp
  src/cmd_play.cpp
  src/game_flags.cpp)
target_include_directories(vsss_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vsss_commands PUBLIC vsss_app PRIVATE vsss_net)
vsss_target_defaults(vsss_commands)

add_executable(vsss src/main.cpp)
target_link_libraries(vsss PRIVATE vsss_commands)
vsss_target_defaults(vsss)

if(VSSS_FUZZ)
  # The scenario parser and the tournament-directory reader under libFuzzer (docs/INPUT.md).
  target_compile_options(vsss_app PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  foreach(target fuzz_scenario_yaml fuzz_manifest)
    add_executable(${target} fuzz/${target}.cpp)
    target_link_libraries(${target} PRIVATE vsss_app)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    vsss_target_defaults(${target})
  endforeach()
endif()
