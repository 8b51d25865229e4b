#include "gl_draw.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cstring>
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

bool hasExtension(const char* name) {
  GLint n = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &n);
  for (GLint i = 0; i < n; ++i) {
    const auto* e =
        reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
    if (e != nullptr && std::strcmp(e, name) == 0) return true;
  }
  return false;
}

void clear(Rgba bg) {
  glClearColor(bg.r / 255.0f, bg.g / 255.0f, bg.b / 255.0f, bg.a / 255.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

// Every triangle of `list` with alpha blending, in order.
void drawTriangles(const DrawList& list) {
  if (list.triangles.empty()) return;
  const Vertex* v = list.triangles.data();
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(2, GL_FLOAT, sizeof(Vertex), &v->x);
  glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), &v->colour);
  // Runs of opaque triangles are drawn without blending: the same pixels (an opaque colour
  // over anything is itself), but llvmpipe then writes without reading the target back, which
  // makes big fills several times cheaper (bench_render).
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
}

}  // namespace

void GlCanvas::resize(int width, int height) {
  if (width == width_ && height == height_) return;
  if (frame_.texture == 0) {  // the first draw: the context's fixed state
    can_copy_ = hasExtension("GL_ARB_copy_image");
    GLint most = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &most);
    if (most < kMaxImageSide) {
      throw BackendError("GL textures reach " + std::to_string(most) + " px per side, not " +
                         std::to_string(kMaxImageSide));
    }
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_DITHER);  // dithering would make pixels depend on position, not only colour
    // Every triangle has one colour: flat shading gives it exactly, without interpolating.
    glShadeModel(GL_FLAT);
    // Colour blends "over"; alpha accumulates so an opaque background stays opaque.
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
  }
  for (Target* t : {&frame_, &backdrop_}) {
    if (t->texture == 0) {
      glGenTextures(1, &t->texture);
      glGenFramebuffers(1, &t->framebuffer);
    }
    glBindTexture(GL_TEXTURE_2D, t->texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glBindFramebuffer(GL_FRAMEBUFFER, t->framebuffer);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t->texture, 0);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw BackendError("GL could not make a " + std::to_string(width) + "x" +
                         std::to_string(height) + " framebuffer");
    }
  }
  glBindTexture(GL_TEXTURE_2D, 0);
  check("framebuffer set-up");
  width_ = width;
  height_ = height;
  kept_.forget();  // the kept backdrop had the old size
}

void GlCanvas::bind(const Target& target) const {
  glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
  glViewport(0, 0, width_, height_);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  // Pixel coordinates, y down the picture: pixel row 0 is GL's row 0, which glReadPixels
  // returns first, so the image's row 0 is the top of the picture.
  glOrtho(0.0, width_, 0.0, height_, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

void GlCanvas::drawItems(const Scene& scene, std::size_t first, std::size_t last) {
  tessellate(scene, list_, first, last);
  drawTriangles(list_);
}

void GlCanvas::draw(const Scene& scene, Image& image) {
  resize(scene.width, scene.height);
  const std::size_t backdrop = backdropOf(scene);
  if (can_copy_ && backdrop > 0) {
    if (!kept_.holds(scene)) {
      kept_.forget();  // until the new backdrop is drawn
      bind(backdrop_);
      clear(scene.background);
      drawItems(scene, 0, backdrop);
      check("drawing the backdrop");
      kept_.keep(scene);
    }
    bind(frame_);
    glCopyImageSubData(backdrop_.texture, GL_TEXTURE_2D, 0, 0, 0, 0, frame_.texture, GL_TEXTURE_2D,
                       0, 0, 0, 0, width_, height_, 1);
    drawItems(scene, backdrop, scene.items.size());
  } else {
    bind(frame_);
    clear(scene.background);
    drawItems(scene, 0, scene.items.size());
  }
  check("drawing");
  if (image.width != scene.width || image.height != scene.height ||
      image.rgba.size() != static_cast<std::size_t>(scene.width) * scene.height * 4) {
    image = Image(scene.width, scene.height);
  }
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  check("reading the frame");
}

}  // namespace vsss::render::detail
