#pragma once
// Democratic Integration (Triesch & von der Malsburg 2001, as in Kim, Lau & Triesch): motion, colour, shape and
// prediction cues whose saliency maps are summed by reliabilities that follow each cue's agreement with the result.

#include <array>
#include <deque>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "gazelab/vision/tracker.hpp"

namespace gazelab {

// The colour cue's initial model: a colour (R, G, B 0..255) and the widths of its pie slice in UV.
// The paper supplies colour models (Sec. 3.4, 5) but gives no numbers. Ours come from a published colour standard,
// never from the renderer's materials, so the cue meets the rendered target as it would a real one: near, not on it.
// The ball's is the X-Rite ColorChecker Classic's "yellow green" patch (no. 11; sRGB 157, 188, 64), of its 24 the
// nearest in hue to a tennis ball's felt. The face's is its "light skin" patch (no. 2; 194, 150, 130; see
// components.cpp). The values are the manufacturer's published sRGB ones (the chart's pre-2014 formulation).
struct ColorPrior {
  cv::Vec3d rgb{157, 188, 64};   // ColorChecker no. 11, yellow green
  double hue_width = 0.30;       // sigma_h, rad: slice half-width and the patch-hue threshold
  double saturation_width = 25;  // sigma_s, UV units
  double brightness_width = 70;  // sigma_Y, Y units
};

struct DemocraticOptions {
  int width = 160;  // tracking resolution; frames are resized to it
  int height = 120;
  double motion_threshold = 15.0;
  int motion_blur = 5;  // 5 for the ball, 7 for faces
  // The difference image is taken between this frame and the one motion_interval frames before it: 1, the paper's
  // consecutive frames. A target moving under a pixel a frame leaves a sliver of difference at its edges, and none
  // inside where it is flat; over n frames the sliver is n times wider (a departure, for slow targets).
  int motion_interval = 1;
  int color_blur = 3;  // 3 for the ball, 5 for faces
  int template_size = 7;
  double shape_k = 0.002;
  double prediction_sigma = 10.0;
  double detection_threshold = 0.6;  // T
  double alpha_reliability = 0.1;
  double alpha_cue = 0.05;
  std::array<double, 4> initial_reliability{0.55, 0.45, 0.0, 0.0};  // motion, colour, shape, prediction
  std::array<bool, 4> disabled{false, false, false, false};         // switched-off cues keep reliability 0
  ColorPrior color;
  // The estimate eq. 2 gives: argmax, the result map's maximum itself (the paper); or centroid (a departure), the
  // result-weighted centroid of the connected region around the maximum where the map is within 10% of it (within
  // 8 tracking px). Colour and shape give plateaus as wide as the target, so the bare argmax lands on a plateau's
  // edge wherever motion or prediction tip it (4 px off a 10 px ball).
  enum class Estimate { argmax, centroid };
  Estimate estimate = Estimate::centroid;
  // How the shape cue's arbitrary first template (the image centre) becomes the target's: blend, by eq. 5 at
  // alpha_cue from the first detection on, as every other model (the paper); or whole (a departure), replaced at
  // once by a patch the other cues agree on, taken once the target has been held for 5 frames and has nearly
  // stopped (moved at most 0.5 px in the last frame), which then is the model it relaxes back to.
  enum class ShapeStart { blend, whole };
  ShapeStart shape_start = ShapeStart::whole;
  // Past the paper (the best preset): a sub-pixel read-out. The target reported is the centroid of the colour
  // model's unblurred membership at the frame's own resolution, over the region connected to eq. 2's estimate
  // within refine_radius (tracking pixels, the half-width of a square window: a target wider than the window has
  // its centroid pulled towards eq. 2's estimate), refine_iterations times re-centred; eq. 2's estimate itself still
  // drives the prediction cue and the models' adaptation. The blurred, re-weighted result map's peak trails a
  // moving target by its motion cue and sits where the cues' plateaus overlap; the colour segment's centroid does
  // neither.
  bool subpixel = false;
  double refine_radius = 12.0;
  int refine_iterations = 2;
  double refine_growth = 1.3;   // a region grown past this times its last accepted area has merged with another
  int refine_hold_frames = 30;  // ... for at most this many frames; after them it is taken as the target's
  // Past the paper (the best preset): the prediction cue in the world. Eq. 14 extrapolates the last two estimates
  // in the image; on a moving head that predicts a target that turns with the eyes, and a target the eyes hold at
  // the image's centre is predicted to stay there whatever the eyes do, which feeds the eyes' own motion back as
  // the target's. With world_prediction the two estimates are directions through the camera's pose at their frames
  // (Frame::pose, from the joints), extrapolated there and projected through this frame's pose. A frame without a
  // pose predicts in the image, as eq. 14.
  bool world_prediction = false;
  // Past the paper (the best preset), with subpixel and world_prediction: an occlusion hold. While the colour region
  // has merged with something of the target's colour (refine_growth: a distractor crossing in front of the target),
  // eq. 2's maximum lies on whichever of the two the cues tip it to. Then the estimate is the target's direction
  // coasting at its mean rate over the last hold_velocity_frames frames before the merge (1: held still), and the
  // reliabilities and the colour and shape models are not adapted (they would learn the distractor), until the
  // region is the target's alone again or refine_hold_frames have passed. A frame without a pose is not held.
  bool occlusion_hold = false;
  int hold_velocity_frames = 8;
};

class DemocraticTracker : public Tracker {
 public:
  enum Cue { motion = 0, color = 1, shape = 2, prediction = 3 };
  static constexpr std::array<const char*, 4> kCueNames{"motion", "color", "shape", "prediction"};

  explicit DemocraticTracker(DemocraticOptions options = {});
  std::string name() const override { return "democratic"; }
  Target track(const Frame& frame) override;
  std::vector<std::string> diagnostic_names() const override;
  std::vector<double> diagnostics() const override;
  // The four cues' saliency maps and the result map (1.0 = 255).
  std::vector<std::pair<std::string, cv::Mat>> maps() const override;
  // Sec. 4.2: a second eye's tracker that shares the dominant eye's object models (colour table, template).
  void share_models_from(const DemocraticTracker& other);
  void follow_lead(const Tracker& lead) override;
  // saliency/: the cue saliency maps and result map as 8-bit PNGs (1.0 = 255) with the reliabilities (Fig. 9).
  void write_report_pictures(const Frame& frame, const std::filesystem::path& run_folder) const override;

  // State after the last track(): per-cue saliency (CV_32F, tracking resolution), reliabilities, the result map.
  const cv::Mat& saliency(Cue cue) const { return saliency_[cue]; }
  double reliability(Cue cue) const { return reliability_[cue]; }
  const cv::Mat& result() const { return result_; }
  double result_max() const { return result_max_; }
  const DemocraticOptions& options() const { return options_; }

 private:
  void motion_cue(const cv::Mat& gray);
  void color_cue(const cv::Mat& yuv);
  void shape_cue(const cv::Mat& gray);
  void prediction_cue(const Frame& frame);
  // Between the tracking image's pixels and the frame's (pixel centres at integers in both).
  cv::Point2d frame_pixel(const Frame& frame, cv::Point2d tracking) const;
  cv::Point2d tracking_pixel(const Frame& frame, cv::Point2d pixel) const;
  // Between tracking pixels and directions through the frame's pose (none without a pose, or behind the camera).
  std::optional<Eigen::Vector3d> direction_of(const Frame& frame, cv::Point2d tracking) const;
  std::optional<cv::Point2d> tracking_pixel_of(const Frame& frame, const Eigen::Vector3d& direction) const;
  void adapt_color(const cv::Mat& yuv, cv::Point at, bool detected);
  void adapt_shape(const cv::Mat& gray, cv::Point at, bool detected);
  cv::Mat slice_table(double hue, double saturation) const;
  // The centroid of the colour model's membership in frame pixels near `at` (frame pixels), if any is there.
  struct Region {
    cv::Point2d centre;  // frame pixels
    double area = 0;     // summed membership, frame pixels
  };
  std::optional<Region> colour_centroid(const cv::Mat& frame_yuv, cv::Point2d at) const;

  DemocraticOptions options_;
  std::array<cv::Mat, 4> saliency_;
  std::array<double, 4> reliability_;
  cv::Mat result_;
  double result_max_ = 0.0;
  std::deque<cv::Mat> previous_grays_;  // the last motion_interval frames, oldest first
  // Colour model: similarity over (V, U) in 0..255, and the accepted brightness.
  cv::Mat table_, table0_;
  double y_mean_ = 0.0, y_mean0_ = 0.0;
  // Shape model: a grey template, float.
  cv::Mat template_, template0_;
  bool shape_bootstrapped_ = false;
  int held_frames_ = 0;        // consecutive frames with a detection
  double region_area_ = 0;     // subpixel: the colour region's last accepted area (0: none yet)
  int merged_frames_ = 0;      // subpixel: frames since the region grew past refine_growth
  cv::Point2d refine_offset_;  // subpixel: the last accepted refinement, from eq. 2's estimate
  std::optional<cv::Point2d> last_, before_last_;
  // world_prediction: the last two estimates' directions; occlusion_hold: the last hold_velocity_frames ones before
  // a merge, and the held direction and its rate per frame while one lasts.
  std::optional<Eigen::Vector3d> last_direction_, before_last_direction_;
  std::deque<Eigen::Vector3d> directions_;
  bool coasting_ = false;
  Eigen::Vector3d coast_ = Eigen::Vector3d::Zero(), coast_rate_ = Eigen::Vector3d::Zero();
};

}  // namespace gazelab
