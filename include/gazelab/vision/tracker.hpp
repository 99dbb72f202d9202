#pragma once
// The interface every tracker implements: one image in, one target estimate out.

#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

#include "gazelab/core/camera.hpp"

namespace gazelab {

class Tracker {
 public:
  virtual ~Tracker() = default;
  virtual std::string name() const = 0;
  virtual Target track(const Frame& frame) = 0;
  // Named per-frame values for the log (cue reliabilities, ...): fixed names, values after each track().
  virtual std::vector<std::string> diagnostic_names() const { return {}; }
  virtual std::vector<double> diagnostics() const { return {}; }
  // The loop tells trackers whether the head is still (no joint moving): motion cues such as temporal differencing
  // hold only then. Trackers that need no such cue ignore it.
  virtual void set_head_still(bool /*still*/) {}
  // Its inner pictures after the last track(), by name (saliency maps, a segmentation), 8-bit grey or BGR, for
  // the viewer; none for a tracker that has none.
  virtual std::vector<std::pair<std::string, cv::Mat>> maps() const { return {}; }
  // Whether track() looks at the frame's image (false: its truth alone). A simulated camera whose image nothing
  // reads is not rendered.
  virtual bool reads_images() const { return true; }
};

}  // namespace gazelab
