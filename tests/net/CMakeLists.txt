# The league's protocols, on 127.0.0.1 only (no multicast, no other address). Every test picks
# its own free ports, so ctest -j2 runs do not collide.
vsss_test(test_net LABEL net
  SOURCES test_wire.cpp test_hub.cpp test_play_client.cpp test_league_replay.cpp
          test_serve_links.cpp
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
