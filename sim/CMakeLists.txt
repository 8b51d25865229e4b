# vsss_sim: field model, physics world, referee, match loop and recorder. Box2D is private.
vsss_library(vsss_sim
  SOURCES
    src/builtin_policies.cpp
    src/drive_model.cpp
    src/field.cpp
    src/match.cpp
    src/match_statistics.cpp
    src/overlap.cpp
    src/physics_profiles.cpp
    src/placement_rules.cpp
    src/recording.cpp
    src/referee.cpp
    src/referee_command.cpp
    src/state_limits.cpp
    src/world.cpp
    src/world_state.cpp
  PRIVATE_LIBS box2d::box2d)

if(VSSS_FUZZ)
  # The recording reader under libFuzzer (docs/INPUT.md): coverage for the library.
  target_compile_options(vsss_sim PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  add_executable(fuzz_recording fuzz/fuzz_recording.cpp)
  target_link_libraries(fuzz_recording PRIVATE vsss_sim)
  target_compile_options(fuzz_recording PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_recording PRIVATE -fsanitize=fuzzer,address,undefined)
  vsss_target_defaults(fuzz_recording)
endif()
# Box2D's step profiler off (src/box2d_profiler.cpp): linked whole into every executable that
# links vsss_sim, since nothing calls it by name and a plain archive member would be dropped.
add_library(vsss_box2d_profiler STATIC src/box2d_profiler.cpp)
target_include_directories(vsss_box2d_profiler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vsss_box2d_profiler PRIVATE box2d::box2d ${CMAKE_DL_LIBS})
vsss_target_defaults(vsss_box2d_profiler)
target_link_libraries(vsss_sim PUBLIC "$<LINK_LIBRARY:WHOLE_ARCHIVE,vsss_box2d_profiler>")
