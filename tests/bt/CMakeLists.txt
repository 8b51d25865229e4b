vsss_test(test_bt LABEL bt
  SOURCES
    test_blackboard.cpp
    test_btcpp_traces.cpp
    test_decorators.cpp
    test_factory.cpp
    test_fallback.cpp
    test_file_logger.cpp
    test_if_then_else.cpp
    test_leaves.cpp
    test_loader.cpp
    test_parallel.cpp
    test_preconditions.cpp
    test_script.cpp
    test_sequence.cpp
    test_subtree.cpp
    test_testing.cpp
    test_threads.cpp
    test_tree.cpp
    test_value.cpp
    test_yield.cpp
  LIBS vsss_bt Threads::Threads)

# End-to-end: the `vsss bt` command, its output format and exit codes.
if(TARGET vsss)
  set(cli_check ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.sh)
  set(data tests/bt/data)  # relative: cli_check.sh runs from the source root
  function(bt_cli_test name expected_exit expected_output)
    add_test(NAME "bt: cli ${name}"
             COMMAND sh ${cli_check} $<TARGET_FILE:vsss> ${expected_exit} ${expected_output} ${ARGN})
    set_tests_properties("bt: cli ${name}" PROPERTIES LABELS bt)
  endfunction()
  bt_cli_test("run prints one line per transition and the root status" 0
              ${data}/cli/run_sequence.expected
              bt run ${data}/cli/sequence.xml --ticks 3 --mock Check=S,F --mock Act=R,S)
  bt_cli_test("run of the coach tree with mocks, --set and --enum" 0
              ${data}/cli/run_coach.expected
              bt run ${data}/coach.xml --ticks 3 --enum TeamState=attacking,defending
              --set use_two_strikers_mode=true --mock ShouldContinueAttacking=S,S,F
              --mock SwapToTwoStrikers=S --mock SwapToDefenseRoles=S --dt-ms 16)
  bt_cli_test("validate prints the tree" 0 ${data}/cli/validate_coach.expected
              bt validate ${data}/coach.xml)
  bt_cli_test("validate exits 2 on an unknown node ID" 2 -
              bt validate ${data}/errors/unknown_id.xml)
  bt_cli_test("validate exits 2 on malformed XML" 2 - bt validate ${data}/errors/malformed.xml)
  bt_cli_test("run exits 2 on a node without implementation" 2 -
              bt run ${data}/coach.xml --ticks 1)
  bt_cli_test("run exits 2 on a mock that matches no node" 2 -
              bt run ${data}/cli/sequence.xml --ticks 1 --mock Nope=S)
  bt_cli_test("run exits 2 without --ticks" 2 - bt run ${data}/cli/sequence.xml)
  bt_cli_test("help exits 0" 0 - bt run --help)
  bt_cli_test("model --coach prints the coach's TreeNodesModel" 0 - bt model --coach)
  bt_cli_test("run exits 2 on an unknown --tick-mode" 2 -
              bt run ${data}/cli/sequence.xml --ticks 1 --tick-mode twice)
  bt_cli_test("Repeat num_cycles 2147483647 ticks in bounded time" 0 -
              bt run ${data}/cli/repeat_huge.xml --ticks 3)
  bt_cli_test("tickOnce stops a Repeat that never ends, exit 2" 2 -
              bt run ${data}/cli/repeat_huge.xml --ticks 1 --tick-mode once)
endif()

# coach.xml's <TreeNodesModel> against the coach's registered nodes (needs the team library).
vsss_test(test_bt_coach_model LABEL bt SOURCES test_coach_model.cpp LIBS vsss_strategy)
