# The app layer: tournament statistics, planning, files and merging, and the two subcommands run
# in-process (linked from vsss_commands, as the vsss binary is).
find_package(nlohmann_json 3 REQUIRED)  # the tests read summary.json
vsss_test(test_app LABEL app
  SOURCES
    test_stats.cpp
    test_tournament.cpp
    test_tournament_files.cpp
    test_cmd_tournament.cpp
    test_input.cpp
    test_extending.cpp
    test_cmd_pairings.cpp
    test_policies.cpp
    test_match_statistics.cpp
    test_calibrate.cpp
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
input_test("merge refuses a directory without a manifest" 2 "tournament.json: no such file"
           merge @TMP@ --out @TMP@/m)

set(outputs_check ${CMAKE_CURRENT_SOURCE_DIR}/cli_outputs_check.sh)
foreach(case tournament-refuses-another-run tournament-interrupt-resumes merge-refuses-another-run
             render-refuses-and-force-clears record-checked-before-the-game reports-stay-inside)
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
