# vsss_sim: field model, physics world, referee, match loop and recorder. Box2D is private.
vsss_library(vsss_sim
  SOURCES
    src/builtin_policies.cpp
    src/drive_model.cpp
    src/field.cpp
    src/match.cpp
    src/overlap.cpp
    src/physics_profiles.cpp
    src/placement_rules.cpp
    src/recording.cpp
    src/referee.cpp
    src/referee_command.cpp
    src/world.cpp
    src/world_state.cpp
  PRIVATE_LIBS box2d::box2d)
