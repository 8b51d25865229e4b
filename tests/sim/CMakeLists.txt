vsss_test(test_sim LABEL sim
  SOURCES test_field.cpp test_robot.cpp test_ball.cpp test_world.cpp test_referee.cpp
    test_impossible_state.cpp test_match.cpp test_recording.cpp test_placement_rules.cpp test_state_limits.cpp
    test_box2d_profiler.cpp test_random.cpp test_solver_order.cpp
  LIBS vsss_sim Threads::Threads box2d::box2d)
