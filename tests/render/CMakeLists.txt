vsss_test(test_render LABEL render
  SOURCES
    test_contact_sheet.cpp
    test_frame_input.cpp
    test_frame_marks.cpp
    test_frame_scene.cpp
    test_histogram.cpp
    test_image.cpp
    test_backends.cpp
    test_scene.cpp
    test_tessellate.cpp
    test_text.cpp
  LIBS vsss_render)

# `vsss render` in-process: needs the app layer, which the top level adds before tests/.
if(TARGET vsss_commands)
  vsss_test(test_render_cli LABEL render SOURCES test_cmd_render.cpp LIBS vsss_commands vsss_render)
endif()
