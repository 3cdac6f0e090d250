// The view of the label tests under perspective: a camera looking down at the world's XY plane
// (where a label with billboard off lies) from in front and above, y flipped for Vulkan's
// framebuffer. Inline, so each test keeps its own GLM configuration.
#pragma once

#include <glm/gtc/matrix_transform.hpp>

#include "meshtext/text.h"

namespace meshtext::test {

inline TextView angledView(uint32_t width, uint32_t height) {
  TextView view;
  view.width = width, view.height = height;
  view.cameraPosition = {0.4f, -2.0f, 1.6f};
  view.view = glm::lookAt(view.cameraPosition, glm::vec3(0), glm::vec3(0, 0, 1));
  view.projection = glm::perspective(glm::radians(45.0f), float(width) / float(height), 0.1f, 50.0f);
  view.projection[1][1] *= -1;
  return view;
}

}  // namespace meshtext::test
