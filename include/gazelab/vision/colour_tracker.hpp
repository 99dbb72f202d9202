#pragma once
// The Babybot's colour segmentation (Metta, Gasteratos & Sandini, sec. 4.1, Figs. 4 and 6), on log-polar images.
//
// Bootstrapping, while the head is still and nothing is tracked: temporal differencing of consecutive working images
// finds moving pixels; their hue-saturation histogram accumulates into the object histogram, whose region is grown
// from its peak bin; the non-moving pixels update the background histogram. Tracking starts once the object model
// (the histogram restricted to its region) and the background are far enough apart (Bhattacharyya distance) and
// enough moving pixels were seen. Tracking: back-project the object model, threshold, and take the centroid of the
// segmented pixels (eq. 5) in Cartesian coordinates: each log-polar pixel counts at its cell's centroid, weighted by
// its cell's area (averaging ring and sector indices breaks at the 0 / 2 pi seam).

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "gazelab/vision/logpolar.hpp"
#include "gazelab/vision/tracker.hpp"

namespace gazelab {

struct ColourTrackerOptions {
  // true: work on the log-polar image (the paper's 32 x 64); false: on the Cartesian image resized (area averaging)
  // to `width` columns, the height keeping the aspect ratio.
  bool logpolar = true;
  int width = 64;
  LogPolarOptions sampler;
  // The paper's 14 x 10 bins; hue spans 0..360 degrees (circular: bins 0 and hue_bins-1 are neighbours), saturation
  // 0..1.
  int hue_bins = 14;
  int sat_bins = 10;
  // hsi: S = 1 - 3 min(R,G,B) / (R+G+B), in [0, 1] as Fig. 4 shows. printed: eq. 4 as printed,
  // S = 1 - min / (R+G+B), which spans only [2/3, 1]: with the histogram still over 0..1 every colour lands in the
  // top bins (the paper's reading, kept to show the trap). Hue is eq. 3 either way:
  // H = atan2(sqrt(3)(G-B), (R-G)+(R-B)), wrapped to 0..360.
  enum Saturation { hsi, printed };
  Saturation saturation = hsi;
  // Hue is undefined for greys and dark pixels: pixels with HSI saturation below min_saturation or intensity
  // (R+G+B)/3 below min_intensity (grey levels) enter no histogram and are never segmented (not in the paper). The
  // saturation test uses the HSI form whichever `saturation` bins the pixels, so both readings drop the same pixels.
  // Default 0 (the paper's): dropping greys leaves a background histogram of the few saturated pixels in view, which
  // in a grey room are the object's own still interior, and object and background can no longer be told apart.
  double min_saturation = 0.0;
  double min_intensity = 0.0;
  // A pixel moves when its grey level changes by more than this between consecutive working images (not given).
  double motion_threshold = 20.0;
  // Region growing from the object histogram's peak bin over 8-neighbour bins holding at least this fraction of the
  // peak (the paper: "a significant fraction", not given).
  double region_fraction = 0.2;
  // Background histogram B <- (1 - rate) B + rate h of the non-moving pixels, only while the head is still and nothing
  // is tracked (rate not given).
  double background_rate = 0.1;
  // Tracking starts when the Bhattacharyya distance sqrt(1 - sum sqrt(o b)) between the object model and the
  // background histogram reaches this (the paper: "differ enough", citing [3]; no threshold given)...
  double start_distance = 0.5;
  // ... and the head has been still for at least this many frames, so that the background histogram has seen what
  // the object uncovers (not in the paper; 10 frames = 0.4 s at 25 Hz: deciding on the first differences takes the
  // uncovered background, absent from the first frame's histogram, for the object; a scenario's `preset: paper`
  // sets it and min_contrast to 0)...
  int min_still_frames = 10;
  // ... and at least this many moving pixels with a defined hue have entered the object histogram (not given).
  int min_moving_pixels = 40;
  // ... and the object's colours are at least this many times more frequent among the moving pixels than in the
  // background (ratio of the region's share of the two histograms; not in the paper: without it a colourless object
  // on a many-coloured background would start on the colours it uncovers; 0 switches it off).
  double min_contrast = 3.0;
  // Back-projection: a pixel's value is its bin's object-model count over the model's peak (0 outside the region);
  // pixels above this are segmented (not given). The region already holds bins of at least region_fraction of the
  // peak, so the threshold bites only when set above region_fraction.
  double backproject_threshold = 0.1;
  // Fewer segmented working pixels than this: no target this frame (not given).
  int min_pixels = 4;
  // This many consecutive frames without a target while tracking: forget the object and bootstrap again (not given;
  // 25 frames = 1 s at the paper's 25 Hz). 0: never.
  int lost_frames = 25;
  // The paper: "if the color is guessed well, the color segmentation will succeed; otherwise the object will be
  // temporarily labeled as uninteresting". A model forgotten after lost_frames misses is set aside for this many
  // frames: the bootstrap that follows leaves the moving pixels of its colours out, and so looks elsewhere (the
  // duration is not given; 50 frames = 2 s at 25 Hz). 0: the next bootstrap may guess the same colours again.
  int uninteresting_frames = 50;
};

class ColourTracker : public Tracker {
 public:
  enum State { bootstrapping = 0, tracking = 1 };

  explicit ColourTracker(ColourTrackerOptions options = {});
  std::string name() const override { return "colour"; }
  // The target in frame.image pixel coordinates; confidence is the area-weighted mean back-projection value (0..1) of
  // the segmented pixels.
  Target track(const Frame& frame) override;
  void set_head_still(bool still) override;
  // colour_distance (Bhattacharyya, object model vs background), colour_pixels (segmented working pixels),
  // colour_state (0 bootstrapping, 1 tracking).
  std::vector<std::string> diagnostic_names() const override;
  std::vector<double> diagnostics() const override;
  // The working image and its segmentation (in log-polar mode the cortical ones and both mapped back to the retina).
  std::vector<std::pair<std::string, cv::Mat>> maps() const override;

  // CV_32F hue_bins x sat_bins (rows = hue), normalised to sum 1 (all zero before any data). The object histogram is
  // the object model: the accumulated moving-pixel histogram restricted to its grown region.
  const cv::Mat& object_histogram() const { return object_; }
  const cv::Mat& background_histogram() const { return background_; }
  // The accumulated histogram of moving pixels (counts), before the region is cut out.
  const cv::Mat& moving_histogram() const { return moving_; }
  // The last segmentation, CV_8U 0/255, in the working image (rings x sectors in log-polar mode).
  const cv::Mat& segmented() const { return segmented_; }
  // The sampler for the frames' size (built on the first frame; nullptr before it and in Cartesian mode).
  const LogPolarSampler* sampler() const { return sampler_.get(); }
  // The last working image (BGR): the cortical image in log-polar mode, the resized image otherwise.
  cv::Mat last_cortical() const { return working_.clone(); }
  // Both eyes segment one object (Sec. 4.1: "the centroid is estimated in both eyes"): once the lead tracker (the
  // dominant camera's) tracks, this one takes its object model, region and background, and tracks with them.
  void share_model_from(const ColourTracker& lead);
  void follow_lead(const Tracker& lead) override;
  // colour/: the image, its log-polar (cortical) counterpart and that mapped back, the segmented region, and the
  // object and background histograms (the report's Fig. 2 and Fig. 4).
  void write_report_pictures(const Frame& frame, const std::filesystem::path& run_folder) const override;
  State state() const { return state_; }
  double distance() const { return distance_; }
  const ColourTrackerOptions& options() const { return options_; }

  // Eqs. 3 and 4 for one BGR pixel: hue in degrees 0..360, saturation in the chosen reading.
  static double hue_of(const cv::Vec3b& bgr);
  static double saturation_of(const cv::Vec3b& bgr, ColourTrackerOptions::Saturation reading);

 private:
  void prepare(const cv::Mat& image);
  void bin_pixels();
  void bootstrap();
  void update_model();
  int segment();
  void reset_object();

  ColourTrackerOptions options_;
  std::unique_ptr<LogPolarSampler> sampler_;
  cv::Size frame_size_;
  cv::Mat working_, grey_, previous_grey_;
  std::vector<int> bins_;                  // per working pixel, hue * sat_bins + sat, or -1 (undefined hue)
  std::vector<int> previous_bins_;         // the previous still frame's (valid while previous_grey_ is)
  std::vector<double> weight_;             // per working pixel, its Cartesian area (cell area; 1 in Cartesian mode)
  std::vector<Eigen::Vector2d> position_;  // per working pixel, its Cartesian position in the frame
  cv::Mat moving_, object_, background_, region_;
  cv::Mat segmented_;
  bool head_still_ = true;
  bool background_seen_ = false;
  State state_ = bootstrapping;
  double distance_ = 0.0;
  int moving_seen_ = 0;
  int still_frames_ = 0;        // consecutive still frames while bootstrapping
  cv::Mat uninteresting_;       // CV_8U hue_bins x sat_bins: the colours of the last model that failed
  int uninteresting_left_ = 0;  // frames it stays set aside
  cv::Mat aside_;               // CV_8U working image: where the set-aside object's pixels lie, or lay, dilated
  int pixels_ = 0;
  int missed_ = 0;
};

}  // namespace gazelab
