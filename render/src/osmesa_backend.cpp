// The OSMesa backend: a software GL context (llvmpipe). OSMesa's own buffer is a 1x1 pixel that
// only makes the context current; frames are drawn into framebuffer objects (gl_draw.h).
#include <GL/osmesa.h>

#include <array>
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
  ~OsmesaBackend() override {
    if (OSMesaGetCurrentContext() == context_) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(context_);
  }
  OsmesaBackend(const OsmesaBackend&) = delete;
  OsmesaBackend& operator=(const OsmesaBackend&) = delete;

  using Backend::draw;
  void draw(const Scene& scene, Image& image) override {
    detail::checkDrawable(scene);
    if (!OSMesaMakeCurrent(context_, pixel_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
      throw BackendError("OSMesa could not make its context current");
    }
    if (renderer_.empty()) {
      const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
      renderer_ = r != nullptr ? r : "unknown renderer";
    }
    canvas_.draw(scene, image);
  }

  const Image& drawFrame(const Scene& scene) override {
    draw(scene, frame_);
    return frame_;
  }

  std::string name() const override {
    return "osmesa: " + (renderer_.empty() ? std::string("not used yet") : renderer_);
  }

 private:
  OSMesaContext context_ = nullptr;
  std::array<unsigned char, 4> pixel_{};  // OSMesa's buffer: the context stays bound to it
  detail::GlCanvas canvas_;
  Image frame_;  // drawFrame's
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
