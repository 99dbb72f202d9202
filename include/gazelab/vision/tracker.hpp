#pragma once
// The interface every tracker implements: one image in, one target estimate out.

#include <filesystem>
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
  // The two-tracker scheme (a second camera's tracker following the dominant one's, Sec. 4.2 of the 9-DoF head's
  // paper, Sec. 4.1 of the Babybot's): called before each track() of a non-dominant camera with the dominant
  // camera's tracker, to take whatever models it shares with one of its own kind. Most trackers share nothing.
  virtual void follow_lead(const Tracker& /*lead*/) {}
  // One frame of its inner pictures for the report (its own sub-folder of the run folder, which the report's
  // scripts read: saliency/, colour/, nose/), written once a run at mid-run by the dominant camera's tracker.
  virtual void write_report_pictures(const Frame& /*frame*/, const std::filesystem::path& /*run_folder*/) const {}
};

// Writes an image as folder/NAME.png; throws naming the file when it cannot.
void write_png(const std::filesystem::path& folder, const std::string& name, const cv::Mat& image);
// Writes text to a file; throws naming it when it cannot.
void write_text_file(const std::filesystem::path& file, const std::string& text);

}  // namespace gazelab
