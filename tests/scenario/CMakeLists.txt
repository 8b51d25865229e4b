vsss_test(test_scenario LABEL scenario-runner
  SOURCES test_scenario_files.cpp test_scenario_frames.cpp test_scenario_report.cpp
  LIBS vsss_app)
add_dependencies(test_scenario vsss)  # the CLI test runs the binary
