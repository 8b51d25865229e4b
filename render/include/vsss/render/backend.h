#pragma once
// Drawing a Scene into pixels. The interface is the swap point between GL providers: OSMesa
// (llvmpipe, no display or GPU needed) today; Mesa 25.1 removed OSMesa, so an EGL surfaceless
// backend will implement the same interface (see docs/RENDER.md).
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
  // What draws, e.g. "osmesa: llvmpipe (LLVM 15.0.6, 256 bits)".
  virtual std::string name() const = 0;
};

// Software rendering through OSMesa. One backend per thread: its GL context is made current on
// the calling thread for each draw. Throws BackendError when OSMesa cannot create a context.
std::unique_ptr<Backend> makeOsmesaBackend();

// The backend the tools use (OSMesa today).
std::unique_ptr<Backend> makeBackend();

}  // namespace vsss::render
