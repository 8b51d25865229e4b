// The OSMesa backend: a software GL context (llvmpipe) rendering straight into an Image.
#include <GL/osmesa.h>

#include <string>

#include "gl_draw.h"
#include "vsss/render/backend.h"

namespace vsss::render {

namespace {

class OsmesaBackend final : public Backend {
 public:
  OsmesaBackend() {
    // No depth or stencil buffer: everything is 2D, drawn in order.
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              0,
                              OSMESA_STENCIL_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_COMPAT_PROFILE,
                              0};
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (context_ == nullptr) throw BackendError("OSMesa could not create a GL context");
  }
  ~OsmesaBackend() override { OSMesaDestroyContext(context_); }
  OsmesaBackend(const OsmesaBackend&) = delete;
  OsmesaBackend& operator=(const OsmesaBackend&) = delete;

  using Backend::draw;
  void draw(const Scene& scene, Image& image) override {
    if (scene.width < 1 || scene.height < 1 || scene.width > kMaxImageSide ||
        scene.height > kMaxImageSide) {
      throw std::invalid_argument("image size " + std::to_string(scene.width) + "x" +
                                  std::to_string(scene.height) + " is outside 1.." +
                                  std::to_string(kMaxImageSide) + " px per side");
    }
    tessellate(scene, list_);
    if (image.width != scene.width || image.height != scene.height ||
        image.rgba.size() != static_cast<std::size_t>(scene.width) * scene.height * 4) {
      image = Image(scene.width, scene.height);
    }
    if (!OSMesaMakeCurrent(context_, image.rgba.data(), GL_UNSIGNED_BYTE, scene.width,
                           scene.height)) {
      throw BackendError("OSMesa could not bind a " + std::to_string(scene.width) + "x" +
                         std::to_string(scene.height) + " buffer");
    }
    OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 of the buffer is the top of the picture
    if (renderer_.empty()) {
      const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
      renderer_ = r != nullptr ? r : "unknown renderer";
    }
    try {
      detail::drawWithCurrentContext(list_);
    } catch (...) {
      release();
      throw;
    }
    release();
  }

  std::string name() const override {
    return "osmesa: " + (renderer_.empty() ? std::string("not used yet") : renderer_);
  }

 private:
  // Unbinds so the context never points at an image that has moved on.
  static void release() { OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0); }

  OSMesaContext context_ = nullptr;
  DrawList list_;  // reused: its vertex array keeps its capacity from frame to frame
  std::string renderer_;
};

}  // namespace

std::unique_ptr<Backend> makeOsmesaBackend() {
  return std::make_unique<OsmesaBackend>();
}

std::unique_ptr<Backend> makeBackend() {
  return makeOsmesaBackend();
}

}  // namespace vsss::render

// LeakSanitizer hook, unused without sanitizers. OSMesaMakeCurrent keeps one framebuffer per
// visual in a global list that Mesa never frees: about 0.5 KiB once per process, not growing
// per frame, and not ours to free. Any binary that draws links this file, so sanitizer runs of
// tests and of `vsss render` stay clean.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libOSMesa.so\n";
}
