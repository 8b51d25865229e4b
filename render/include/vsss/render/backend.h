#pragma once
// Drawing a Scene into pixels: OSMesa (GL through llvmpipe) draws the tessellator's triangles
// (tessellate.h). The seam stays an interface because Mesa 25.1 removed OSMesa: docs/RENDER.md
// says how an EGL backend would replace it behind the same calls.
#include <memory>
#include <stdexcept>
#include <string>

#include "vsss/render/image.h"
#include "vsss/render/scene.h"

namespace vsss::render {

// No GL context could be created or used.
struct BackendError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline constexpr int kMaxImageSide = 8192;  // px, per side, for any backend

class Backend {
 public:
  virtual ~Backend() = default;
  // Draws `scene` into a new scene.width x scene.height image. Throws std::invalid_argument for
  // a size outside [1, kMaxImageSide]. The same scene gives the same pixels on the same machine.
  Image draw(const Scene& scene) {
    Image image;
    draw(scene, image);
    return image;
  }
  // The same into `image`, whose memory is reused when it already has the scene's size: what a
  // loop over many frames calls, since a fresh 2 MiB buffer per frame costs page faults.
  virtual void draw(const Scene& scene, Image& image) = 0;
  // The same into an image the backend owns, valid and unchanged until this backend draws
  // again: what a window of frames calls. Because nobody else writes that image, a backend may
  // restore only the parts of a kept backdrop that the last frame drew over.
  virtual const Image& drawFrame(const Scene& scene) = 0;
  // What draws, e.g. "osmesa: llvmpipe (LLVM 15.0.6, 256 bits)".
  virtual std::string name() const = 0;
};

// Software rendering through OSMesa. One backend per thread: its GL context is made current on
// the calling thread for each draw. Throws BackendError when OSMesa cannot create a context.
std::unique_ptr<Backend> makeOsmesaBackend();

// The backend the tools use: OSMesa.
std::unique_ptr<Backend> makeBackend();

}  // namespace vsss::render
