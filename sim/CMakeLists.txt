# vsss_sim: field model, physics world, referee, match loop and recorder. Box2D is private.
vsss_library(vsss_sim
  SOURCES
    src/builtin_policies.cpp
    src/drive_model.cpp
    src/field.cpp
    src/match.cpp
    src/overlap.cpp
    src/placement_rules.cpp
    src/recording.cpp
    src/referee.cpp
    src/referee_command.cpp
    src/world.cpp
    src/world_state.cpp
  PRIVATE_LIBS box2d::box2d)

# Box2D's step profiler off (src/box2d_profiler.cpp): linked whole into every executable that
# links vsss_sim, since nothing calls it by name and a plain archive member would be dropped.
add_library(vsss_box2d_profiler STATIC src/box2d_profiler.cpp)
target_include_directories(vsss_box2d_profiler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vsss_box2d_profiler PRIVATE box2d::box2d ${CMAKE_DL_LIBS})
vsss_target_defaults(vsss_box2d_profiler)
target_link_libraries(vsss_sim PUBLIC "$<LINK_LIBRARY:WHOLE_ARCHIVE,vsss_box2d_profiler>")
