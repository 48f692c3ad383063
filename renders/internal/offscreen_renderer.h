#pragma once
// Draws a Scene through a Camera into an Image with OpenGL on OSMesa, Mesa's software
// rasteriser: no display and no GPU, so it runs headless in CI. The one place the bench calls
// OpenGL.

#include <memory>

#include "renders/internal/camera.h"
#include "renders/internal/image.h"
#include "renders/internal/scene.h"

namespace faultbench::renders::internal {

class OffscreenRenderer {
 public:
  // An OSMesa context and a width x height colour and depth buffer. Throws base::InputError
  // when OSMesa cannot make one (a size it refuses, no memory).
  OffscreenRenderer(int width, int height);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  int width() const;
  int height() const;

  // The camera's size must be the renderer's. One thread at a time: OpenGL draws in the
  // context made current for the call.
  Image render(const Scene& scene, const Camera& camera);

 private:
  struct Context;
  std::unique_ptr<Context> context_;
};

}  // namespace faultbench::renders::internal
