add_subdirectory(net)  # vsss_net: the league's protocols over UDP (docs/NETWORK.md)

# The build's version (app/io/include/vsss/app/version.h): `git describe` is rerun at every build and
# the generated file rewritten only when it changes.
set(version_cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cpp)
add_custom_target(vsss_version_file
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${version_cpp}
          -DPROJECT_VERSION=${PROJECT_VERSION} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
          -P ${PROJECT_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${version_cpp}
  COMMENT "vsss version from git describe")

# app/ in rooms, one library per feature, each with its headers (<room>/include/vsss/app/) and
# sources (<room>/src/); a room links only the rooms below it (docs/ARCHITECTURE.md):
#   io <- report, teams <- scenario, tournament, calibration <- cli (the vsss binary)
function(vsss_app_room name dir)
  cmake_parse_arguments(ARG "" "" "SOURCES;GENERATED;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  list(TRANSFORM ARG_SOURCES PREPEND ${dir}/src/)
  add_library(${name} STATIC ${ARG_SOURCES} ${ARG_GENERATED})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/include)
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_LIBS} PRIVATE ${ARG_PRIVATE_LIBS})
  vsss_target_defaults(${name})
endfunction()

# Input and output rules shared by every room: strict numbers and bounded files, staged outputs,
# physics profiles, exit codes and the error guard, the build's version.
vsss_app_room(vsss_app_io io
  SOURCES cli.cpp input.cpp output_dir.cpp physics_file.cpp text_file.cpp
  GENERATED ${version_cpp}
  PUBLIC_LIBS vsss_sim cxxopts::cxxopts
  PRIVATE_LIBS yaml-cpp)
add_dependencies(vsss_app_io vsss_version_file)

# What people read: HTML helpers, PNG frame windows and contact sheets, match summaries.
vsss_app_room(vsss_app_report report
  SOURCES frames.cpp html.cpp match_report.cpp
  PUBLIC_LIBS vsss_app_io vsss_render)

# Team policies by spec: the one place that knows every policy in the house, and the plugins
# (--plugin LIB.so) that add to it.
vsss_app_room(vsss_app_teams teams
  SOURCES plugin.cpp policies.cpp
  PUBLIC_LIBS vsss_app_io vsss_strategy
  PRIVATE_LIBS ${CMAKE_DL_LIBS})

# Scenario files: parser, runner, failure reports.
vsss_app_room(vsss_app_scenario scenario
  SOURCES scenario_model.cpp scenario_parse.cpp scenario_report.cpp scenario_run.cpp
  PUBLIC_LIBS vsss_app_teams vsss_app_report
  PRIVATE_LIBS yaml-cpp)

# Tournaments: planning, playing, their files, statistics and reports; fairness (each policy
# against itself); the statistics of one game from any frames log (ours, FIRASim's frames.csv).
vsss_app_room(vsss_app_tournament tournament
  SOURCES fairness.cpp game_log.cpp game_stats.cpp stats.cpp tournament.cpp tournament_files.cpp
          tournament_log.cpp tournament_report.cpp tournament_summary.cpp
  PUBLIC_LIBS vsss_app_teams vsss_app_report
  PRIVATE_LIBS LibLZMA::LibLZMA Boost::headers nlohmann_json::nlohmann_json Threads::Threads)

# Calibration against FIRASim traces and the fit.
vsss_app_room(vsss_app_calibration calibration
  SOURCES calibration.cpp calibration_fit.cpp
  PUBLIC_LIBS vsss_app_io
  PRIVATE_LIBS yaml-cpp Eigen3::Eigen)

# Every room of the wiring layer, for the tests and benchmarks that use several.
add_library(vsss_app INTERFACE)
target_link_libraries(vsss_app INTERFACE vsss_app_io vsss_app_report vsss_app_teams
                      vsss_app_scenario vsss_app_tournament vsss_app_calibration)

# The subcommands, one file each (cli/commands.h), as a library: the vsss binary and the tests
# that run a subcommand in-process link the same objects.
add_library(vsss_commands STATIC
  cli/cmd_bt.cpp
  cli/cmd_calibrate.cpp
  cli/cmd_fairness.cpp
  cli/cmd_match.cpp
  cli/cmd_merge.cpp
  cli/cmd_render.cpp
  cli/cmd_replay.cpp
  cli/cmd_scenario.cpp
  cli/cmd_sim.cpp
  cli/cmd_stats.cpp
  cli/cmd_tournament.cpp
  cli/cmd_serve.cpp
  cli/cmd_play.cpp
  cli/cmd_referee.cpp
  cli/game_flags.cpp)
target_include_directories(vsss_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(vsss_commands PUBLIC vsss_app PRIVATE vsss_net)
vsss_target_defaults(vsss_commands)

add_executable(vsss cli/main.cpp)
target_link_libraries(vsss PRIVATE vsss_commands)
# Plugins (--plugin, docs/EXTENDING.md) call the project's functions in this executable.
set_target_properties(vsss PROPERTIES ENABLE_EXPORTS ON)
vsss_target_defaults(vsss)

if(VSSS_FUZZ)
  # The scenario parser and the tournament-directory reader under libFuzzer (docs/INPUT.md).
  foreach(room io report teams scenario tournament calibration)
    target_compile_options(vsss_app_${room} PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  endforeach()
  # Physics profiles, read and then simulated a few seconds: the profile reader and the world
  # alone (no strategy, no reports), so the target builds from vsss_sim and two files.
  add_executable(fuzz_physics fuzz/fuzz_physics.cpp io/src/physics_file.cpp
                 io/src/input.cpp)
  target_include_directories(fuzz_physics PRIVATE io/include)
  target_link_libraries(fuzz_physics PRIVATE vsss_sim yaml-cpp cxxopts::cxxopts)
  target_compile_options(fuzz_physics PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_physics PRIVATE -fsanitize=fuzzer,address,undefined)
  vsss_target_defaults(fuzz_physics)
  foreach(target fuzz_scenario_yaml fuzz_manifest)
    add_executable(${target} fuzz/${target}.cpp)
    target_link_libraries(${target} PRIVATE vsss_app)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    vsss_target_defaults(${target})
  endforeach()
endif()
