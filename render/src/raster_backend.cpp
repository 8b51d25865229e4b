// The raster backend: the tessellator's triangles drawn by our own scanline rasterizer
// (raster.h) straight into the image. No GL and no library to depend on.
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
    start(scene, image);
    tessellate(scene, list_, detail::backdropOf(scene), scene.items.size());
    detail::drawTriangles(list_.triangles, image);
  }

  const Image& drawFrame(const Scene& scene) override {
    detail::checkDrawable(scene);
    const bool backdrop = detail::backdropOf(scene) > 0;
    if (backdrop && frame_on_backdrop_ && kept_.holds(scene)) {
      touched_.copy(backdrop_, frame_);  // only what the last frame drew over the backdrop
    } else {
      start(scene, frame_);
    }
    touched_.reset(scene.width, scene.height);
    tessellate(scene, list_, detail::backdropOf(scene), scene.items.size());
    detail::drawTriangles(list_.triangles, frame_, &touched_);
    frame_on_backdrop_ = backdrop;
    return frame_;
  }

  std::string name() const override { return "raster: scanline, 1/256 px vertices"; }

 private:
  // Gives `image` the scene's size and its first pixels: the kept backdrop (drawn first when
  // the scene's differs) or the background.
  void start(const Scene& scene, Image& image) {
    if (image.width != scene.width || image.height != scene.height ||
        image.rgba.size() != static_cast<std::size_t>(scene.width) * scene.height * 4) {
      image = Image(scene.width, scene.height);
    }
    const std::size_t backdrop = detail::backdropOf(scene);
    if (backdrop == 0) {
      fillPixels(image.rgba.data(), image.rgba.size() / 4, scene.background);
      return;
    }
    if (!kept_.holds(scene)) {
      kept_.forget();              // until the new backdrop is drawn
      frame_on_backdrop_ = false;  // frame_ was drawn on the old one
      if (backdrop_.width != scene.width || backdrop_.height != scene.height) {
        backdrop_ = Image(scene.width, scene.height);
      }
      fillPixels(backdrop_.rgba.data(), backdrop_.rgba.size() / 4, scene.background);
      tessellate(scene, list_, 0, backdrop);
      detail::drawTriangles(list_.triangles, backdrop_);
      kept_.keep(scene);
    }
    image.rgba = backdrop_.rgba;  // same size: a copy into the image's memory
  }

  detail::KeptBackdrop kept_;
  Image backdrop_;  // the kept backdrop's pixels
  DrawList list_;   // reused: its vertex array keeps its capacity from frame to frame
  // drawFrame's image; when frame_on_backdrop_, it is backdrop_ except in the touched_ tiles.
  Image frame_;
  detail::TileMask touched_;
  bool frame_on_backdrop_ = false;
};

}  // namespace

std::unique_ptr<Backend> makeRasterBackend() {
  return std::make_unique<RasterBackend>();
}

std::unique_ptr<Backend> makeBackend() {
  return makeRasterBackend();
}

}  // namespace vsss::render
