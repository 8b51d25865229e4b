#include "gl_draw.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <string>

#include "vsss/render/backend.h"

namespace vsss::render::detail {

namespace {

constexpr std::size_t kMaxVerticesPerCall = 3 * 1'000'000;  // keeps counts well inside GLsizei

void check(const char* what) {
  if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
    throw BackendError(std::string("GL error ") + std::to_string(e) + " in " + what);
  }
}

}  // namespace

void drawWithCurrentContext(const DrawList& list) {
  glViewport(0, 0, list.width, list.height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  // Pixel coordinates, y down: (0, 0) is the first row of the buffer.
  glOrtho(0.0, list.width, list.height, 0.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DITHER);  // dithering would make pixels depend on position, not only colour
  glEnable(GL_BLEND);
  // Colour blends "over"; alpha accumulates so an opaque background stays opaque.
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  const Rgba bg = list.background;
  glClearColor(bg.r / 255.0f, bg.g / 255.0f, bg.b / 255.0f, bg.a / 255.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  check("clear");

  if (!list.triangles.empty()) {
    const Vertex* v = list.triangles.data();
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, sizeof(Vertex), &v->x);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), &v->colour);
    // Runs of opaque triangles are drawn without blending: the same pixels (an opaque colour
    // over anything is itself), but llvmpipe then writes whole tiles without reading them back,
    // which makes the big fills (walls, field) several times cheaper (bench_render).
    const std::size_t n = list.triangles.size();
    auto opaque = [&](std::size_t first) { return list.triangles[first].colour.a == 255; };
    for (std::size_t first = 0; first < n;) {
      const bool solid = opaque(first);
      std::size_t end = first + 3;
      while (end < n && opaque(end) == solid && end - first < kMaxVerticesPerCall) end += 3;
      if (solid) {
        glDisable(GL_BLEND);
      } else {
        glEnable(GL_BLEND);
      }
      glDrawArrays(GL_TRIANGLES, static_cast<GLint>(first), static_cast<GLsizei>(end - first));
      first = end;
    }
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    check("draw");
  }
  glFinish();
}

}  // namespace vsss::render::detail
