# The league's protocols, on 127.0.0.1 only (no multicast, no other address). Every test picks
# its own free ports, so ctest -j2 runs do not collide.
vsss_test(test_net LABEL net
  SOURCES test_wire.cpp test_hub.cpp test_play_client.cpp test_league_replay.cpp
          test_serve_links.cpp test_league_referee.cpp
  LIBS vsss_net vsss_app Threads::Threads)

# vsss serve + vsss play over loopback == vsss match, bit for bit (short games).
add_test(NAME "net: a lockstep loopback game equals the in-process game"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/loopback_game.sh $<TARGET_FILE:vsss> 3
                 --duration 20)
add_test(NAME "net: a lockstep loopback game equals the in-process game with latency and noise"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/loopback_game.sh $<TARGET_FILE:vsss> 10
                 --duration 20 --latency 3 --vision-noise 0.005 --heading-noise 0.03)
# A killed client costs the game at most its command timeout; a team that never comes ends it.
add_test(NAME "net: a dead remote team stops, and a silent one ends the game with exit 2"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/dead_client.sh $<TARGET_FILE:vsss>)
set_tests_properties(
  "net: a lockstep loopback game equals the in-process game"
  "net: a lockstep loopback game equals the in-process game with latency and noise"
  "net: a dead remote team stops, and a silent one ends the game with exit 2"
  PROPERTIES LABELS net)

# The Python example client (examples/) needs Debian's python3-protobuf: find a python3 that
# imports it (a user's own python3 on PATH may not).
set(vsss_python "")
foreach(candidate /usr/bin/python3 python3)
  find_program(vsss_python_candidate NAMES ${candidate} NO_CACHE)
  if(vsss_python_candidate)
    execute_process(COMMAND ${vsss_python_candidate} -c "import google.protobuf"
                    RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
    if(rc EQUAL 0)
      set(vsss_python ${vsss_python_candidate})
      break()
    endif()
  endif()
  unset(vsss_python_candidate)
endforeach()
if(vsss_python)
  add_test(NAME "net: the Python example client plays a game against fsm"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python_client.sh $<TARGET_FILE:vsss>
                   ${vsss_python} ${PROJECT_SOURCE_DIR}/examples/wheel_client.py
                   ${PROJECT_BINARY_DIR}/python)
  set_tests_properties("net: the Python example client plays a game against fsm"
                       PROPERTIES LABELS net)
else()
  message(WARNING "no python3 with google.protobuf (python3-protobuf): the Python example's "
                  "test is left out; scripts/install-deps.sh installs it")
endif()

# Listening endpoints obey the rules of destinations: nothing listens beyond 127.0.0.0/8 or joins
# a multicast group unless its flag says so (exit 2 naming the flag, before any game).
set(vsss_input_check ${PROJECT_SOURCE_DIR}/tests/app/cli_input_check.sh)
function(listen_test name expected_err)
  add_test(NAME "net: ${name}"
           COMMAND sh ${vsss_input_check} $<TARGET_FILE:vsss> 2 ${expected_err} ${ARGN})
  set_tests_properties("net: ${name}" PROPERTIES LABELS net)
endfunction()
listen_test("serve --commands 0.0.0.0 needs --other-hosts"
            "--commands: listening on 0.0.0.0:45123 takes datagrams from every interface: pass --other-hosts"
            serve --blue remote --yellow fsm --connect-timeout 1 --placements :45133
            --commands 0.0.0.0:45123)
listen_test("serve --placements on a multicast group needs --multicast"
            "--placements: listening on 224.0.0.1:45124 joins a multicast group: pass --multicast"
            serve --blue remote --yellow fsm --connect-timeout 1 --other-hosts
            --commands :45134 --placements 224.0.0.1:45124)
listen_test("serve --commands on another host's address needs --other-hosts"
            "--commands: listening on 10.1.2.3:45125 is not on 127.0.0.0/8: pass --other-hosts"
            serve --blue remote --yellow fsm --connect-timeout 1 --multicast
            --placements :45135 --commands 10.1.2.3:45125)
listen_test("play --vision 0.0.0.0 needs --other-hosts"
            "--vision: listening on 0.0.0.0:45126 takes datagrams from every interface: pass --other-hosts"
            play --team blue --policy fsm --idle-exit 1 --referee :45136 --vision 0.0.0.0:45126)
listen_test("play --referee on a multicast group needs --multicast"
            "--referee: listening on 224.5.23.2:45127 joins a multicast group: pass --multicast"
            play --team blue --policy fsm --idle-exit 1 --vision :45137
            --referee 224.5.23.2:45127)

# vsss referee as VSSReferee: serve (FIRASim's stand-in, real time) + referee + two play clients.
add_test(NAME "net: vsss referee referees a served league game by vsss match's rules"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/referee_game.sh $<TARGET_FILE:vsss> 1 20)
set_tests_properties("net: vsss referee referees a served league game by vsss match's rules"
                     PROPERTIES LABELS net TIMEOUT 200)
