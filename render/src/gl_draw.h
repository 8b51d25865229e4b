#pragma once
// Draws Scenes into Images with the GL context current on this thread: fixed-function drawing
// into a framebuffer object, read back with glReadPixels (GL 3.0 framebuffer objects and
// ARB_copy_image, which OSMesa's llvmpipe and a compatibility-profile EGL context provide).
// Shared by the GL backends.
#include <cstdint>

#include "kept_backdrop.h"
#include "vsss/render/image.h"
#include "vsss/render/scene.h"
#include "vsss/render/tessellate.h"

namespace vsss::render::detail {

class GlCanvas {
 public:
  // Draws `scene` into `image` (resized to the scene). A scene with a backdrop (Scene::backdrop)
  // keeps the backdrop's pixels in a texture: the next scene with the same backdrop copies them
  // instead of drawing them again. Throws BackendError on a GL error. GL objects are made at the
  // first draw and live as long as the context.
  void draw(const Scene& scene, Image& image);

 private:
  struct Target {
    std::uint32_t texture = 0;
    std::uint32_t framebuffer = 0;
  };
  void resize(int width, int height);
  void bind(const Target& target) const;
  void drawItems(const Scene& scene, std::size_t first, std::size_t last);

  int width_ = 0;
  int height_ = 0;
  bool can_copy_ = false;  // ARB_copy_image: the backdrop can be copied, so it is kept
  Target frame_;
  Target backdrop_;
  KeptBackdrop kept_;  // what backdrop_ holds
  DrawList list_;      // reused: its vertex array keeps its capacity from frame to frame
};

}  // namespace vsss::render::detail
