# The app layer: tournament statistics, planning, files and merging, and the two subcommands run
# in-process (linked from vsss_commands, as the vsss binary is).
find_package(nlohmann_json 3 REQUIRED)  # the tests read summary.json
vsss_test(test_app LABEL app
  SOURCES
    test_stats.cpp
    test_tournament.cpp
    test_tournament_files.cpp
    test_tournament_report.cpp
    test_cmd_tournament.cpp
    test_input.cpp
    test_extending.cpp
    test_cmd_pairings.cpp
    test_policies.cpp
    test_match_statistics.cpp
    test_calibrate.cpp
    test_game_stats.cpp
    test_fairness.cpp
  LIBS vsss_commands nlohmann_json::nlohmann_json yaml-cpp)

# The input contract (docs/INPUT.md) through the real binary: every case once hung, ran for days,
# gave a silently wrong answer or lost work. Each must now exit 2 (or as stated) with the message.
add_dependencies(test_app vsss)
set(input_check ${CMAKE_CURRENT_SOURCE_DIR}/cli_input_check.sh)
function(input_test name expected_exit expected_err)
  add_test(NAME "app: input ${name}"
           COMMAND sh ${input_check} $<TARGET_FILE:vsss> ${expected_exit} ${expected_err} ${ARGN})
  set_tests_properties("app: input ${name}" PROPERTIES LABELS app)
endfunction()
set(bad tests/scenario/malformed)
input_test("scenario refuses a device" 2 "/dev/zero: not a regular file (a device)"
           scenario /dev/zero)
input_test("bt validate refuses a device" 2 "/dev/zero: not a regular file (a device)"
           bt validate /dev/zero)
input_test("a scenario's tree may not be a device" 2
           "the tree file /dev/zero: not a regular file" scenario ${bad}/tree_device.yaml)
input_test("a kick at 1e38 m/s is refused" 2 "a kick's velocity (m/s) must be in [-10, 10] m/s"
           scenario ${bad}/kick_too_fast.yaml)
input_test("a start ball at 1e300 m/s is refused" 2 "the ball's velocity (m/s) must be in"
           scenario ${bad}/ball_velocity_absurd.yaml)
input_test("a heading of 1e300 degrees is refused" 2 "a heading must be in [-720, 720] degrees"
           scenario ${bad}/heading_absurd.yaml)
input_test("duplicate YAML keys are refused" 2 "duplicate key 'time_limit'"
           scenario ${bad}/duplicate_key.yaml)
input_test("the fuzzer's hang (',' tab) is refused at once" 2 "fuzz_hang_comma_tab.yaml:1:1"
           scenario ${bad}/fuzz_hang_comma_tab.yaml)
input_test("extra YAML documents are refused" 2 "a second YAML document"
           scenario ${bad}/two_documents.yaml)
input_test("stats refuses a file that is not a game log" 2 "not a game log" stats game.txt)
input_test("stats names the frames log's bad line" 2 "frames.csv:2: 6 columns"
           stats tests/app/data/short_frames/frames.csv)
input_test("sim --seconds 1e12 (days)" 2
           "--seconds '1e12' is outside the allowed range: must be in (0, 3600] s"
           sim --seconds 1e12)
input_test("sim --seconds 1e19 (0 ticks, exit 0)" 2 "--seconds '1e19' is outside" sim --seconds 1e19)
input_test("sim --seconds 5abc (ran 5 s)" 2 "--seconds '5abc' is not a decimal number"
           sim --seconds 5abc)
input_test("sim --seconds 0x10 (read as 0)" 2 "--seconds '0x10' is not a decimal number"
           sim --seconds 0x10)
input_test("sim --seed -1" 2 "--seed '-1' is not a seed" sim --seconds 1 --seed -1)
input_test("match --duration 1e9 (days)" 2 "--duration '1e9' is outside the allowed range: must be in (0, 1200] s"
           match --blue idle --yellow idle --duration 1e9)
input_test("match --latency 1e9" 2 "--latency '1e9' is not a decimal whole number (in 0..60 ticks)"
           match --blue idle --yellow idle --latency 1e9)
input_test("match --vision-noise 1e300" 2 "--vision-noise '1e300' is outside the allowed range: must be in [0, 0.1] m"
           match --blue idle --yellow idle --vision-noise 1e300)
input_test("serve --frame-timeout 0x10 (was read as 0)" 2
           "--frame-timeout '0x10' is not a decimal number" serve --blue bt --yellow fsm --frame-timeout 0x10)
input_test("serve --record is checked before any socket opens" 2
           "--record /nonexistent/x.rec: cannot create a file there"
           serve --blue bt --yellow fsm --record /nonexistent/x.rec)
input_test("tournament --games says which flag" 2 "--games 'many' is not a decimal whole number"
           tournament --blue bt --yellow fsm --games many --out @TMP@/t)
input_test("tournament --games 4294967300" 2 "--games '4294967300' is outside the allowed range"
           tournament --blue bt --yellow fsm --games 4294967300 --out @TMP@/t)
input_test("render refuses a device" 2 "/dev/zero: not a regular file (a device)"
           render /dev/zero --out @TMP@/f)
input_test("render --every 0" 2 "--every '0' is outside the allowed range: must be in 1..100000 ticks"
           render /dev/zero --every 0 --out @TMP@/f)
input_test("bt run --ticks 1e9" 2 "--ticks '1e9' is not a decimal whole number"
           bt run tests/bt/data/cli/sequence.xml --ticks 1e9)
input_test("physics stop_speed 0 (hung for ever)" 2
           "stop_speed_zero.yaml:2:15: 'ball.stop_speed' = 0 is out of range (0, 0.5]"
           sim --seconds 1 --physics tests/app/physics/stop_speed_zero.yaml)
input_test("physics wheel_radius 1e-300 (hung for ever)" 2
           "'robot.wheel_radius' = 1e-300 is out of range [0.005, 0.05]"
           sim --seconds 1 --physics tests/app/physics/wheel_radius_tiny.yaml)
input_test("physics dt 1e-300 (0 ticks, or memory)" 2 "'dt' = 1e-300 is out of range [0.001, 0.05]"
           sim --seconds 1 --physics tests/app/physics/dt_tiny.yaml)
input_test("physics robots faster than recordings allow" 2
           "robots would drive faster than 2.5 m/s"
           match --blue bt --yellow fsm --physics tests/app/physics/too_fast.yaml)
input_test("a profile the world cannot simulate stops the game at that tick (exit 2)" 2
           "): the ball moves at"
           tournament --blue bt --yellow fsm --physics tests/app/physics/elastic_ball.yaml
           --duration 10 --out @TMP@/t)
input_test("tournament --shard 0/100001 (written, then refused by the reader)" 2
           "--shard must be K/N with 0 <= K < N <= 100000"
           tournament --blue bt --yellow fsm --shard 0/100001 --out @TMP@/t)
input_test("--games auto with a pilot whose sd is 0 (planned 4 games)" 2
           "pilot games all ended with the same goal difference (sd 0)"
           tournament --blue idle --yellow idle --games auto --effect 0.5 --pilot 2 --duration 2
           --out @TMP@/t)
input_test("a bt: tree may not be a device" 2 "/dev/zero: not a regular file (a device)"
           tournament --blue bt:/dev/zero --yellow fsm --out @TMP@/t)
input_test("calibrate --write-replays never replaces FIRASim's traces" 2
           "is the folder of the trace tests/data/firasim/ball_roll_v0.5.csv"
           calibrate tests/data/firasim/ball_roll_v0.5.csv --write-replays tests/data/firasim)
input_test("calibrate refuses a FIFO-like trace (a device) unopened" 2
           "/dev/zero: not a regular file (a device)" calibrate /dev/zero)
input_test("bt validate --coach refuses a node the coach does not have (was OK)" 2
           "declared in <TreeNodesModel> but not a node of the coach: Dribble"
           bt validate --coach tests/bt/data/cli/declared_only.xml)
input_test("bt validate without --coach accepts a declared-only node" 0 -
           bt validate tests/bt/data/cli/declared_only.xml)
input_test("merge refuses a directory without a manifest" 2 "tournament.json: no such file"
           merge @TMP@ --out @TMP@/m)
# bt run --coach: the coach's blackboard is seeded (the tree ticks past referee_pending and
# team_state), the leaves that read a game are named up front, and one that gets ticked unmocked
# says to mock it.
input_test("bt run --coach names the coach's leaves that need a --mock" 0
           "unless mocked (--mock ID=STATUSES): ChangeFromTwoStrikersToOneStriker, "
           bt run --coach strategy/trees/coach.xml --ticks 2 --mock ShouldContinueDefending=S
           --mock SwapFullbackAndWingback=F --mock SwapGoalkeeperAndWingback=S)
input_test("bt run --coach: an unmocked coach leaf that is ticked asks for a --mock" 2
           "ShouldContinueDefending): this node needs a coach to be ticked"
           bt run --coach strategy/trees/coach.xml --ticks 1)
# --junit: its folder is made; an impossible path is refused before any scenario runs.
input_test("scenario --junit is checked before the runs" 2
           "--junit /dev/null/junit.xml: cannot create a file there"
           scenario scenarios/bt/kickoff_for.yaml --junit /dev/null/junit.xml)
# A typo in a scenario key is named with the closest known key.
input_test("a scenario key typo gets a did-you-mean" 2
           "unknown key 'witihn' in an expectation (did you mean 'within'?)"
           scenario ${bad}/within_typo.yaml)

set(outputs_check ${CMAKE_CURRENT_SOURCE_DIR}/cli_outputs_check.sh)
foreach(case tournament-refuses-another-run tournament-interrupt-resumes merge-refuses-another-run
             render-refuses-and-force-clears record-checked-before-the-game reports-stay-inside
             tournament-kill9-keeps-finished-games tournament-repeated-signal tournament-locks-out
             tournament-extends-and-reruns tournament-damaged-run tournament-reads-inputs-once
             merge-refuses-other-physics bt-tree-inputs-bounded render-video-refuses-and-stages
             frames-lock-out)
  add_test(NAME "app: outputs ${case}" COMMAND sh ${outputs_check} $<TARGET_FILE:vsss> ${case})
  set_tests_properties("app: outputs ${case}" PROPERTIES LABELS app)
endforeach()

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
# The contact traces that agree today (docs/SIM.md has all nine): a second robot, a ball along a wall.
foreach(name push_contest_w50_w30 ball_along_wall_w30)
  add_test(NAME "calibrate: contacts/${name}" COMMAND vsss calibrate --physics firasim
           ${PROJECT_SOURCE_DIR}/tests/data/firasim/contacts/${name}.csv)
  set_tests_properties("calibrate: contacts/${name}" PROPERTIES LABELS "calibrate")
endforeach()

# calibrate --fit --write-profile FILE: the fitted profile is a file with its own name.
add_test(NAME "calibrate: --fit --write-profile writes a named profile that loads"
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/calibrate_profile_check.sh $<TARGET_FILE:vsss>)
set_tests_properties("calibrate: --fit --write-profile writes a named profile that loads"
                     PROPERTIES LABELS calibrate)

# vsss --version in every output, and a report's "Reproduce with" command run as printed.
add_test(NAME "app: version in every output; the report's reproduce command replays the games"
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/reproduce_check.sh $<TARGET_FILE:vsss>)
set_tests_properties("app: version in every output; the report's reproduce command replays the games"
                     PROPERTIES LABELS app)

# Plugins: a game with a BT leaf and a policy from examples/plugin, loaded with --plugin.
add_test(NAME "app: a game with a node and a policy from the example plugin"
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/plugin_check.sh $<TARGET_FILE:vsss>
                 $<TARGET_FILE:vsss_example_plugin>)
set_tests_properties("app: a game with a node and a policy from the example plugin"
                     PROPERTIES LABELS app)
add_dependencies(test_app vsss_example_plugin)
