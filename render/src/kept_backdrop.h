#pragma once
// What every backend shares: the size check, and which backdrop (Scene::backdrop) it keeps drawn.
#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "vsss/render/backend.h"
#include "vsss/render/scene.h"

namespace vsss::render::detail {

// Throws std::invalid_argument for a scene whose size is outside [1, kMaxImageSide] px.
inline void checkDrawable(const Scene& scene) {
  if (scene.width < 1 || scene.height < 1 || scene.width > kMaxImageSide ||
      scene.height > kMaxImageSide) {
    throw std::invalid_argument("image size " + std::to_string(scene.width) + "x" +
                                std::to_string(scene.height) + " is outside 1.." +
                                std::to_string(kMaxImageSide) + " px per side");
  }
}

// The scene's backdrop count, cut to its items.
inline std::size_t backdropOf(const Scene& scene) {
  return std::min(scene.backdrop, scene.items.size());
}

// The backdrop a backend holds drawn: the size, background, view, clip and first items of the
// scene it was drawn from. A scene with all of these equal has the same backdrop pixels.
class KeptBackdrop {
 public:
  bool holds(const Scene& scene) const {
    const std::size_t n = backdropOf(scene);
    return !kept_.items.empty() && kept_.items.size() == n && kept_.width == scene.width &&
           kept_.height == scene.height && kept_.background == scene.background &&
           kept_.view == scene.view && kept_.world_clip == scene.world_clip &&
           std::equal(kept_.items.begin(), kept_.items.end(), scene.items.begin());
  }
  void keep(const Scene& scene) {
    const auto n = static_cast<std::ptrdiff_t>(backdropOf(scene));
    kept_ = Scene{scene.width, scene.height, scene.background, scene.view, {}, 0, scene.world_clip};
    kept_.items.assign(scene.items.begin(), scene.items.begin() + n);
    kept_.backdrop = kept_.items.size();
  }
  void forget() { kept_.items.clear(); }

 private:
  Scene kept_;  // an empty one holds nothing
};

}  // namespace vsss::render::detail
