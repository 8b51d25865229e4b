# vsss_render: scenes from snapshots (no GL), drawn off-screen by OSMesa, PNG files written by
# stb_image_write (deflate by zlib) and read by stb_image. Reads sim's state types only.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(ZLIB REQUIRED)  # deflate for stb_image_write (zlib1g-dev)

vsss_library(vsss_render
  SOURCES
    src/contact_sheet.cpp
    src/frame_input.cpp
    src/frame_scene.cpp
    src/gl_draw.cpp
    src/histogram.cpp
    src/image.cpp
    src/osmesa_backend.cpp
    src/png_write.cpp
    src/scene.cpp
    src/tessellate.cpp
    src/text.cpp
  PUBLIC_LIBS vsss_sim
  # libstb ships the stb implementations (no *_IMPLEMENTATION macro here); headers in <stb/...>.
  PRIVATE_LIBS PkgConfig::OSMESA stb ZLIB::ZLIB)
