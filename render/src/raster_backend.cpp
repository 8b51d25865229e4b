// The raster backend: the tessellator's triangles drawn by our own scanline rasterizer
// (raster.h) straight into the image. No GL, no library: the same pixels on every machine.
#include <string>

#include "kept_backdrop.h"
#include "raster.h"
#include "vsss/render/backend.h"
#include "vsss/render/tessellate.h"

namespace vsss::render {

namespace {

class RasterBackend final : public Backend {
 public:
  using Backend::draw;
  void draw(const Scene& scene, Image& image) override {
    detail::checkDrawable(scene);
    if (image.width != scene.width || image.height != scene.height ||
        image.rgba.size() != static_cast<std::size_t>(scene.width) * scene.height * 4) {
      image = Image(scene.width, scene.height);
    }
    const std::size_t backdrop = detail::backdropOf(scene);
    if (backdrop > 0) {
      if (!kept_.holds(scene)) {
        kept_.forget();  // until the new backdrop is drawn
        if (backdrop_.width != scene.width || backdrop_.height != scene.height) {
          backdrop_ = Image(scene.width, scene.height);
        }
        fillPixels(backdrop_.rgba.data(), backdrop_.rgba.size() / 4, scene.background);
        tessellate(scene, list_, 0, backdrop);
        detail::drawTriangles(list_.triangles, backdrop_);
        kept_.keep(scene);
      }
      image.rgba = backdrop_.rgba;  // same size: a copy into the image's memory
    } else {
      fillPixels(image.rgba.data(), image.rgba.size() / 4, scene.background);
    }
    tessellate(scene, list_, backdrop, scene.items.size());
    detail::drawTriangles(list_.triangles, image);
  }

  std::string name() const override { return "raster: scanline, 1/256 px vertices"; }

 private:
  detail::KeptBackdrop kept_;
  Image backdrop_;  // the kept backdrop's pixels
  DrawList list_;   // reused: its vertex array keeps its capacity from frame to frame
};

}  // namespace

std::unique_ptr<Backend> makeRasterBackend() {
  return std::make_unique<RasterBackend>();
}

std::unique_ptr<Backend> makeBackend() {
  return makeRasterBackend();
}

}  // namespace vsss::render
