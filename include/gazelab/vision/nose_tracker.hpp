#pragma once
// The PTZ paper's face and nose pipeline (sec. II A-B, Figs. 1-3): Viola-Jones heads (frontal and profile cascades,
// the most confident kept) searched in a window around the last head (Fig. 1); the nose region, the central part
// of the head box; colour segmentation in L*a*b* (Fig. 2: the a channel equalised and ANDed with the image, a
// morphological gradient on b); k-means with K = 4 over the region's pixels, the nose the largest contour of the
// nose cluster, its tip the contour's centroid from image moments (Fig. 3). One tracker per camera.

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/objdetect.hpp>
#include <string>
#include <utility>
#include <vector>

#include "gazelab/vision/blazeface.hpp"
#include "gazelab/vision/tracker.hpp"

namespace gazelab {

struct NoseTrackerOptions {
  // Debian opencv-data's cascades: haarcascade_frontalface_default.xml and haarcascade_profileface.xml in here.
  std::string cascade_dir = "/usr/share/opencv4/haarcascades";
  // The paper's detection parameters (values not given): the scale step between searches, the hit number (a head
  // needs at least this many overlapping hits) and the smallest head searched (px; the cascades' own window is
  // 24 x 24 frontal, 20 x 20 profile).
  double scale_factor = 1.1;
  int min_neighbors = 3;
  int min_size = 24;
  // The profile cascade (on the image and on its mirror image: the cascade knows one side only): always (the
  // paper), only where the frontal cascade finds no head (a departure: on a frontal head the frontal hit wins
  // anyway, and the two profile passes cost over twice the frontal one), or off. The most confident head is the
  // one with the highest last-stage sum (detectMultiScale's level weight), whichever cascade found it.
  enum class Profile { always, frontal_miss, off };
  Profile profile = Profile::always;
  // The dynamic search window (Fig. 1): the last head box surrounded by blocks of its size (3w x 3h), clipped to
  // the image. The full image at start-up and after a miss (but see reacquire_frames) and when the head is close (the
  // window would cover more than close_share of the image); a head in a corner keeps its window, clipped to the
  // image (the paper: "to cover regions inside the image that could contain the head").
  bool search_window = true;
  double close_share = 0.5;
  // A departure: inside a window, heads are searched only between the last head's size / scale_band and its size
  // * scale_band (a head does not halve or double in a frame; the smallest scales are the costliest). 0: every
  // size from min_size up, as on the full image.
  double scale_band = 0.0;
  // A departure: a run of misses (a head turned past what the cascades know, for a while) searches the whole image
  // only on every (reacquire_frames + 1)-th frame of it, and the last head's window on the frames between: a miss
  // costs a window's search instead of the whole image's (the profile cascade on it and on its mirror). 0: the
  // paper, the whole image on every frame after a miss.
  int reacquire_frames = 0;
  // The head detector in a search window. haar: the paper's cascades. blazeface (a departure): MediaPipe's BlazeFace
  // on a square crop around the last head (blazeface_crop times the head box's larger side), the head box and the
  // nose keypoint from its answer when it scores at least blazeface_score, a close head or one in a corner too (the
  // crop is its own, black where it leaves the image); the cascades still search the whole image (start-up,
  // reacquiring; every frame without search_window) and the window where BlazeFace finds no face (a head turned past
  // what it knows).
  enum class Detector { haar, blazeface };
  Detector detector = Detector::haar;
  std::string blazeface_model;  // the 128 x 128 ONNX file (the component: models/blazeface/ in the data folder)
  double blazeface_score = 0.5;
  double blazeface_crop = 2.0;
  // Where the nose region is centred on a BlazeFace head: keypoint (its nose keypoint) or box (the head box's centre,
  // as on a cascade's head). Without a nose stage (nose_stage false) the tip is then that point.
  bool region_on_keypoint = true;
  // The nose region: this share of the head box's width and height, centred (the paper prints "...3%": 33%). Read
  // per side, as the paper says the region "is determined according with the head's width and height": 11% of the
  // box's area. Read as a share of the area it would be 57% a side (the square root of 0.33), near best's 55%.
  double nose_region = 0.33;
  // The morphological gradient on b: kernel size (odd) and shape.
  int gradient_kernel = 3;
  enum class Kernel { ellipse, rect, cross };
  Kernel gradient_shape = Kernel::ellipse;
  // k-means: K clusters, random initial centres, iterated until no centre moves more than kmeans_epsilon (in
  // feature units) or kmeans_max_iterations (a guard; convergence comes first on these images); kmeans_attempts
  // restarts keep the most compact clustering (the paper: one).
  int clusters = 4;
  int kmeans_attempts = 1;
  int kmeans_max_iterations = 100;
  double kmeans_epsilon = 1e-3;
  // What k-means clusters (the paper says "the pre-processed image" and nothing more):
  // processed: per pixel the two images the pre-processing makes, the ANDed image (B, G, R) and the gradient of b.
  // chroma (a departure): per pixel raw a* and b*, and L* times lightness_weight: equalising and bitwise ANDing
  // scramble the nose's colour step from the skin, and the nose's own shading (lit top, shaded bottom) splits it
  // across clusters unless lightness weighs little.
  // Either way the nose cluster is the one whose pixels have the highest mean a*: the nose is redder than the skin
  // (the paper does not say which cluster it takes).
  enum class Feature { processed, chroma };
  Feature feature = Feature::processed;
  double lightness_weight = 0.0;
  // Off: no nose stage, the tip is the head box's centre (the twin that shows what the nose stage adds).
  bool nose_stage = true;

  // paper: the stages as written, with OpenCV's defaults where it gives no value. best: the departures above that
  // make it accurate and fast on the rendered person: chroma features, k-means with 3 attempts, a nose region of
  // 55% (the central third of the head box cuts the nose's lower half off), finer scales (1.05) and a hit number of 2
  // (1.1 and 3 miss small heads and heads turned 12-20 degrees), the profile cascade only on a frontal miss, a scale
  // band of 1.3 in the window (which pays for the finer scales), the whole image only on every third frame of a run
  // of misses (reacquire_frames 2: a profile head costs a window's search, not the whole image's, on the others), and
  // BlazeFace in the window (a crop 3 times the head, score 0.3: a frame's head in a few milliseconds, and heads
  // turned towards profile that the cascades lose), the nose region centred on its nose keypoint.
  static NoseTrackerOptions preset(const std::string& name);
};

class NoseTracker : public Tracker {
 public:
  // Loads the cascades; throws std::runtime_error naming the file when one is missing or does not load.
  NoseTracker(NoseTrackerOptions options, std::uint64_t seed);
  std::string name() const override { return "nose"; }
  // The nose tip in frame.image pixels; size_px the head box's height; confidence 1 for a segmented nose, 0.5 for
  // the head box's centre (no nose contour, or the nose stage off); invalid without a head.
  Target track(const Frame& frame) override;
  // face_found (0/1), face_cascade (1 frontal, 2 profile, 3 BlazeFace, 0 none), face_x, face_y, face_w, face_h (px),
  // window_share (the searched area over the image's), nose_found (0/1).
  std::vector<std::string> diagnostic_names() const override;
  std::vector<double> diagnostics() const override;

  // The last frame's stages, for the report: search_window (Fig. 1: the frame, the last head box and its blocks,
  // the window, the new head box), head, nose_region, lab_a_equalised, and_image, gradient_b (Fig. 2), kmeans,
  // nose_contour, nose_tip (Fig. 3). BGR or grey 8-bit; images of stages the frame did not reach are empty. Drawn
  // from the last frame's pixels, which the tracker shares with the caller's frame rather than copies.
  std::vector<std::pair<std::string, cv::Mat>> stages() const;
  // The stages the last frame reached.
  std::vector<std::pair<std::string, cv::Mat>> maps() const override;
  // nose/: the stages of the last frame (search window, segmentation, k-means and tip: the report's Figs. 1-3).
  void write_report_pictures(const Frame& frame, const std::filesystem::path& run_folder) const override;

  // The last frame's results.
  bool face_found() const { return face_found_; }
  int face_cascade() const { return cascade_; }
  const cv::Rect& face_box() const { return face_; }
  const cv::Rect& search_area() const { return window_; }
  bool nose_found() const { return nose_found_; }
  const NoseTrackerOptions& options() const { return options_; }

 private:
  struct Detection {
    cv::Rect box;
    double weight = 0.0;
    int cascade = 0;
    bool keypoint = false;  // BlazeFace's nose keypoint below
    Eigen::Vector2d nose = Eigen::Vector2d::Zero();
  };
  bool detect_blazeface(const cv::Mat& image, Detection& best);
  // In a run of misses, a frame on which the whole image is searched (every (reacquire_frames + 1)-th).
  bool reacquiring() const;
  cv::Rect choose_window(const cv::Size& image) const;
  bool detect(const cv::Mat& image, const cv::Rect& window, Detection& best);
  void detect_with(cv::CascadeClassifier& cascade, const cv::Mat& grey, bool mirrored, int id, const cv::Point& origin,
                   const cv::Size& min_size, const cv::Size& max_size, Detection& best);
  bool find_nose(const cv::Mat& image, const Eigen::Vector2d& centre, Eigen::Vector2d& tip);

  NoseTrackerOptions options_;
  cv::CascadeClassifier frontal_, profile_;
  std::unique_ptr<BlazeFace> blazeface_;  // detector blazeface only
  cv::RNG rng_;
  cv::Mat structuring_;
  // The last head box found, for the next window (empty until one is found), and the misses since.
  cv::Rect previous_;
  int misses_ = 0;
  // The last frame, for diagnostics and stages.
  cv::Mat frame_;
  cv::Rect window_, face_, region_, last_previous_;
  bool face_found_ = false, nose_found_ = false;
  int cascade_ = 0;
  cv::Mat a_eq_, and_image_, gradient_, labels_;
  std::vector<cv::Point> contour_;
  Eigen::Vector2d tip_ = Eigen::Vector2d::Zero();
};

}  // namespace gazelab
