#pragma once
// The interface every tracker implements: one image in, one target estimate out.

#include <string>

#include "gazelab/core/camera.hpp"

namespace gazelab {

class Tracker {
 public:
  virtual ~Tracker() = default;
  virtual std::string name() const = 0;
  virtual Target track(const Frame& frame) = 0;
};

}  // namespace gazelab
