#include "gazelab/scenario/components.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <tuple>

#include "backends.hpp"
#include "gazelab/control/centring_controller.hpp"
#include "gazelab/control/delay_stability.hpp"
#include "gazelab/control/partitioned_controller.hpp"
#include "gazelab/control/ptz_controller.hpp"
#include "gazelab/control/script_controller.hpp"
#include "gazelab/control/sensorimotor_controller.hpp"
#include "gazelab/core/units.hpp"
#include "gazelab/scenario/scenario.hpp"
#include "gazelab/sim/kinematics.hpp"
#include "gazelab/sim/sim_actuators.hpp"
#include "gazelab/vision/colour_tracker.hpp"
#include "gazelab/vision/democratic_tracker.hpp"
#include "gazelab/vision/nose_tracker.hpp"
#include "gazelab/vision/opencv_tracker.hpp"
#include "gazelab/vision/truth_tracker.hpp"
#include "registry.hpp"

namespace gazelab {
namespace detail {
namespace {

// A file a key names, looked up like the scenario's other paths (resolve_data_path) and refused at the key, with
// `missing` before its path, where there is none; empty for an empty value.
std::filesystem::path data_file(const ReadContext& c, const YAML::Node& n, const std::string& k, const char* what,
                                const char* missing) {
  std::filesystem::path file = c.r.scalar<std::string>(n, k, what);
  if (file.empty()) return file;
  file = resolve_data_path(file, c.r.file());
  if (!detail::is_file(file)) c.r.fail(n, k, missing + file.string());
  return file;
}

// The democratic tracker's options as a scenario names them: presets by target, cameras, cues switched off.
struct DemocraticChoice {
  DemocraticOptions d;
  std::string target = "ball";  // ball | face: blur sizes and the colour prior
  bool both_eyes = false;       // a tracker per camera (the second shares the dominant one's models)
  std::vector<std::string> disabled_cues;
};

// A filter's or kernel's size as a key: an odd whole number of pixels up to most, refused at the key otherwise.
// get: a generic lambda giving the option's int in a Choice (const in the writer).
template <class Choice, class Get>
auto odd_size_reader(Get get, double most) {
  return [get, most](const ReadContext& c, const YAML::Node& n, const std::string& k, Choice& o) {
    const double v = c.r.checked(n, k, 1.0, most);
    if (!(v == std::floor(v)) || static_cast<int>(v) % 2 == 0)
      c.r.fail(n, k, "must be an odd whole number of pixels, got " + n.Scalar());
    get(o) = static_cast<int>(v);
  };
}
template <class Choice, class Get>
auto odd_size_writer(Get get) {
  return [get](YAML::Emitter& out, const Choice& o) { out << get(o); };
}
// A DI Gaussian filter's size.
auto odd_blur_reader(int DemocraticOptions::*size) {
  return odd_size_reader<DemocraticChoice>(
      [size](auto& o) -> auto& { return o.d.*size; }, 63.0);
}
auto odd_blur_writer(int DemocraticOptions::*size) {
  return odd_size_writer<DemocraticChoice>([size](auto& o) -> auto& { return o.d.*size; });
}

// The `preset: paper | best` key of a component whose options start from a preset: the name read and checked, the
// options reset to it (apply), so the keys after it adjust them; written back as the name.
template <class Choice, class Apply>
auto preset_reader(Apply apply) {
  return [apply](const ReadContext& c, const YAML::Node& n, const std::string& k, Choice& o) {
    o.preset_name = c.r.scalar<std::string>(n, k, "paper or best");
    if (o.preset_name != "paper" && o.preset_name != "best")
      c.r.fail(n, k, "expected paper or best, got '" + o.preset_name + "'");
    apply(o);
  };
}
template <class Choice>
auto preset_writer() {
  return [](YAML::Emitter& out, const Choice& o) { out << o.preset_name; };
}

// The colour tracker's options and on which cameras it runs (a second camera's takes the dominant one's object model
// once that one tracks).
struct ColourChoice {
  ColourTrackerOptions c = preset("paper");
  bool both_eyes = false;
  std::string preset_name = "paper";

  // paper: the start condition as the paper states it (the histograms differ enough), our thresholds where it gives
  // none. best: two start rules the paper lacks, each an option.
  static ColourTrackerOptions preset(const std::string& name) {
    ColourTrackerOptions c;
    c.min_still_frames = 0;
    c.min_contrast = 0.0;
    if (name == "best") {
      c.min_still_frames = 10;  // the background has seen what the object uncovers before tracking starts
      c.min_contrast = 3.0;     // the object's colours 3 times more frequent among moving pixels than in the background
    }
    return c;
  }
};

// The nose tracker's options and the preset they started from (keys after `preset` adjust it).
struct NoseChoice {
  NoseTrackerOptions o = NoseTrackerOptions::preset("paper");
  std::string preset_name = "paper";
};

Schema<NoseChoice> nose_schema() {
  using NO = NoseTrackerOptions;
  return Schema<NoseChoice>()
      .custom("preset", preset_reader<NoseChoice>([](NoseChoice& o) { o.o = NO::preset(o.preset_name); }),
              preset_writer<NoseChoice>())
      .type("paper | best")
      .doc("",
           "the starting values: the stages as the paper prints them, or best's departures; the keys after it adjust "
           "them")
      .text("cascade_dir", [](auto& o) -> std::string& { return o.o.cascade_dir; })
      .doc("",
           "folder holding haarcascade_frontalface_default.xml and haarcascade_profileface.xml (Debian opencv-data's)")
      .number(
          "scale_factor", [](auto& o) -> double& { return o.o.scale_factor; }, 1.0, 4.0, true)
      .doc("", "Viola-Jones scale step between detection passes (detectMultiScale's scaleFactor; the paper gives none)")
      .number(
          "min_neighbors", [](auto& o) -> int& { return o.o.min_neighbors; }, 0.0, 100.0)
      .doc("", "hit number: overlapping detections a head needs to count (detectMultiScale's minNeighbors)")
      .number(
          "min_size", [](auto& o) -> int& { return o.o.min_size; }, 1.0, 4096.0)
      .doc("px", "smallest head searched, square (the cascades' own windows are 24 frontal, 20 profile)")
      .choice(
          "profile", [](auto& o) -> NO::Profile& { return o.o.profile; },
          std::vector<std::pair<std::string, NO::Profile>>{
              {"always", NO::Profile::always}, {"frontal_miss", NO::Profile::frontal_miss}, {"off", NO::Profile::off}})
      .doc("",
           "when the profile cascade runs (on the image and its mirror): always (the paper), where the frontal one "
           "misses, never")
      .flag("search_window", [](auto& o) -> bool& { return o.o.search_window; })
      .doc("",
           "search the last head's box and the blocks of its size around it (3w x 3h, Fig. 1); false: the whole image")
      .number(
          "close_share", [](auto& o) -> double& { return o.o.close_share; }, 0.0, 9.0)
      .doc("",
           "a search window covering more than this share of the image (a close head) searches the whole image instead")
      .number(
          "scale_band", [](auto& o) -> double& { return o.o.scale_band; }, 0.0, 100.0)
      .doc("",
           "in a window, heads are searched between the last head's size / this and size * this; 0: every size from "
           "min_size")
      .number(
          "reacquire_frames", [](auto& o) -> int& { return o.o.reacquire_frames; }, 0.0, 1000.0)
      .doc("",
           "in a run of misses the whole image is searched on every (this + 1)-th frame, the last head's window "
           "between; 0: after a miss, the whole image (the paper)")
      .choice(
          "detector", [](auto& o) -> NO::Detector& { return o.o.detector; },
          std::vector<std::pair<std::string, NO::Detector>>{{"haar", NO::Detector::haar},
                                                            {"blazeface", NO::Detector::blazeface}})
      .doc("",
           "the head detector in a search window: haar (the paper's cascades) or blazeface (MediaPipe's BlazeFace on a "
           "square crop around the last head; the cascades still search the whole image and where it finds no face)")
      .text("blazeface_model", [](auto& o) -> std::string& { return o.o.blazeface_model; })
      .doc("",
           "BlazeFace's 128x128 ONNX model (scripts/setup.sh fetches it); empty: models/blazeface/ in the data folder")
      .number(
          "blazeface_score", [](auto& o) -> double& { return o.o.blazeface_score; }, 0.0, 1.0)
      .doc("", "the least BlazeFace score taken as a head")
      .number(
          "blazeface_crop", [](auto& o) -> double& { return o.o.blazeface_crop; }, 1.0, 10.0)
      .doc("", "BlazeFace's square crop: this many times the last head box's larger side, centred on it")
      .flag("region_on_keypoint", [](auto& o) -> bool& { return o.o.region_on_keypoint; })
      .doc("",
           "on a BlazeFace head, the nose region is centred on its nose keypoint (false: on the head box's centre); "
           "without a nose stage the tip is that point")
      .number(
          "nose_region", [](auto& o) -> double& { return o.o.nose_region; }, 0.0, 1.0, true)
      .doc("", "share of the head box's width and height, centred, searched for the nose (the paper's 33%)")
      .custom("gradient_kernel",
              odd_size_reader<NoseChoice>(
                  [](auto& o) -> auto& { return o.o.gradient_kernel; }, 31.0),
              odd_size_writer<NoseChoice>([](auto& o) -> auto& { return o.o.gradient_kernel; }))
      .type("odd whole number in [1, 31]")
      .doc("px", "size of the morphological gradient's kernel on the L*a*b* b channel (Fig. 2)")
      .choice(
          "gradient_shape", [](auto& o) -> NO::Kernel& { return o.o.gradient_shape; },
          std::vector<std::pair<std::string, NO::Kernel>>{
              {"ellipse", NO::Kernel::ellipse}, {"rect", NO::Kernel::rect}, {"cross", NO::Kernel::cross}})
      .doc("", "shape of the morphological gradient's kernel")
      .number(
          "clusters", [](auto& o) -> int& { return o.o.clusters; }, 2.0, 64.0)
      .doc("",
           "k-means K over the nose region's pixels (the paper's 4); the nose cluster is the one of highest mean a*")
      .number(
          "kmeans_attempts", [](auto& o) -> int& { return o.o.kmeans_attempts; }, 1.0, 100.0)
      .doc("", "k-means restarts from random centres, the most compact clustering kept (the paper: one)")
      .number(
          "kmeans_max_iterations", [](auto& o) -> int& { return o.o.kmeans_max_iterations; }, 1.0, 1e6)
      .doc("", "k-means iteration cap (a guard: it stops on kmeans_epsilon first on these images)")
      .number(
          "kmeans_epsilon", [](auto& o) -> double& { return o.o.kmeans_epsilon; }, 0.0, 255.0)
      .doc("", "k-means stops once no centre moves more than this (in feature units)")
      .choice(
          "feature", [](auto& o) -> NO::Feature& { return o.o.feature; },
          std::vector<std::pair<std::string, NO::Feature>>{{"processed", NO::Feature::processed},
                                                           {"chroma", NO::Feature::chroma}})
      .doc("",
           "what k-means clusters: processed (the ANDed BGR image and b's gradient) or chroma (raw a*, b* and weighted "
           "L*)")
      .number(
          "lightness_weight", [](auto& o) -> double& { return o.o.lightness_weight; }, 0.0, 100.0)
      .doc("",
           "chroma features only: the weight of L* beside a* and b* (0: none, so the nose's own shading does not split "
           "it)")
      .flag("nose_stage", [](auto& o) -> bool& { return o.o.nose_stage; })
      .doc("", "false: no nose stage, the tip is the head box's centre (the twin that shows what the nose stage adds)");
}

struct NoOptions {};

TrackerRegistry build_trackers() {
  TrackerRegistry r("tracker");
  r.add<TruthTrackerOptions>(
      "truth", "the simulator's ground truth, optionally noisy and delayed", {},
      Schema<TruthTrackerOptions>()
          .number(
              "noise_px", [](auto& o) -> double& { return o.noise_px; }, 0.0)
          .doc("px", "standard deviation of the Gaussian noise added to each pixel coordinate")
          .number(
              "delay", [](auto& o) -> double& { return o.delay; }, 0.0, 5.0)
          .doc("s", "processing delay: each frame is answered with the truth of the newest frame at least this old")
          .flag("every_camera", [](auto& o) -> bool& { return o.every_camera; })
          .doc("", "one tracker per camera (for a stereo controller), not only the dominant camera's")
          .flag("beyond_image", [](auto& o) -> bool& { return o.beyond_image; })
          .doc("",
               "report where the target projects even outside the image (in front of the camera): a sensor without an "
               "edge"),
      [](const TruthTrackerOptions& o, const TrackerContext& ctx) {
        return std::make_unique<TruthTracker>(o, ctx.seed + ctx.camera);
      });
  using DO = DemocraticOptions;
  r.add<DemocraticChoice>(
      "democratic", "Democratic Integration: motion, colour, shape and prediction cues", {},
      Schema<DemocraticChoice>()
          .custom(
              "target",
              [](const ReadContext& c, const YAML::Node& n, const std::string& k, DemocraticChoice& o) {
                o.target = c.r.scalar<std::string>(n, k, "ball or face");
                if (o.target != "ball" && o.target != "face")
                  c.r.fail(n, k, "unknown target '" + o.target + "' (ball, face)");
                // The paper's settings for each experiment: blur 5x5/3x3 for the ball, 7x7/5x5 for faces; the
                // colour cue starts at a yellow green or at skin colour, each a ColorChecker patch (see ColorPrior).
                if (o.target == "face") {
                  o.d.motion_blur = 7;
                  o.d.color_blur = 5;
                  o.d.color.rgb = {194, 150, 130};  // ColorChecker no. 2, light skin
                }
              },
              [](YAML::Emitter& out, const DemocraticChoice& o) { out << o.target; })
          .type("ball | face")
          .doc("",
               "the paper's settings per experiment: blur sizes 5x5/3x3 or 7x7/5x5 and the colour prior (ball: the "
               "ColorChecker's yellow green, 157, 188, 64; face: its light skin, 194, 150, 130)")
          .custom(
              "color",
              [](const ReadContext& c, const YAML::Node& n, const std::string& k, DemocraticChoice& o) {
                if (!n.IsSequence() || n.size() != 3) c.r.fail(n, k, "expected [r, g, b] in 0..255");
                for (int i = 0; i < 3; ++i) o.d.color.rgb[i] = c.r.checked(n[i], k, 0.0, 255.0);
              },
              [](YAML::Emitter& out, const DemocraticChoice& o) {
                out << YAML::Flow << YAML::BeginSeq << o.d.color.rgb[0] << o.d.color.rgb[1] << o.d.color.rgb[2]
                    << YAML::EndSeq;
              })
          .type("[r, g, b], each 0..255")
          .doc("",
               "the colour cue's initial model, which it relaxes back to without a target (target sets a ColorChecker "
               "patch's colour, never the renderer's)")
          .custom("motion_blur", odd_blur_reader(&DO::motion_blur), odd_blur_writer(&DO::motion_blur))
          .type("odd whole number in [1, 63]")
          .doc("px",
               "the Gaussian filter over the motion cue's difference image (the paper: 5x5 for the ball, 7x7 for "
               "faces, which target sets)")
          .number(
              "motion_interval", [](auto& o) -> int& { return o.d.motion_interval; }, 1.0, 30.0)
          .doc("frames",
               "the motion cue differences each frame with the one this many frames before it: 1, consecutive frames "
               "(the paper); more widens the difference a slow target leaves at its edges (a departure)")
          .custom("color_blur", odd_blur_reader(&DO::color_blur), odd_blur_writer(&DO::color_blur))
          .type("odd whole number in [1, 63]")
          .doc("px",
               "eq. 11's Gaussian filter over the colour cue's similarities, sized to the target (the paper: 3x3 for "
               "the ball, 5x5 for faces, which target sets)")
          .number(
              "hue_width", [](auto& o) -> double& { return o.d.color.hue_width; }, 0.01, 3.2)
          .doc("rad",
               "σ_h: the colour model's half-width in hue (UV angle), and the patch-hue spread above which it does not "
               "adapt (the paper gives no value)")
          .number(
              "saturation_width", [](auto& o) -> double& { return o.d.color.saturation_width; }, 1.0, 255.0)
          .doc("UV units", "σ_s: the colour model's half-width in saturation (UV radius; the paper gives no value)")
          .number(
              "brightness_width", [](auto& o) -> double& { return o.d.color.brightness_width; }, 1.0, 255.0)
          .doc("Y units", "σ_Y: the brightness either side of the model's that the colour cue accepts (255: any)")
          .choice(
              "eyes", [](auto& o) -> bool& { return o.both_eyes; },
              std::vector<std::pair<std::string, bool>>{{"dominant", false}, {"both", true}})
          .doc("", "both: a tracker per camera, the second sharing the dominant one's object models (Sec. 4.2)")
          .custom(
              "disable",
              [](const ReadContext& c, const YAML::Node& n, const std::string& k, DemocraticChoice& o) {
                if (!n.IsSequence()) c.r.fail(n, k, "expected a list of cues");
                for (const auto& cue : n) {
                  const auto name = c.r.scalar<std::string>(cue, k, "a cue name");
                  int index = -1;
                  for (int i = 0; i < 4; ++i)
                    if (name == DemocraticTracker::kCueNames[i]) index = i;
                  if (index < 0) c.r.fail(cue, k, "unknown cue '" + name + "' (motion, color, shape, prediction)");
                  o.d.disabled[index] = true;
                  o.disabled_cues.push_back(name);
                }
              },
              [](YAML::Emitter& out, const DemocraticChoice& o) { out << YAML::Flow << o.disabled_cues; })
          .type("list of cue names (motion, color, shape, prediction)")
          .doc("", "cues switched off: their reliability stays 0")
          .number(
              "alpha_reliability", [](auto& o) -> double& { return o.d.alpha_reliability; }, 0.0, 1.0)
          .doc("", "eq. 4's α_rel: how fast each cue's reliability follows its normalised quality (per frame)")
          .number(
              "alpha_cue", [](auto& o) -> double& { return o.d.alpha_cue; }, 0.0, 1.0)
          .doc("",
               "eq. 5's α_cue: how fast the colour and shape cues' object models follow the features at the estimate")
          .number(
              "threshold", [](auto& o) -> double& { return o.d.detection_threshold; }, 0.0, 4.0)
          .doc("", "eq. 2's T: the result map's maximum must exceed it for a target to be detected")
          .number(
              "width", [](auto& o) -> int& { return o.d.width; }, 16.0, 4096.0)
          .doc("px",
               "tracking resolution: frames are resized to this width, the height keeping the camera's aspect ratio")
          .choice(
              "estimate", [](auto& o) -> DO::Estimate& { return o.d.estimate; },
              std::vector<std::pair<std::string, DO::Estimate>>{{"argmax", DO::Estimate::argmax},
                                                                {"centroid", DO::Estimate::centroid}})
          .doc("",
               "eq. 2's estimate: argmax, the result map's maximum (the paper); centroid, the result-weighted centroid "
               "of the region within 10% of it (a departure: the argmax lands on the edge of the cues' plateaus)")
          .choice(
              "shape_start", [](auto& o) -> DO::ShapeStart& { return o.d.shape_start; },
              std::vector<std::pair<std::string, DO::ShapeStart>>{{"blend", DO::ShapeStart::blend},
                                                                  {"whole", DO::ShapeStart::whole}})
          .doc("",
               "how the shape cue's arbitrary first template becomes the target's: blend, by eq. 5 from the first "
               "detection (the paper); whole, replaced by an agreed patch once the target is held and still (a "
               "departure: blending at alpha_cue takes longer than a target stays still)")
          .flag("subpixel", [](auto& o) -> bool& { return o.d.subpixel; })
          .doc("",
               "past the paper: the target reported is the centroid of the colour model's unblurred membership, at "
               "the frame's resolution, in the region connected to eq. 2's estimate (which still drives the cues)")
          .number(
              "refine_radius", [](auto& o) -> double& { return o.d.refine_radius; }, 1.0, 1000.0)
          .doc("px", "subpixel: how far from eq. 2's estimate (tracking pixels) the colour region is looked for")
          .number(
              "refine_growth", [](auto& o) -> double& { return o.d.refine_growth; }, 1.0, 100.0)
          .doc("",
               "subpixel: a region grown past this many times its last accepted area has merged with something of "
               "the target's colour; for up to 30 frames the last offset from eq. 2's estimate stands in")
          .flag("world_prediction", [](auto& o) -> bool& { return o.d.world_prediction; })
          .doc("",
               "past the paper: the prediction cue extrapolates the last two estimates as directions through the "
               "camera's pose at their frames (from the joints) and projects them through this frame's, not in the "
               "image (eq. 14, which takes the eyes' own motion for the target's); frames without a pose use eq. 14")
          .custom(
              "occlusion_hold",
              [](const ReadContext& c, const YAML::Node& n, const std::string& k, DemocraticChoice& o) {
                o.d.occlusion_hold = c.r.scalar<bool>(n, k, "true or false");
                if (o.d.occlusion_hold && !(o.d.subpixel && o.d.world_prediction))
                  c.r.fail(n, k,
                           "needs subpixel: true (which finds the merge) and world_prediction: true (whose "
                           "directions it coasts on)");
              },
              [](YAML::Emitter& out, const DemocraticChoice& o) { out << o.d.occlusion_hold; })
          .type("true or false")
          .doc("",
               "past the paper, with subpixel and world_prediction: while the colour region has merged with "
               "something of the target's colour, the estimate is the target's direction coasting at its rate "
               "before the merge, and the reliabilities and models are not adapted")
          .number(
              "hold_velocity_frames", [](auto& o) -> int& { return o.d.hold_velocity_frames; }, 1.0, 1000.0)
          .doc("frames",
               "occlusion_hold: the coasting rate is the mean over this many frames before the merge (1: held still)"),
      [](const DemocraticChoice& o, const TrackerContext& ctx) {
        DemocraticOptions d = o.d;
        // The tracking image keeps the camera's aspect ratio at the chosen width.
        if (ctx.width > 0 && ctx.height > 0)
          d.height = std::max(1, static_cast<int>(std::lround(1.0 * d.width * ctx.height / ctx.width)));
        return std::make_unique<DemocraticTracker>(d);
      });
  using Sat = ColourTrackerOptions::Saturation;
  r.add<ColourChoice>(
      "colour", "Babybot's colour segmentation: HS histograms on log-polar images, bootstrapped by motion", {},
      Schema<ColourChoice>()
          .custom("preset",
                  preset_reader<ColourChoice>([](ColourChoice& o) { o.c = ColourChoice::preset(o.preset_name); }),
                  preset_writer<ColourChoice>())
          .type("paper | best")
          .doc("",
               "the starting values: the paper's start condition, or best's two start rules the paper lacks "
               "(min_still_frames 10, min_contrast 3); the keys after it adjust them")
          .choice(
              "eyes", [](auto& o) -> bool& { return o.both_eyes; },
              std::vector<std::pair<std::string, bool>>{{"dominant", false}, {"both", true}})
          .doc("", "both: a tracker per camera, the second taking the dominant one's object model once that one tracks")
          .flag("logpolar", [](auto& o) -> bool& { return o.c.logpolar; })
          .doc(
              "",
              "segment the log-polar image (rings x sectors, the paper's 32 x 64); false: the Cartesian image at width")
          .number(
              "width", [](auto& o) -> int& { return o.c.width; }, 8.0, 4096.0)
          .doc("px", "logpolar false: the working image's width (area-averaged, the height keeping the aspect ratio)")
          .number(
              "rings", [](auto& o) -> int& { return o.c.sampler.rings; }, 2.0, 1024.0)
          .doc("", "log-polar rings R (the paper's 32); on a log-polar camera its own layout is used instead")
          .number(
              "sectors", [](auto& o) -> int& { return o.c.sampler.sectors; }, 4.0, 4096.0)
          .doc("", "log-polar sectors N (the paper's 64); on a log-polar camera its own layout is used instead")
          .number(
              "fovea_rings", [](auto& o) -> int& { return o.c.sampler.fovea_rings; }, -1.0, 1000.0)
          .doc("",
               "rings of the linear fovea F; -1: floor(λ/(λ-1)) as robotology's logpolar library (10 for 64 sectors)")
          .number(
              "hue_bins", [](auto& o) -> int& { return o.c.hue_bins; }, 2.0, 360.0)
          .doc("", "hue bins of the HS histograms over 0..360 deg, circular (the paper's 14)")
          .number(
              "sat_bins", [](auto& o) -> int& { return o.c.sat_bins; }, 2.0, 100.0)
          .doc("", "saturation bins of the HS histograms over 0..1 (the paper's 10)")
          .choice(
              "saturation", [](auto& o) -> Sat& { return o.c.saturation; },
              std::vector<std::pair<std::string, Sat>>{{"hsi", Sat::hsi}, {"printed", Sat::printed}})
          .doc("",
               "hsi: S = 1 - 3 min/(R+G+B) in 0..1; printed: eq. 4 as printed, which spans only 2/3..1 (kept to show "
               "the trap)")
          .number(
              "min_saturation", [](auto& o) -> double& { return o.c.min_saturation; }, 0.0, 1.0)
          .doc("",
               "pixels below this HSI saturation (undefined hue) enter no histogram and are never segmented; 0: none "
               "dropped")
          .number(
              "min_intensity", [](auto& o) -> double& { return o.c.min_intensity; }, 0.0, 255.0)
          .doc("grey levels",
               "pixels darker than this mean (R+G+B)/3 enter no histogram and are never segmented; 0: none dropped")
          .number(
              "motion_threshold", [](auto& o) -> double& { return o.c.motion_threshold; }, 0.0, 255.0)
          .doc("grey levels",
               "a pixel moves when its grey level changes by more than this between consecutive working images")
          .number(
              "region_fraction", [](auto& o) -> double& { return o.c.region_fraction; }, 0.0, 1.0)
          .doc("",
               "the object region grows from the histogram's peak bin over neighbours holding at least this share of "
               "the peak")
          .number(
              "background_rate", [](auto& o) -> double& { return o.c.background_rate; }, 0.0, 1.0)
          .doc("",
               "per frame, the background histogram moves this share towards the still pixels' (head still, nothing "
               "tracked)")
          .number(
              "start_distance", [](auto& o) -> double& { return o.c.start_distance; }, 0.0, 1.0)
          .doc("", "tracking starts once the Bhattacharyya distance between object model and background reaches this")
          .number(
              "min_still_frames", [](auto& o) -> int& { return o.c.min_still_frames; }, 0.0, 1e6)
          .doc("",
               "tracking starts only once the head has also been still this many frames (the background sees what the "
               "object uncovers)")
          .number(
              "min_moving_pixels", [](auto& o) -> int& { return o.c.min_moving_pixels; }, 0.0, 1e7)
          .doc("",
               "tracking starts only once this many moving pixels with a defined hue have also entered the object "
               "histogram")
          .number(
              "min_contrast", [](auto& o) -> double& { return o.c.min_contrast; }, 0.0, 1e6)
          .doc("",
               "tracking starts only once the object's colours are also this many times more frequent among moving "
               "pixels than in the background; 0: off")
          .number(
              "backproject_threshold", [](auto& o) -> double& { return o.c.backproject_threshold; }, 0.0, 1.0)
          .doc("", "pixels whose back-projection (bin count over the model's peak) exceeds this are segmented")
          .number(
              "min_pixels", [](auto& o) -> int& { return o.c.min_pixels; }, 1.0, 1e7)
          .doc("", "fewer segmented working pixels than this: no target this frame")
          .number(
              "lost_frames", [](auto& o) -> int& { return o.c.lost_frames; }, 0.0, 1e6)
          .doc("", "this many frames in a row without a target: forget the object and bootstrap again; 0: never")
          .number(
              "uninteresting_frames", [](auto& o) -> int& { return o.c.uninteresting_frames; }, 0.0, 1e6)
          .doc("",
               "a model forgotten after lost_frames misses is \"temporarily labeled as uninteresting\" (the paper) for "
               "this many frames: the next bootstrap leaves out the moving pixels of its colours in this frame or the "
               "last, and their edges; 0: off"),
      [](const ColourChoice& o, const TrackerContext& ctx) -> std::unique_ptr<Tracker> {
        ColourTrackerOptions c = o.c;
        // On a log-polar camera the tracker sees what its sensor gives: the camera's rings and sectors.
        if (ctx.spec && ctx.spec->projection == "logpolar" && c.logpolar) c.sampler = layout_of(*ctx.spec, c.sampler);
        return std::make_unique<ColourTracker>(c);
      });
  r.at("colour").traits.every_camera = [](const std::any& o) {
    return std::any_cast<const ColourChoice&>(o).both_eyes;
  };
  r.at("truth").traits.needs_truth = true;
  r.at("truth").traits.every_camera = [](const std::any& o) {
    return std::any_cast<const TruthTrackerOptions&>(o).every_camera;
  };
  r.at("democratic").traits.every_camera = [](const std::any& o) {
    return std::any_cast<const DemocraticChoice&>(o).both_eyes;
  };
  r.at("democratic").traits.working_width = [](const std::any& o, int) {
    return std::any_cast<const DemocraticChoice&>(o).d.width;
  };
  r.add<NoseChoice>("nose",
                    "the PTZ paper's face and nose pipeline: Viola-Jones heads in a search window, L*a*b* "
                    "segmentation and k-means in the head's centre, the nose tip",
                    {}, nose_schema(), [](const NoseChoice& o, const TrackerContext& ctx) -> std::unique_ptr<Tracker> {
                      NoseTrackerOptions options = o.o;
                      if (options.blazeface_model.empty()) options.blazeface_model = blazeface_model_path().string();
                      return std::make_unique<NoseTracker>(options, ctx.seed + ctx.camera);
                    });
  // One per camera: the stereo rig triangulates the nose from both images.
  r.at("nose").traits.every_camera = [](const std::any&) { return true; };
  for (const char* kind : {"csrt", "kcf", "mil"})
    r.add<NoOptions>(kind, std::string("OpenCV's ") + kind + " tracker, started on the first ground-truth box", {},
                     Schema<NoOptions>(),
                     [kind](const NoOptions&, const TrackerContext&) -> std::unique_ptr<Tracker> {
                       return std::make_unique<OpenCvTracker>(kind);
                     })
        .traits.needs_truth = true;
  return r;
}

Schema<ScriptStep> step_schema() {
  return Schema<ScriptStep>()
      .joint("joint", [](auto& s) -> JointName& { return s.joint; })
      .doc("", "the joint that steps")
      .number(
          "t", [](auto& s) -> double& { return s.t; }, 0.0)
      .doc("s", "when the joint is commanded to the new angle")
      .degrees("deg", [](auto& s) -> double& { return s.angle; })
      .doc("", "the absolute angle it holds from t on (sines add to it)");
}

Schema<ScriptSine> sine_schema() {
  return Schema<ScriptSine>()
      .joint("joint", [](auto& s) -> JointName& { return s.joint; })
      .doc("", "the joint that oscillates")
      .degrees("amplitude_deg", [](auto& s) -> double& { return s.amplitude; })
      .doc("", "amplitude of the sine added to the joint's stepped (or initial) angle")
      .number(
          "freq_hz", [](auto& s) -> double& { return s.frequency; }, 0.0, 50.0, true)
      .doc("Hz", "frequency of the sine")
      .number(
          "start", [](auto& s) -> double& { return s.start; }, 0.0)
      .doc("s", "when the sine begins, at phase 0")
      .custom(
          "stop",
          [](const ReadContext& c, const YAML::Node& n, const std::string& k, ScriptSine& s) {
            s.stop = c.r.checked(n, k, s.start);  // read after start: a sine stops no earlier than it starts
          },
          [](YAML::Emitter& out, const ScriptSine& s) { out << s.stop; })
      .type("number >= start")
      .doc("s", "when the sine ends (no earlier than start)");
}

// The PTZ controller's options and the preset they started from.
struct PtzChoice {
  PtzOptions o = preset("paper");
  std::string preset_name = "paper";

  // paper: eqs. 3-7 as written: the P law's output is the identified plant's input (on a camera that takes
  // positions, a move by Kc of the error), the point from eqs. 3-6 on images rectified for the cameras' vergence,
  // nothing when either camera loses the target. best: its named departures.
  static PtzOptions preset(const std::string& name) {
    PtzOptions o;
    if (name == "best") {
      o.law = PtzOptions::Law::absolute;                     // aim at the target itself: stable at any dead time
      o.triangulation = PtzOptions::Triangulation::general;  // both rays as they are, no rectified reprojection
      o.monocular_fallback = true;                           // one camera that still sees it keeps aiming
      o.predict_s = -1.0;                                    // extrapolate the target over the loop's dead time
      o.zoom_from_position = true;                           // the zoom's correction from where it is: no windup
    }
    return o;
  }
};

Schema<PtzChoice> ptz_schema() {
  using L = PtzOptions::Law;
  using T = PtzOptions::Triangulation;
  auto range = [](const char* key, std::array<double, 2> PtzOptions::*member, double lo, double hi, const char* unit,
                  const char* meaning) {
    return std::tuple{std::string(key), member, lo, hi, std::string(unit), std::string(meaning)};
  };
  Schema<PtzChoice> s;
  s.custom("preset", preset_reader<PtzChoice>([](PtzChoice& o) { o.o = PtzChoice::preset(o.preset_name); }),
           preset_writer<PtzChoice>())
      .type("paper | best")
      .doc("",
           "the starting values: eqs. 3-7 as written, or best's departures (absolute law, general triangulation, "
           "fallback, prediction)")
      .number(
          "kc", [](auto& c) -> double& { return c.o.kc; }, -100.0, 100.0)
      .doc("", "eq. 7's proportional gain Kc (`gazelab check` prints the interval it is stable in)")
      .choice(
          "law", [](auto& c) -> L& { return c.o.law; },
          std::vector<std::pair<std::string, L>>{{"auto", L::automatic},
                                                 {"plant_input", L::plant_input},
                                                 {"increment", L::increment},
                                                 {"absolute", L::absolute}})
      .doc("",
           "the law's output: plant_input Kc e (the paper), increment q + Kc e, absolute (q + e) / G(0); auto: "
           "plant_input or increment")
      .number(
          "dc_gain", [](auto& c) -> double& { return c.o.dc_gain; }, 0.0, 1e3)
      .doc("",
           "G(0) the absolute law divides by; 0: the head's actuator model's (k / a0 of an identified plant, else 1)")
      .choice(
          "triangulation", [](auto& c) -> T& { return c.o.triangulation; },
          std::vector<std::pair<std::string, T>>{
              {"parallel", T::parallel}, {"rectified", T::rectified}, {"general", T::general}})
      .doc("",
           "the 3-D point: eqs. 3-6 on raw pixels (parallel) or on images rectified for the cameras' rotations, or the "
           "rays' midpoint")
      .flag("monocular_fallback", [](auto& c) -> bool& { return c.o.monocular_fallback; })
      .doc("", "a camera that alone still sees the target keeps aiming by its own pixel")
      .number(
          "predict_s", [](auto& c) -> double& { return c.o.predict_s; }, -1.0, 5.0)
      .doc("s",
           "extrapolate the target's direction by its rate over this horizon; 0: off; below 0: the loop's own latency")
      .number(
          "speed_deg_s", [](auto& c) -> double& { return c.o.speed_deg_s; }, 0.0, 1000.0)
      .doc(
          "deg/s",
          "above 0: the cameras move at this speed (position-and-speed commands, a VISCA camera's); 0: plain positions")
      .flag("zoom_hold", [](auto& c) -> bool& { return c.o.zoom_hold; })
      .doc("", "each camera's zoom keeps the face at face_fraction of the image height")
      .number(
          "face_fraction", [](auto& c) -> double& { return c.o.face_fraction; }, 0.01, 1.0)
      .doc("", "the face's height the zoom hold aims at, as a share of the image height")
      .number(
          "zoom_gain", [](auto& c) -> double& { return c.o.zoom_gain; }, 0.0, 1.0)
      .doc("", "share of the face's log size error the zoom closes per frame (an integral law: 0.3 and above ring)")
      .number(
          "zoom_dead_band", [](auto& c) -> double& { return c.o.zoom_dead_band; }, 0.0, 10.0)
      .doc("", "relative face-size errors below this leave the zoom alone")
      .number(
          "hold_s", [](auto& c) -> double& { return c.o.hold_s; }, 0.0, 3600.0)
      .doc("s",
           "through a run of tracker misses each camera's last pan and tilt command is sent again until it is this old "
           "(the paper's hold); after it, or at 0, nothing is sent and the safety layer stops the drive once "
           "commands are stale (the rig's stale_after_ms)")
      .flag("zoom_from_position", [](auto& c) -> bool& { return c.o.zoom_from_position; })
      .doc("",
           "each frame's zoom correction starts from the zoom the camera reports (false: from the zoom last commanded, "
           "an integral law that winds up while the zoom drive slews)");
  for (const auto& [key, member, lo, hi, unit, meaning] :
       {range("pan_range_deg", &PtzOptions::pan_range_deg, -180, 180, "deg",
              "the range the pan reference is held in (the paper's experiment: -40 to 60)"),
        range("tilt_range_deg", &PtzOptions::tilt_range_deg, -180, 180, "deg",
              "the range the tilt reference is held in (the paper's experiment: -10 to 45)"),
        range("zoom_range", &PtzOptions::zoom_range, 0, 1, "",
              "the range the zoom hold's command is held in (normalised: 0 wide, 1 full optical tele)")})
    s.custom(
         key,
         [member = member, lo = lo, hi = hi](const ReadContext& c, const YAML::Node& n, const std::string& k,
                                             PtzChoice& o) {
           if (!n.IsSequence() || n.size() != 2) c.r.fail(n, k, "expected [low, high]");
           for (int i = 0; i < 2; ++i) (o.o.*member)[i] = c.r.checked(n[i], k, lo, hi);
           if ((o.o.*member)[0] >= (o.o.*member)[1]) c.r.fail(n, k, "low must be below high");
         },
         [member = member](YAML::Emitter& out, const PtzChoice& o) {
           out << YAML::Flow << YAML::BeginSeq << (o.o.*member)[0] << (o.o.*member)[1] << YAML::EndSeq;
         })
        .type("[low, high]")
        .doc(unit, meaning);
  return s;
}

// The P gains for which the loop around the identified plant is stable with dead time L: the paper's continuous-time
// interval (corrected) and that of the loop as it runs, the law acting once every T through a hold.
PtzStability ptz_stability(const IdentifiedOptions& o, double L, double T) {
  const DelayPlant plant{o.k, o.a2, o.a1, o.a0, L};
  const ContinuousInterval c = continuous_interval(plant);
  const double steps = L / T;
  const SampledInterval d = std::abs(steps - std::round(steps)) < 1e-9
                                ? sampled_interval(plant, T, static_cast<int>(std::lround(steps)))
                                : sampled_interval_fractional(plant, T);
  return {c.lower, c.upper, d.lower, d.upper};
}

// What the controller must know of the plant under a camera's pan: whether it is the identified one, and its DC gain.
struct PlantFacts {
  bool identified = false;
  IdentifiedOptions options;
  double dc_gain = 1.0;
};
PlantFacts plant_of(const HeadSpec& head, const JointName& joint) {
  PlantFacts f;
  const JointSpec* j = head.joint(joint);
  if (j && j->actuator == "identified") {
    f.identified = true;
    f.options = std::any_cast<const IdentifiedOptions&>(j->actuator_options);
    f.dc_gain = f.options.k / f.options.a0;
  }
  return f;
}

// The law `automatic` stands for on this plant: the paper's P law sets the identified plant's input; a camera
// that takes positions is moved by it.
PtzOptions::Law law_for(PtzOptions::Law law, const PlantFacts& plant) {
  if (law != PtzOptions::Law::automatic) return law;
  return plant.identified ? PtzOptions::Law::plant_input : PtzOptions::Law::increment;
}

// The sensorimotor controller's options and the preset they started from.
struct SensorimotorChoice {
  SensorimotorOptions o = preset("paper");
  std::string preset_name = "paper";

  // paper: the method as the paper states it, with our choices where it is silent. best: its named departures.
  static SensorimotorOptions preset(const std::string& name) {
    SensorimotorOptions o;
    // Exploration (the paper: "reduced to zero over a reasonable period"): 80 deg/s halving every 100 steps (4 s),
    // so that each step's motion (3 deg, 12 px) stands well above the tracker's 1-2 px of jitter.
    o.exploration.sigma0 = 80.0 * 3.141592653589793 / 180.0;
    o.exploration.half_life = 100;
    // The paper's C is a plain least-squares fit; its neural gas's units each give one output; its VOR has no
    // notion of a failing gyro (it counter-rotates at the gyro's speed, whatever the gyro says).
    o.rls.lambda_f = 1.0;
    o.map.local_linear = false;
    o.vor_options.timeout = std::numeric_limits<double>::infinity();
    o.vor_options.freeze_samples = 0;
    // C fitted as the paper says: J from (Δq, Δs), C its inverse (eq. 8), learned for as long as there are pairs.
    o.rls.fit = RlsOptions::Fit::forward;
    o.learn_until_sigma = 0.0;
    // Where the paper is silent on a saccade's execution: "the whole joint movement", each frame's rate covering
    // what is left of it from where the eye will be when the rate arrives, so the latency carries it no further.
    o.saccade_step_gain = 1.0;
    o.saccade_lead = true;
    // Eqs. 11 and 14 are PDs: a small derivative term (the paper gives no gains).
    o.neck_pan_pd = {2.0, 0.05};
    o.neck_tilt_pd = {2.0, 0.05};
    if (name == "best") {
      o.learn_until_sigma = 0.035;  // C frozen once σ < 2 deg/s: later pairs, taken in pursuit, bias it
      o.map.local_linear = true;    // local linear units: the map interpolates between its units
      o.pursuit = 1.0;              // feed the target's own rate forward: pursuit without the 1/λ lag
      o.gain = 10.0;                // a stiffer closed loop (40% of the error per 40 ms step)
      o.ballistic_saccades = true;  // saccades on a braking curve at the gyro's rate, not one rate per frame
      o.map_residual = true;        // training pairs include the error still left at "foveated"
      o.retarget_saccades = true;   // each frame of a saccade aims it again, from an error read nearer the fovea
      o.saccade_accel = 12000.0 * 3.141592653589793 / 180.0;  // 60% of human-like eye drives' 20000 deg/s^2
      o.map.units = 12;              // fewer units: each learns from more of the few hundred pairs an hour gives
      o.map.anneal_samples = 300;    // and they settle within those pairs (the gas's default anneals over 2000)
      o.vor_options.timeout = 0.04;  // a stalled gyro fades the VOR out (iCub's IMU timeout)
      o.vor_options.freeze_samples = 5;
    }
    return o;
  }
};

Schema<SensorimotorChoice> sensorimotor_schema() {
  Schema<SensorimotorChoice> rls;
  rls.number(
         "p0", [](auto& c) -> double& { return c.o.rls.p0; }, 0.0, 1e12, true)
      .doc("",
           "initial covariance P = p0 I: the inverse of the prior's weight on C = 0 (large: the prior fades in a few "
           "samples)")
      .number(
          "forgetting", [](auto& c) -> double& { return c.o.rls.lambda_f; }, 0.0, 1.0, true)
      .doc("",
           "forgetting factor λ_f: a sample k steps old weighs λ_f^k; 1: the plain least-squares fit of every sample")
      .choice(
          "fit", [](auto& c) -> RlsOptions::Fit& { return c.o.rls.fit; },
          std::vector<std::pair<std::string, RlsOptions::Fit>>{{"forward", RlsOptions::Fit::forward},
                                                               {"inverse", RlsOptions::Fit::inverse}})
      .doc("",
           "forward (the paper's): J from Δs = J Δq, C = J⁻¹ (eq. 8); inverse: C from Δq = C Δs, which the tracker's "
           "noise in Δs shrinks towards 0");
  Schema<SensorimotorChoice> exploration;
  exploration.degrees("sigma0_deg_s", [](auto& c) -> double& { return c.o.exploration.sigma0; })
      .doc("deg/s",
           "eq. 9's σ at the first step: the standard deviation of the uniform noise added to each eye joint's rate")
      .number("half_life", [](auto& c) -> double& { return c.o.exploration.half_life; })
      .doc("", "control steps (frames) for σ to halve; 0 or less: σ stays at sigma0")
      .degrees("floor_deg_s", [](auto& c) -> double& { return c.o.exploration.floor; })
      .doc("deg/s", "σ never drops below this (0: exploration ends)");
  Schema<SensorimotorChoice> map;
  map.number(
         "units", [](auto& c) -> int& { return c.o.map.units; }, 1.0, 10000.0)
      .doc("", "number of neural-gas units per eye's saccade map")
      .flag("local_linear", [](auto& c) -> bool& { return c.o.map.local_linear; })
      .doc("",
           "each unit also holds a local Jacobian, so the map interpolates between units; false: each gives a constant")
      .number(
          "anneal_samples", [](auto& c) -> int& { return c.o.map.anneal_samples; }, 1.0, 1e9)
      .doc("", "t_max: training pairs over which ε and λ anneal from their initial to their final values")
      .number(
          "epsilon_initial", [](auto& c) -> double& { return c.o.map.epsilon_initial; }, 0.0, 1.0)
      .doc("", "the neural gas's learning rate ε at the first training pair")
      .number(
          "epsilon_final", [](auto& c) -> double& { return c.o.map.epsilon_final; }, 0.0, 1.0)
      .doc("", "the learning rate ε after anneal_samples pairs")
      .number(
          "lambda_initial", [](auto& c) -> double& { return c.o.map.lambda_initial; }, 0.0, 1e4)
      .doc("", "the neighbourhood range λ, in ranks, at the first training pair")
      .number(
          "lambda_final", [](auto& c) -> double& { return c.o.map.lambda_final; }, 0.0, 1e4)
      .doc("", "the neighbourhood range λ, in ranks, after anneal_samples pairs");
  Schema<SensorimotorChoice> vor;
  vor.number(
         "gain", [](auto& c) -> double& { return c.o.vor_options.gain; }, 0.0, 2.0)
      .doc("", "g: the eye rate is -g times the head's rotation rate about its axis (1 cancels it)")
      .flag("learn_gain", [](auto& c) -> bool& { return c.o.vor_options.learn_gain; })
      .doc("",
           "adapt g from the retinal slip (the image's rate through C, once vor_from has passed): dg/dt = "
           "learning_rate * slip * head rate")
      .number(
          "learning_rate", [](auto& c) -> double& { return c.o.vor_options.learning_rate; }, 0.0, 1e3)
      .doc("s/rad^2", "how fast learn_gain adapts g (its time constant: 1 / (learning_rate * mean squared head rate))")
      .number(
          "timeout", [](auto& c) -> double& { return c.o.vor_options.timeout; }, 0.0, std::nullopt, true)
      .doc("s",
           "no new gyro sample for this long: the gyro has stalled and the VOR fades out (iCub's 0.04; .inf: never)")
      .number(
          "freeze_samples", [](auto& c) -> int& { return c.o.vor_options.freeze_samples; }, 0.0, 1e6)
      .doc("", "this many bit-identical gyro samples in a row: stalled (0: never, else at least 2)")
      .number(
          "fade", [](auto& c) -> double& { return c.o.vor_options.fade; }, 0.0, 60.0, true)
      .doc("s", "time constant of the VOR's fade out once the gyro stalls");
  return Schema<SensorimotorChoice>()
      .custom("preset", preset_reader<SensorimotorChoice>([](SensorimotorChoice& o) {
                o.o = SensorimotorChoice::preset(o.preset_name);
              }),
              preset_writer<SensorimotorChoice>())
      .type("paper | best")
      .doc(
          "",
          "the starting values: the method as the paper states it, or best's departures; the keys after it adjust them")
      .number(
          "gain", [](auto& c) -> double& { return c.o.gain; }, 0.0, 1000.0)
      .doc("1/s", "eq. 7's λ: each eye's closed loop q' = -λ C s (the paper gives none)")
      .number(
          "pursuit", [](auto& c) -> double& { return c.o.pursuit; }, 0.0, 1.0)
      .doc("",
           "feed the target's own rate forward, its estimate smoothed by this share per frame (1: unsmoothed); 0: off")
      .flag("learn_jacobian", [](auto& c) -> bool& { return c.o.learn_jacobian; })
      .doc("",
           "learn C, the inverse image Jacobian, from C = 0 by recursive least squares under exploration noise (eq. 9)")
      .nested(
          "rls", [](auto& c) -> SensorimotorChoice& { return c; }, rls)
      .doc("", "the recursive least squares that learns C")
      .nested(
          "exploration", [](auto& c) -> SensorimotorChoice& { return c; }, exploration)
      .doc("", "eq. 9's exploration noise η(0, σ) on the eye rates while C is learned, σ halving on a schedule")
      .number(
          "min_change_px", [](auto& c) -> double& { return c.o.min_change_px; }, 0.0)
      .doc("px",
           "C learns only from steps whose retinal error changes by at least this (below it the tracker's jitter is "
           "the signal)")
      .degrees("learn_until_sigma_deg_s", [](auto& c) -> double& { return c.o.learn_until_sigma; })
      .doc("deg/s", "C is learned only until the exploration's σ falls below this (later pairs bias C towards 0)")
      .flag("saccades", [](auto& c) -> bool& { return c.o.saccades; })
      .doc("", "fire saccades from the map (eq. 10) once it has map_min_samples training pairs")
      .flag("learn_saccades", [](auto& c) -> bool& { return c.o.learn_saccades; })
      .doc("", "train the saccade map on each foveation: the error at onset and the whole joint motion")
      .number(
          "saccade_threshold_px", [](auto& c) -> double& { return c.o.saccade_threshold_px; }, 0.0)
      .doc("px", "a retinal error above this (or a new target) starts a trial and, once the map is trained, a saccade")
      .number(
          "foveated_px", [](auto& c) -> double& { return c.o.foveated_px; }, 0.0, std::nullopt, true)
      .doc("px", "a retinal error below this counts as zeroed: the trial ends and gives a training pair")
      .number(
          "map_min_samples", [](auto& c) -> int& { return c.o.map_min_samples; }, 0.0, 1e9)
      .doc("", "the saccade map fires only after this many training pairs")
      .number(
          "max_trial_steps", [](auto& c) -> int& { return c.o.max_trial_steps; }, 1.0, 1e9)
      .doc("", "a trial not foveated within this many frames is dropped (75: 3 s at 25 Hz)")
      .number(
          "saccade_step_gain", [](auto& c) -> double& { return c.o.saccade_step_gain; }, 0.0, 2.0, true)
      .doc("", "per frame, this share of the saccade's remaining motion is commanded as a rate (not ballistic)")
      .number(
          "saccade_steps", [](auto& c) -> int& { return c.o.saccade_steps; }, 1.0, 100.0)
      .doc("", "frames a saccade is commanded for (ballistic: 2 more, as a cap)")
      .flag("ballistic_saccades", [](auto& c) -> bool& { return c.o.ballistic_saccades; })
      .doc("",
           "run each saccade on a braking curve renewed at the gyro's rate from the encoders, not one rate per frame")
      .flag("map_residual", [](auto& c) -> bool& { return c.o.map_residual; })
      .doc("", "a training pair's motion includes, through C, the error still left when it counts as foveated")
      .degrees("saccade_accel_deg_s2", [](auto& c) -> double& { return c.o.saccade_accel; })
      .doc("deg/s^2", "the acceleration a ballistic saccade plans its braking curve with (below the eye drives' own)")
      .flag("saccade_lead", [](auto& c) -> bool& { return c.o.saccade_lead; })
      .doc("",
           "each frame's saccade rate covers the motion left from where the eye will be when it arrives (the encoders "
           "plus the rate in flight over the latency); false: from the encoders, which overshoots under a latency")
      .flag("retarget_saccades", [](auto& c) -> bool& { return c.o.retarget_saccades; })
      .doc("", "each frame of a saccade renews its goal from that frame's error through the map (nearer the fovea)")
      .nested(
          "map", [](auto& c) -> SensorimotorChoice& { return c; }, map)
      .doc("", "each eye's saccade map Δq = f(s) (eq. 10), a neural gas")
      .flag("neck", [](auto& c) -> bool& { return c.o.neck; })
      .doc("", "the neck follows the eyes: its pan the eyes' mean pan (eq. 11), its tilt the eye tilt (eq. 14)")
      .pair("neck_pan_pd", [](auto& c) -> Eigen::Vector2d& { return c.o.neck_pan_pd; })
      .doc("[1/s, s]", "[kp, kd] of eq. 11's PD: the neck pan's rate from the eyes' mean pan (the paper gives none)")
      .pair("neck_tilt_pd", [](auto& c) -> Eigen::Vector2d& { return c.o.neck_tilt_pd; })
      .doc("[1/s, s]", "[kp, kd] of eq. 14's PD: the neck tilt's rate from the eye tilt (the paper gives none)")
      .number(
          "neck_after_map_samples", [](auto& c) -> int& { return c.o.neck_after_map_samples; }, 0.0, 1e9)
      .doc("",
           "the third phase: the neck moves only once every eye's saccade map holds this many pairs (0: from the "
           "start); until then it is still and C may be learned")
      .flag("neck_predicted", [](auto& c) -> bool& { return c.o.neck_predicted; })
      .doc("", "eq. 13: during a saccade eqs. 11 and 14 read the eyes' predicted positions (q + the map's Δq)")
      .flag("neck_map", [](auto& c) -> bool& { return c.o.neck_map; })
      .doc(
          "",
          "eq. 12: the neck's own inverse model Δq1 = f(pred q4, pred q5), a neural gas fired at each dominant saccade "
          "once it holds neck_map_min_samples pairs")
      .flag("learn_neck_map", [](auto& c) -> bool& { return c.o.learn_neck_map; })
      .doc("", "train the neck's map on each gaze shift: the eyes' predicted pans, the neck pan's motion until centred")
      .number(
          "neck_map_min_samples", [](auto& c) -> int& { return c.o.neck_map_min_samples; }, 0.0, 1e9)
      .doc("", "the neck's map fires only after this many training pairs")
      .degrees("neck_centred_deg", [](auto& c) -> double& { return c.o.neck_centred; })
      .doc("deg", "a neck trial ends, with a training pair, once the eyes' mean pan is within this of the head's axis")
      .flag("vor", [](auto& c) -> bool& { return c.o.vor; })
      .doc("", "a VOR: eye rates that counter-rotate the head's rotation as the gyro measures it, at the gyro's rate")
      .number(
          "vor_from", [](auto& c) -> double& { return c.o.vor_from; }, 0.0)
      .doc("s", "the VOR acts from this time on (a run can show the eyes without it first)")
      .nested(
          "vor_options", [](auto& c) -> SensorimotorChoice& { return c; }, vor)
      .doc("", "the VOR's gain and how it fades out when the gyro stalls")
      .flag("second_eye", [](auto& c) -> bool& { return c.o.second_eye; })
      .doc("", "drive the second camera's pan too, with its own C and map; false: the dominant eye only")
      .custom(
          "load",
          [](const ReadContext& c, const YAML::Node& n, const std::string& k, SensorimotorChoice& o) {
            const auto file = data_file(c, n, k, "a learned.json", "learned state not found: ");
            if (file.empty()) return;
            o.o.load = file.string();
          },
          [](YAML::Emitter& out, const SensorimotorChoice& o) { out << portable_path(o.o.load); })
      .type("a file path")
      .doc("",
           "a learned.json (a run folder's) to start from, looked up like the scenario's other paths; empty: learn "
           "from nothing")
      .flag("load_neck_map", [](auto& c) -> bool& { return c.o.load_neck_map; })
      .doc("", "load the neck's map (eq. 12) too; false: the eyes' learned state only, the neck's map starts empty");
}

ControllerRegistry build_controllers() {
  ControllerRegistry r("controller");
  r.add<NoOptions>("none", "commands nothing: the head holds its initial pose", {}, Schema<NoOptions>(),
                   [](const NoOptions&, const ControllerContext&) -> std::unique_ptr<GazeController> {
                     return std::make_unique<NoController>();
                   });
  r.add<ScriptOptions>(
      "script", "open-loop joint steps and sines, for actuator characterisation", {},
      Schema<ScriptOptions>()
          .list("steps", [](auto& o) -> std::vector<ScriptStep>& { return o.steps; }, step_schema(), {"joint", "deg"})
          .doc("",
               "position steps: each joint holds its initial angle until its first step's t, then each step's angle")
          .list("sines", [](auto& o) -> std::vector<ScriptSine>& { return o.sines; }, sine_schema(),
                {"joint", "amplitude_deg", "freq_hz"})
          .doc("", "sines added to the joints' stepped angles between their start and stop"),
      [](const ScriptOptions& o, const ControllerContext& ctx) -> std::unique_ptr<GazeController> {
        return std::make_unique<ScriptController>(o.steps, o.sines, ctx.initial);
      });

  auto gains = [](const char* key, PdGains PartitionedOptions::*m, const char* meaning) {
    return std::tuple<std::string, PdGains PartitionedOptions::*, std::string>{key, m, meaning};
  };
  const std::vector<std::tuple<std::string, PdGains PartitionedOptions::*, std::string>> gain_keys{
      gains("eye_horizontal", &PartitionedOptions::eye_horizontal,
            "eq. 6's [K_P, K_D] of the eye pans: tracking-image px of error to servo ticks per frame"),
      gains("neck_horizontal", &PartitionedOptions::neck_horizontal,
            "eq. 8's [K_P, K_D] of the neck pan: the eye's estimated deviation in eye ticks to neck ticks per frame"),
      gains("eye_vertical", &PartitionedOptions::eye_vertical,
            "eq. 6's [K_P, K_D] of the eye tilts: tracking-image px of error to servo ticks per frame"),
      gains("neck_vertical", &PartitionedOptions::neck_vertical,
            "eq. 8's [K_P, K_D] of the neck tilt: the eye's estimated deviation in eye ticks to neck ticks per frame"),
      gains("vergence", &PartitionedOptions::vergence,
            "[K_P, K_D] of vergence: disparity in native-resolution px to second-eye pan ticks per frame")};
  Schema<PartitionedOptions> gain_schema;
  for (const auto& [key, m, meaning] : gain_keys)
    gain_schema
        .custom(
            key,
            [m = m](const ReadContext& c, const YAML::Node& n, const std::string& k, PartitionedOptions& o) {
              const Eigen::Vector2d v = c.r.pair(n, k);
              o.*m = {v.x(), v.y()};
            },
            [m = m](YAML::Emitter& out, const PartitionedOptions& o) {
              out << YAML::Flow << YAML::BeginSeq << (o.*m).kp << (o.*m).kd << YAML::EndSeq;
            })
        .type("[kp, kd]")
        .doc("", meaning);
  using B = PartitionedOptions::Binocular;
  r.add<PartitionedOptions>(
      "partitioned", "Kim, Lau & Triesch eq. 6-8: eye PD, neck PD after it, predictor, vergence", {},
      Schema<PartitionedOptions>()
          .flag("predictor", [](auto& o) -> bool& { return o.predictor; })
          .doc("", "the linear predictor in front (Fig. 4): the visual error extrapolated one frame ahead")
          .flag("neck", [](auto& o) -> bool& { return o.neck; })
          .doc("", "false: eyes only, the neck still (the first step of the paper's tuning rule)")
          .flag("neck_compensation", [](auto& o) -> bool& { return o.neck_compensation; })
          .doc("", "an efference copy of each neck command counter-rotates the eyes by as much")
          .flag("predictive", [](auto& o) -> bool& { return o.predictive; })
          .doc("",
               "past the paper: a Kalman filter per axis follows the target's direction (the measured gaze plus the "
               "retinal error) and the eyes go where it will be lead_s ahead, in eq. 6's place")
          .number(
              "lead_s", [](auto& o) -> double& { return o.lead_s; }, -1.0, 10.0)
          .doc("s", "predictive: how far ahead the eyes aim; below 0, the loop's latency plus half a frame")
          .flag("renew", [](auto& o) -> bool& { return o.renew; })
          .doc("",
               "predictive: between frames (simulated drives only), each eye's command is renewed on every physics "
               "step, the frame's advanced by the filter's rate for the time since it reached the joints")
          .number(
              "pursuit_accel", [](auto& o) -> double& { return o.pursuit_accel; }, 1e-6, 1e6)
          .doc("rad/s^2", "predictive: the Kalman filter's process noise, the target's angular acceleration")
          .number(
              "pursuit_noise_px", [](auto& o) -> double& { return o.pursuit_noise_px; }, 1e-6, 1e6)
          .doc("px", "predictive: the Kalman filter's measurement noise, in tracking pixels of retinal error")
          .choice(
              "binocular", [](auto& o) -> B& { return o.binocular; },
              std::vector<std::pair<std::string, B>>{
                  {"vergence", B::vergence}, {"both_eyes", B::both_eyes}, {"none", B::none}})
          .doc("",
               "how the second eye follows: vergence on Gabor-jet disparity, its own tracker (Sec. 4.2), or conjugate "
               "only")
          .number(
              "dead_zone_px", [](auto& o) -> double& { return o.dead_zone_px; }, 0.0)
          .doc("px",
               "F1: visual errors below this, in pixels of the dominant camera's native resolution, are left alone "
               "(the paper's 2)")
          .number(
              "dead_zone_ticks", [](auto& o) -> double& { return o.dead_zone_ticks; }, 0.0)
          .doc(
              "ticks",
              "F2: the eye's estimated deviations below this, in eye servo ticks, do not move the neck (the paper's 1)")
          .nested(
              "gains", [](auto& o) -> PartitionedOptions& { return o; }, gain_schema)
          .doc("", "Table 2's PD gains, each [K_P, K_D], in the paper's servo ticks per frame"),
      [](const PartitionedOptions& options, const ControllerContext& ctx) -> std::unique_ptr<GazeController> {
        PartitionedOptions o = options;
        const size_t dom = ctx.head.dominant_index();
        o.full_width = ctx.head.cameras[dom].width;  // the camera's native resolution (dead zone, vergence)
        const int rendered = dom < ctx.cameras.size() ? ctx.cameras[dom].width : o.full_width;
        o.tracking_width = ctx.tracker ? tracking_width(*ctx.tracker, rendered) : rendered;
        o.dominant_camera = dom;
        if (o.renew && !ctx.between_frames) {
          // No renewals on this rig (a serial board): each frame's command stands for a frame, so a lead given for
          // renewed commands aims half a frame further.
          o.renew = false;
          if (o.lead_s >= 0) o.lead_s += 0.5 * ctx.frame_period;
        }
        if (o.lead_s < 0) o.lead_s = ctx.latency + 0.5 * ctx.frame_period;
        o.latency = ctx.latency;
        o.frame_period = ctx.frame_period;
        for (size_t c = 0; c < ctx.head.cameras.size(); ++c)
          if (c != dom) {
            o.second_camera = c;
            break;
          }
        PartitionedController::Joints joints;  // per axis: the dominant eye's, the neck's, the second eye's
        for (size_t i = 0; i < 2; ++i)
          for (size_t k = 0; k < 3; ++k) joints[i][k] = ctx.needed.at(3 * i + k);
        return std::make_unique<PartitionedController>(o, ctx.caps, ctx.initial, joints);
      });
  r.at("partitioned").traits.wants_disparity = [](const std::any& o) {
    return std::any_cast<const PartitionedOptions&>(o).binocular == B::vergence;
  };
  r.at("script").traits.named_joints = [](const std::any& o) {
    const auto& s = std::any_cast<const ScriptOptions&>(o);
    std::vector<JointName> joints;
    for (const auto& st : s.steps) joints.push_back(st.joint);
    for (const auto& sn : s.sines) joints.push_back(sn.joint);
    return joints;
  };
  r.at("partitioned").traits.needs = [](const std::any&) {
    std::vector<JointNeed> n;
    // Table 2's gains are counted in servo ticks: every joint needs a tick to count them in.
    for (Axis a : {Axis::pan, Axis::tilt}) {
      n.push_back(JointNeed::of_camera(a, JointNeed::Which::dominant).in_steps());
      n.push_back(JointNeed::of(Part::neck, a).in_steps());
      n.push_back(JointNeed::of_camera(a, JointNeed::Which::other).in_steps());
    }
    return n;
  };

  r.add<SensorimotorChoice>(
      "sensorimotor",
      "Metta, Gasteratos & Sandini: learned inverse Jacobian (RLS), saccade maps (neural gas), neck from the eyes, VOR",
      {}, sensorimotor_schema(),
      [](const SensorimotorChoice& choice, const ControllerContext& ctx) -> std::unique_ptr<GazeController> {
        SensorimotorOptions o = choice.o;
        SensorimotorController::Joints j;
        size_t k = 0;
        j.pan = ctx.needed.at(k++);
        j.tilt = ctx.needed.at(k++);
        if (o.second_eye) j.second_pan = ctx.needed.at(k++);
        if (o.neck) {
          j.neck_pan = ctx.needed.at(k++);
          j.neck_tilt = ctx.needed.at(k++);
        }
        std::array<size_t, 2> cameras{ctx.head.dominant_index(), ctx.head.dominant_index()};
        if (!j.second_pan.empty())
          for (size_t c = 0; c < ctx.head.cameras.size(); ++c)
            if (ctx.head.cameras[c].name == ctx.head.joint(j.second_pan)->camera) {
              cameras[1] = c;
              j.second_prefix = ctx.head.cameras[c].log_prefix;
            }
        std::map<JointName, Eigen::Vector3d> axes;
        if (const SensorSpec* gyro = ctx.head.sensor("gyro"))
          for (const auto& [joint, a] : gyro->joint_axes) axes[joint] = {a[0], a[1], a[2]};
        std::map<JointName, double> vmax;
        for (const auto& c : ctx.caps) vmax[c.joint] = c.max_velocity;
        o.latency = ctx.latency;  // when a frame's decision reaches the joints
        return std::make_unique<SensorimotorController>(o, j, cameras, axes, vmax);
      });
  r.at("sensorimotor").traits.command_mode = [](const std::any&) { return CommandMode::velocity; };
  r.at("sensorimotor").traits.needs = [](const std::any& a) {
    const auto& o = std::any_cast<const SensorimotorChoice&>(a).o;
    std::vector<JointNeed> n{JointNeed::of_camera(Axis::pan, JointNeed::Which::dominant),
                             JointNeed::of_camera(Axis::tilt, JointNeed::Which::dominant)};
    if (o.second_eye) n.push_back(JointNeed::of_camera(Axis::pan, JointNeed::Which::other));
    if (o.neck) n.insert(n.end(), {JointNeed::of(Part::neck, Axis::pan), JointNeed::of(Part::neck, Axis::tilt)});
    return n;
  };

  r.add<PtzChoice>(
      "ptz",
      "the PTZ paper: both cameras aim at the triangulated target by a P law on the 3-D error (eq. 7), zoom hold", {},
      ptz_schema(), [](const PtzChoice& choice, const ControllerContext& ctx) -> std::unique_ptr<GazeController> {
        PtzOptions o = choice.o;
        if (o.predict_s < 0) o.predict_s = ctx.latency;  // best: over the loop's own dead time
        std::vector<PtzController::Camera> cams;
        size_t k = 0;
        for (int i = 0; i < 2; ++i) {
          PtzController::Camera c;
          c.pan = ctx.needed.at(k++);
          c.tilt = ctx.needed.at(k++);
          if (o.zoom_hold) c.zoom = ctx.needed.at(k++);
          const std::string& cam = ctx.head.joint(c.pan)->camera;
          for (size_t n = 0; n < ctx.head.cameras.size(); ++n)
            if (ctx.head.cameras[n].name == cam) {
              c.index = n;
              c.prefix = ctx.head.cameras[n].log_prefix;
              c.zoom_ratio = ctx.head.cameras[n].zoom_ratio;
              c.image_height = n < ctx.cameras.size() ? ctx.cameras[n].height : ctx.head.cameras[n].height;
            }
          cams.push_back(c);
        }
        auto kinematics = std::make_shared<HeadKinematics>(ctx.head);
        const CameraPose rig = kinematics->camera_poses({}).at(cams[0].index);
        const PlantFacts plant = plant_of(ctx.head, cams[0].pan);
        o.law = law_for(o.law, plant);
        PtzStability st;
        st.lower = st.upper = st.lower_sampled = st.upper_sampled = std::nan("");
        if (plant.identified) st = ptz_stability(plant.options, ctx.latency, ctx.frame_period);
        return std::make_unique<PtzController>(
            o, cams, [kinematics](const std::vector<JointState>& j) { return kinematics->camera_poses(j); }, rig,
            plant.dc_gain, st);
      });
  r.at("ptz").traits.command_mode = [](const std::any& a) {
    return std::any_cast<const PtzChoice&>(a).o.speed_deg_s > 0 ? CommandMode::position_speed : CommandMode::position;
  };
  r.at("ptz").traits.notes = [](const std::any& a, const HeadSpec& head, double latency, double period) {
    const PtzOptions& o = std::any_cast<const PtzChoice&>(a).o;
    std::vector<std::string> out;
    const auto pan = head.find(JointNeed::of_camera(Axis::pan, JointNeed::Which::dominant));
    const PlantFacts plant = pan ? plant_of(head, *pan) : PlantFacts{};
    if (!plant.identified || law_for(o.law, plant) != PtzOptions::Law::plant_input) return out;
    const PtzStability st = ptz_stability(plant.options, latency, period);
    char line[320];
    std::snprintf(line, sizeof line,
                  "stability: the P law around the identified plant with L = %.3f s is stable for %.4f < Kc < %.4f "
                  "(continuous time; the paper prints -16.4754 < Kc < 1.0164, whose lower bound is wrong: -a0/k "
                  "= %.4f) and for %.4f < Kc < %.4f as this loop runs (once every %.3f s through a hold)",
                  latency, st.lower, st.upper, st.lower, st.lower_sampled, st.upper_sampled, period);
    out.push_back(line);
    const IdentifiedOptions& g = plant.options;
    const double margin = delay_margin({g.k, g.a2, g.a1, g.a0, latency}, o.kc);
    if (std::isinf(margin))
      std::snprintf(line, sizeof line,
                    "delay margin: at Kc = %g the continuous loop is stable with any dead time (|Kc G(jw)| < 1 at "
                    "every frequency)",
                    o.kc);
    else
      std::snprintf(line, sizeof line,
                    "delay margin: at Kc = %g the continuous loop is stable with a dead time up to %.3f s (this "
                    "scenario's L = %.3f s)",
                    o.kc, margin, latency);
    out.push_back(line);
    if (!(o.kc > st.lower_sampled && o.kc < st.upper_sampled)) {
      std::snprintf(line, sizeof line, "warning: Kc = %g lies outside the interval: this loop will not settle", o.kc);
      out.push_back(line);
    }
    return out;
  };
  r.at("ptz").traits.needs = [](const std::any& a) {
    const bool zoom = std::any_cast<const PtzChoice&>(a).o.zoom_hold;
    std::vector<JointNeed> n;
    for (auto which : {JointNeed::Which::dominant, JointNeed::Which::other}) {
      n.push_back(JointNeed::of_camera(Axis::pan, which));
      n.push_back(JointNeed::of_camera(Axis::tilt, which));
      if (zoom) n.push_back(JointNeed::of_camera(Axis::zoom, which));
    }
    return n;
  };

  using M = CentringOptions::Mode;
  r.add<CentringOptions>(
      "centring", "centres the target in the dominant camera with its pan and tilt joints (rad, s)", {},
      Schema<CentringOptions>()
          .number(
              "gain", [](auto& o) -> double& { return o.gain; }, 0.0, 1000.0, true)
          .doc("1/s", "share of the angular error off the optical axis closed per second")
          .number(
              "dead_zone_deg", [](auto& o) -> double& { return o.dead_zone_deg; }, 0.0, 90.0)
          .doc("deg", "angular errors off the optical axis smaller than this are left alone")
          .choice(
              "mode", [](auto& o) -> M& { return o.mode; },
              std::vector<std::pair<std::string, M>>{{"position", M::position}, {"velocity", M::velocity}})
          .doc("", "position: the error times gain integrated into position commands; velocity: sent as joint rates"),
      [](const CentringOptions& o, const ControllerContext& ctx) -> std::unique_ptr<GazeController> {
        const JointName& pan = ctx.needed.at(0);
        const JointName& tilt = ctx.needed.at(1);
        auto at = [&](const JointName& j) {
          const auto it = ctx.initial.find(j);
          return it == ctx.initial.end() ? 0.0 : it->second;
        };
        auto range = [&](const JointName& j) {
          for (const auto& c : ctx.caps)
            if (c.joint == j) return CentringController::Range{c.min_position, c.max_position};
          const JointSpec* spec = ctx.head.joint(j);
          return CentringController::Range{spec->lower, spec->upper};
        };
        return std::make_unique<CentringController>(o, ctx.head.dominant_index(), pan, tilt, at(pan), at(tilt),
                                                    range(pan), range(tilt));
      });
  r.at("centring").traits.command_mode = [](const std::any& o) {
    return std::any_cast<const CentringOptions&>(o).mode == M::velocity ? CommandMode::velocity : CommandMode::position;
  };
  r.at("centring").traits.needs = [](const std::any&) {
    return std::vector<JointNeed>{JointNeed::of_camera(Axis::pan, JointNeed::Which::dominant),
                                  JointNeed::of_camera(Axis::tilt, JointNeed::Which::dominant)};
  };
  return r;
}

Schema<FaceSpec> face_path_schema(PathType type) {
  Schema<FaceSpec> s;
  if (type == PathType::line)
    s.pair("from", [](auto& f) -> Eigen::Vector2d& { return f.from; })
        .doc("m", "the line's first end [u, v] in the face's plane (u right, v up)")
        .pair("to", [](auto& f) -> Eigen::Vector2d& { return f.to; })
        .doc("m", "the line's other end [u, v]");
  else
    s.pair("centre", [](auto& f) -> Eigen::Vector2d& { return f.centre; })
        .doc("m", "the circle's or the random walk's centre [u, v] in the face's plane (u right, v up)")
        .number(
            "radius", [](auto& f) -> double& { return f.radius; }, 0.0, 2.0)
        .doc("m", "circle: its radius; random walk: the distance from centre it stays within");
  if (type == PathType::random_walk)
    s.number(
         "speed", [](auto& f) -> double& { return f.speed; }, 0.0, 5.0)
        .doc("m/s", "the random walk's rms speed");
  else
    s.number(
         "period", [](auto& f) -> double& { return f.period; }, 0.0, std::nullopt, true)
        .doc("s", "line: one there-and-back; circle: one turn");
  return s;
}

// A stimulus factory: its options into their slot of a StimulusSpec of that type, with the distractor.
template <class O>
auto stimulus_of(StimulusType type, O StimulusSpec::*slot) {
  return [type, slot](const O& o, const DistractorSpec& d) {
    StimulusSpec s;
    s.type = type;
    s.*slot = o;
    s.distractor = d;
    return s;
  };
}

StimulusRegistry build_stimuli() {
  StimulusRegistry r("stimulus");
  r.add<PendulumSpec>(
      "pendulum", "a tennis ball on a string, swinging across the dominant camera's view", {},
      Schema<PendulumSpec>()
          .number(
              "length", [](auto& o) -> double& { return o.length; }, 0.05, 5.0)
          .doc("m", "the string's length, pivot to ball centre")
          .number(
              "distance", [](auto& o) -> double& { return o.distance; }, 0.1, 3.0)
          .doc("m", "the ball's rest position along the dominant camera's optical axis (at the initial pose)")
          .number("amplitude_px", [](auto& o) -> double& { return o.amplitude_px; })
          .doc("px", "the initial sideways swing, in the dominant camera's pixels")
          .pair("centre_px", [](auto& o) -> Eigen::Vector2d& { return o.centre_px; })
          .doc("px", "the rest position's offset from the image centre (x right, y down)"),
      stimulus_of(StimulusType::pendulum, &StimulusSpec::pendulum));
  r.add<StepSpec>(
      "step", "a ball placed at a pixel offset, sliding into place", {},
      Schema<StepSpec>()
          .number(
              "distance", [](auto& o) -> double& { return o.distance; }, 0.1, 3.0)
          .doc("m", "the ball's distance along the dominant camera's optical axis (at the initial pose)")
          .pair("offset_px", [](auto& o) -> Eigen::Vector2d& { return o.offset_px; })
          .doc("px", "where the ball comes to rest: offset from the image centre (x right, y down)")
          .pair("approach_px", [](auto& o) -> Eigen::Vector2d& { return o.approach_px; })
          .doc("px", "it slides in from offset_px + approach_px (motion lets a motion-bootstrapped tracker find it)")
          .number(
              "approach_time", [](auto& o) -> double& { return o.approach_time; }, 0.0, 60.0)
          .doc("s", "how long the slide takes, from t = 0"),
      stimulus_of(StimulusType::step, &StimulusSpec::step));
  const auto path_type =
      Schema<FaceSpec>()
          .choice(
              "type", [](auto& f) -> PathType& { return f.path; },
              std::vector<std::pair<std::string, PathType>>{
                  {"line", PathType::line}, {"circle", PathType::circle}, {"random_walk", PathType::random_walk}})
          .doc("", "the path's shape: there and back along a line, round a circle, or a bounded random walk");
  r.add<FaceSpec>(
      "face", "a textured face on a head-sized body following a path", {},
      Schema<FaceSpec>()
          .number(
              "distance", [](auto& o) -> double& { return o.distance; }, 0.3, 3.0)
          .doc("m", "the plane the face moves in: this far along the dominant camera's optical axis")
          .custom(
              "path",
              [path_type](const ReadContext& c, const YAML::Node& n, const std::string& k, FaceSpec& f) {
                // The type first (its keys decide the rest), then the keys of that path alone.
                path_type.read(c, n, k, f, {"from", "to", "centre", "radius", "speed", "period"});
                face_path_schema(f.path).read(c, n, k, f, {"type"});
              },
              [path_type](YAML::Emitter& out, const FaceSpec& f) {
                out << YAML::BeginMap;
                path_type.write_keys(out, f);
                face_path_schema(f.path).write_keys(out, f);
                out << YAML::EndMap;
              })
          .type("{type: line, from, to, period} | {type: circle, centre, radius, period} | "
                "{type: random_walk, centre, radius, speed}")
          .doc("", "the face's path in its plane (metres, u right, v up, s) and the keys of that path alone")
          .custom(
              "image",
              [](const ReadContext& c, const YAML::Node& n, const std::string& k, FaceSpec& f) {
                const auto file = data_file(c, n, k, "an image file", "image not found: ");
                if (file.empty()) return;
                // MuJoCo reads PNG textures only, from a path spliced into the scene's XML.
                char magic[8] = {};
                std::ifstream(file, std::ios::binary).read(magic, sizeof magic);
                if (std::string(magic, sizeof magic) != std::string("\x89PNG\r\n\x1a\n", 8))
                  c.r.fail(n, k, "not a PNG file: " + file.string());
                f.image = std::filesystem::absolute(file).lexically_normal().string();
                if (f.image.find_first_of("\"&<>") != std::string::npos)
                  c.r.fail(n, k, "a path with \", &, < or > in it cannot go into the scene: " + f.image);
              },
              [](YAML::Emitter& out, const FaceSpec& f) { out << portable_path(f.image); })
          .type("a PNG file path")
          .doc("",
               "the face's picture, looked up like the scenario's other paths (models/textures/faces/ holds a "
               "corpus); empty: models/textures/face_astronaut.png"),
      stimulus_of(StimulusType::face, &StimulusSpec::face));
  using TM = ToySpec::Motion;
  r.add<ToySpec>(
      "toy", "a coloured ball that holds still, sweeps, jumps to random places or wanders in 3-D", {},
      Schema<ToySpec>()
          .choice(
              "motion", [](auto& o) -> TM& { return o.motion; },
              std::vector<std::pair<std::string, TM>>{
                  {"still", TM::still}, {"sweep", TM::sweep}, {"jumps", TM::jumps}, {"wander", TM::wander}})
          .doc("",
               "holds still, sweeps along x, jumps to a random place every interval, or wanders (random walk, sine in "
               "depth)")
          .custom(
              "rgb",
              [](const ReadContext& c, const YAML::Node& n, const std::string& k, ToySpec& o) {
                if (!n.IsSequence() || n.size() != 3) c.r.fail(n, k, "expected [r, g, b] in 0..1");
                for (int i = 0; i < 3; ++i) o.rgb[i] = c.r.checked(n[i], k, 0.0, 1.0);
              },
              [](YAML::Emitter& out, const ToySpec& o) {
                out << YAML::Flow << YAML::BeginSeq << o.rgb[0] << o.rgb[1] << o.rgb[2] << YAML::EndSeq;
              })
          .type("[r, g, b], each 0..1")
          .doc("", "the ball's colour")
          .number(
              "radius", [](auto& o) -> double& { return o.radius; }, 0.005, 0.5)
          .doc("m", "the ball's radius")
          .number(
              "distance", [](auto& o) -> double& { return o.distance; }, 0.2, 5.0)
          .doc("m", "the ball's distance from the reference camera (wander: the middle of its swing in depth)")
          .pair("at_deg", [](auto& o) -> Eigen::Vector2d& { return o.at_deg; })
          .doc("deg",
               "direction from the reference camera at the initial pose (x right, y up): still's place, the others' "
               "centre")
          .number(
              "amplitude_deg", [](auto& o) -> double& { return o.amplitude_deg; }, 0.0, 80.0)
          .doc("deg", "sweep: from -amplitude to +amplitude along x")
          .number(
              "period", [](auto& o) -> double& { return o.period; }, 0.0, 3600.0, true)
          .doc("s", "sweep: one there-and-back")
          .number(
              "field_deg", [](auto& o) -> double& { return o.field_deg; }, 0.0, 80.0)
          .doc("deg", "jumps: the radius of the disc it lands in; wander: the bound of its walk")
          .number(
              "interval", [](auto& o) -> double& { return o.interval; }, 0.0, 3600.0, true)
          .doc("s", "jumps: the time between landings")
          .number(
              "approach_time", [](auto& o) -> double& { return o.approach_time; }, 0.0, 60.0)
          .doc("s", "jumps, wander: the first place is reached by sliding in from the field's edge over this long")
          .number(
              "first_hold", [](auto& o) -> double& { return o.first_hold; }, 0.0, 3600.0)
          .doc("s", "jumps: the first place is held this much longer (a still target to learn C on)")
          .number(
              "speed_deg_s", [](auto& o) -> double& { return o.speed_deg_s; }, 0.0, 500.0)
          .doc("deg/s", "wander: the random walk's rms angular speed")
          .number(
              "depth_range", [](auto& o) -> double& { return o.depth_range; }, 0.0, 3.0)
          .doc("m", "wander: the distance swings by this much either way")
          .number(
              "depth_period", [](auto& o) -> double& { return o.depth_period; }, 0.0, 3600.0, true)
          .doc("s", "wander: the period of that swing in depth"),
      stimulus_of(StimulusType::toy, &StimulusSpec::toy));
  using PM = PersonSpec::Motion;
  auto triple = [](const char* key, Eigen::Vector3d PersonSpec::*member, const char* meaning) {
    return std::tuple{std::string(key), member, std::string(meaning)};
  };
  Schema<PersonSpec> person;
  person
      .choice(
          "motion", [](auto& o) -> PM& { return o.motion; },
          std::vector<std::pair<std::string, PM>>{{"still", PM::still},
                                                  {"step", PM::step},
                                                  {"line", PM::line},
                                                  {"sine", PM::sine},
                                                  {"circle", PM::circle},
                                                  {"walk", PM::walk}})
      .doc("",
           "still (at from), step (from to to at step_time), line or sine (between from and to), circle or walk "
           "(around centre)");
  for (const auto& [key, member, meaning] :
       {triple("from", &PersonSpec::from,
               "the head's place in the rig frame: still's place, step's start, one end of line and sine"),
        triple("to", &PersonSpec::to, "step's place from step_time on, the other end of line and sine"),
        triple("centre", &PersonSpec::centre,
               "circle: its start, nearest the rig (the circle's middle lies radius farther in z); walk: its centre")})
    person
        .custom(
            key,
            [member = member](const ReadContext& c, const YAML::Node& n, const std::string& k, PersonSpec& o) {
              if (!n.IsSequence() || n.size() != 3) c.r.fail(n, k, "expected [x, y, z] in metres (rig frame)");
              for (int i = 0; i < 3; ++i) (o.*member)[i] = c.r.checked(n[i], k, -20.0, 20.0);
              if ((o.*member).z() <= 0.2) c.r.fail(n[2], k, "z is the distance in front of the rig: more than 0.2 m");
            },
            [member = member](YAML::Emitter& out, const PersonSpec& o) {
              out << YAML::Flow << YAML::BeginSeq << (o.*member)[0] << (o.*member)[1] << (o.*member)[2] << YAML::EndSeq;
            })
        .type("[x, y, z] (x right, y down, z forward from the reference camera)")
        .doc("m", meaning);
  person
      .number(
          "radius", [](auto& o) -> double& { return o.radius; }, 0.0, 10.0)
      .doc("m", "circle: its radius (in the horizontal plane); walk: the distance from centre it stays within")
      .number(
          "period", [](auto& o) -> double& { return o.period; }, 0.0, 3600.0, true)
      .doc("s", "line, sine: one there-and-back; circle: one turn")
      .number(
          "speed", [](auto& o) -> double& { return o.speed; }, 0.0, 5.0)
      .doc("m/s", "walk: the random walk's rms speed (a walking person's 0.5-1.5)")
      .number(
          "step_time", [](auto& o) -> double& { return o.step_time; }, 0.0)
      .doc("s", "step: when the head jumps from from to to")
      .number(
          "turn_deg", [](auto& o) -> double& { return o.turn_deg; }, 0.0, 180.0)
      .doc(
          "deg",
          "the face turns this far either way about the vertical, away from the reference camera (90: through profile)")
      .number(
          "turn_period", [](auto& o) -> double& { return o.turn_period; }, 0.0, 3600.0, true)
      .doc("s", "the period of that turn, a sine");
  r.add<PersonSpec>("person",
                    "a person's head in 3-D (face texture, a nose that stands out) moving on a path, turning "
                    "between frontal and profile; the target is the nose tip",
                    {}, person, stimulus_of(StimulusType::person, &StimulusSpec::person));
  r.add<NoOptions>("none", "nothing to look at", {}, Schema<NoOptions>(),
                   [](const NoOptions&, const DistractorSpec& d) {
                     StimulusSpec s;
                     s.type = StimulusType::none;
                     s.distractor = d;
                     return s;
                   });
  return r;
}

ActuatorModelRegistry build_actuator_models() {
  ActuatorModelRegistry r("actuator model");
  r.add<HobbyServoOptions>(
      "hobby_servo", "a hobby servo: tick-quantised positions, linkage, slew limits, a shared serial line", {},
      Schema<HobbyServoOptions>()
          .number(
              "resolution_deg", [](auto& o) -> double& { return o.resolution_deg; }, 0.0, 90.0, true)
          .doc("deg", "average joint angle per servo tick (the joint's range needs 1 to 127 ticks either side)")
          .number(
              "max_speed_deg_s", [](auto& o) -> double& { return o.max_speed_deg_s; }, 0.0, 1e5, true)
          .doc("deg/s", "the servo shaft's speed limit")
          .number(
              "max_accel_deg_s2", [](auto& o) -> double& { return o.max_accel_deg_s2; }, 0.0, 1e7, true)
          .doc("deg/s^2", "the servo shaft's acceleration limit")
          .number(
              "linkage", [](auto& o) -> double& { return o.linkage; }, 0.0, 0.499)
          .doc("", "cubic share of the four-bar linkage's shaft-to-joint map (0: linear)")
          .number(
              "neutral_tick", [](auto& o) -> int& { return o.neutral_tick; }, 0.0, 254.0)
          .doc("", "the tick (of the servo's 0..254) at the middle of the joint's range")
          .number(
              "update_period", [](auto& o) -> double& { return o.update_period; }, 0.0, 1.0, true)
          .doc("s",
               "time between this servo's updates on the shared serial line (the joints' slots staggered along it)"),
      [](const HobbyServoOptions& o, const DriveContext& ctx) -> std::unique_ptr<JointDrive> {
        return std::make_unique<HobbyServo>(o, ctx);
      });
  r.add<DcVelocityOptions>(
      "dc_velocity", "a DC motor behind a velocity loop: velocity and acceleration limits, encoder readout", {},
      Schema<DcVelocityOptions>()
          .number(
              "max_velocity_deg_s", [](auto& o) -> double& { return o.max_velocity_deg_s; }, 0.0, 1e5, true)
          .doc("deg/s", "the joint's velocity limit")
          .number(
              "max_accel_deg_s2", [](auto& o) -> double& { return o.max_accel_deg_s2; }, 0.0, 1e7, true)
          .doc("deg/s^2", "the joint's acceleration limit")
          .number(
              "encoder_counts_per_rev", [](auto& o) -> double& { return o.encoder_counts_per_rev; }, 0.0)
          .doc("", "encoder counts per revolution the position readout is quantised to; 0: exact readout")
          .number(
              "control_period", [](auto& o) -> double& { return o.control_period; }, 0.0, 1.0, true)
          .doc("s",
               "the drive's own loop period: command rounds reach the head's drives once per the shortest such period")
          .number(
              "position_gain", [](auto& o) -> double& { return o.position_gain; }, 0.0, 1e4, true)
          .doc("1/s", "position commands go through a P loop of this gain on the velocity drive"),
      [](const DcVelocityOptions& o, const DriveContext& ctx) -> std::unique_ptr<JointDrive> {
        return std::make_unique<DcVelocityDrive>(o, ctx);
      });
  r.add<IdentifiedOptions>(
      "identified",
      "an identified linear plant a2 q'' + a1 q' + a0 q = k u (the PTZ paper's G(s)); position commands are u", {},
      Schema<IdentifiedOptions>()
          .number(
              "k", [](auto& o) -> double& { return o.k; }, -1e6, 1e6)
          .doc("", "the input gain k of a2 q'' + a1 q' + a0 q = k u (eq. 9's G(s) numerator, the paper's 2.38)")
          .number(
              "a2", [](auto& o) -> double& { return o.a2; }, 0.0, 1e6, true)
          .doc("s^2", "a2, the q'' coefficient (the paper's 0.84; the joint's armature in MuJoCo)")
          .number(
              "a1", [](auto& o) -> double& { return o.a1; }, 0.0, 1e6)
          .doc("s", "a1, the q' coefficient (the paper's 1)")
          .number(
              "a0", [](auto& o) -> double& { return o.a0; }, 0.0, 1e6)
          .doc("", "a0, the q coefficient (the paper's 1.74); the DC gain is k / a0"),
      [](const IdentifiedOptions& o, const DriveContext& ctx) -> std::unique_ptr<JointDrive> {
        return std::make_unique<IdentifiedPlantDrive>(o, ctx);
      });
  r.add<ViscaDriveOptions>(
      "visca", "a VISCA PTZ camera axis: absolute moves at a set speed, one command round trip late, read in counts",
      {},
      Schema<ViscaDriveOptions>()
          .number(
              "speed_deg_s", [](auto& o) -> double& { return o.speed_deg_s; }, 0.0, 1000.0, true)
          .doc("deg/s", "the speed of a plain position command's move (a position-and-speed command brings its own)")
          .number(
              "max_speed_deg_s", [](auto& o) -> double& { return o.max_speed_deg_s; }, 0.0, 1000.0, true)
          .doc("deg/s", "the camera's fastest move: every move's speed is capped here (the D70's pan 100, tilt 90)")
          .number(
              "accel_deg_s2", [](auto& o) -> double& { return o.accel_deg_s2; }, 0.0, 1e6, true)
          .doc("deg/s^2", "the camera's own acceleration ramp")
          .number(
              "round_trip_s", [](auto& o) -> double& { return o.round_trip_s; }, 0.0, 10.0)
          .doc("s", "a move starts this long after its command: one VISCA command and ACK (18.7 ms at 9600 baud)")
          .number(
              "counts_per_degree", [](auto& o) -> double& { return o.counts_per_degree; }, 0.0, 1e4)
          .doc("1/deg", "position counts per degree the readout is quantised to (the D70's 0.075 deg); 0: exact")
          .number(
              "stiffness", [](auto& o) -> double& { return o.stiffness; }, 0.0, 1e7, true)
          .doc("N m/rad", "stiffness of the MuJoCo position servo that stands in for the camera's motor loop"),
      [](const ViscaDriveOptions& o, const DriveContext& ctx) -> std::unique_ptr<JointDrive> {
        return std::make_unique<ViscaDrive>(o, ctx);
      });
  return r;
}

}  // namespace

const TrackerRegistry& trackers() {
  static const TrackerRegistry r = build_trackers();
  return r;
}
const ControllerRegistry& controllers() {
  static const ControllerRegistry r = build_controllers();
  return r;
}
const StimulusRegistry& stimuli() {
  static const StimulusRegistry r = build_stimuli();
  return r;
}
const ActuatorModelRegistry& actuator_models() {
  static const ActuatorModelRegistry r = build_actuator_models();
  return r;
}

}  // namespace detail

std::vector<std::string> component_names(ComponentKind kind) {
  switch (kind) {
    case ComponentKind::tracker:
      return detail::trackers().names();
    case ComponentKind::controller:
      return detail::controllers().names();
    case ComponentKind::stimulus:
      return detail::stimuli().names();
    case ComponentKind::actuator_model:
      return detail::actuator_models().names();
  }
  return {};
}

ComponentChoice default_component(ComponentKind kind, const std::string& name) {
  switch (kind) {
    case ComponentKind::tracker:
      return detail::trackers().defaults(name);
    case ComponentKind::controller:
      return detail::controllers().defaults(name);
    case ComponentKind::stimulus:
      return detail::stimuli().defaults(name);
    case ComponentKind::actuator_model:
      return detail::actuator_models().defaults(name);
  }
  throw std::invalid_argument("unknown component kind");
}

std::unique_ptr<Tracker> make_tracker(const ComponentChoice& choice, const TrackerContext& ctx) {
  return detail::trackers().make(choice, ctx);
}

bool tracks_every_camera(const ComponentChoice& choice) {
  return detail::trackers().traits_of(choice).every_camera(choice.options);
}

bool tracker_needs_truth(const ComponentChoice& choice) { return detail::trackers().traits_of(choice).needs_truth; }

int tracking_width(const ComponentChoice& choice, int camera_width) {
  return detail::trackers().traits_of(choice).working_width(choice.options, camera_width);
}

std::unique_ptr<GazeController> make_controller(const ComponentChoice& choice, const ControllerContext& ctx) {
  ControllerContext resolved = ctx;
  resolved.needed.clear();
  for (const JointNeed& need : controller_needs(choice)) {
    const auto joint = ctx.head.find(need);
    if (!joint) throw std::invalid_argument("the " + choice.type + " controller needs " + need.describe());
    resolved.needed.push_back(*joint);
  }
  return detail::controllers().make(choice, resolved);
}

std::vector<JointNeed> controller_needs(const ComponentChoice& choice) {
  return detail::controllers().traits_of(choice).needs(choice.options);
}

bool controller_wants_disparity(const ComponentChoice& choice) {
  return detail::controllers().traits_of(choice).wants_disparity(choice.options);
}

CommandMode controller_mode(const ComponentChoice& choice) {
  return detail::controllers().traits_of(choice).command_mode(choice.options);
}

std::vector<JointName> controller_joints(const ComponentChoice& choice, const HeadSpec& head) {
  std::vector<JointName> joints = detail::controllers().traits_of(choice).named_joints(choice.options);
  for (const JointNeed& need : controller_needs(choice))
    if (auto j = head.find(need)) joints.push_back(*j);
  return joints;
}

StimulusSpec make_stimulus(const ComponentChoice& stimulus, const DistractorSpec& distractor) {
  return detail::stimuli().make(stimulus, distractor);
}

namespace {

template <class R>
void describe(std::string& out, const char* kind, const R& registry) {
  out += std::string(kind) + ":\n";
  for (const auto& name : registry.names()) {
    const auto& e = registry.at(name);
    YAML::Emitter y;
    y.SetDoublePrecision(6);
    y << YAML::Flow << YAML::BeginMap;
    e.write_keys(y, e.defaults());
    y << YAML::EndMap;
    out += "  " + name + ": " + e.summary + "\n    " + y.c_str() + "\n";
  }
}

}  // namespace

const std::vector<std::string>& component_kinds() {
  static const std::vector<std::string> kinds{"trackers", "controllers", "stimuli", "actuators", "backends", "cameras"};
  return kinds;
}

std::string describe_components(const std::string& kind) {
  std::string out;
  const bool all = kind.empty();
  if (all || kind == "trackers") describe(out, "trackers (scenario: tracker)", detail::trackers());
  if (all || kind == "controllers") describe(out, "controllers (scenario: controller)", detail::controllers());
  if (all || kind == "stimuli") describe(out, "stimuli (scenario: stimulus)", detail::stimuli());
  if (all || kind == "actuators")
    describe(out, "actuator models (head.yaml: joints.NAME.actuator.model)", detail::actuator_models());
  if (all || kind == "backends") {
    out += "actuator backends (rig: actuators.type):\n";
    for (const auto& b : detail::actuator_backends()) out += "  " + b.name + ": " + b.summary + "\n";
  }
  if (all || kind == "cameras") {
    out += "camera sources (rig: cameras.type):\n";
    for (const auto& c : detail::camera_sources())
      out += "  " + c.name + ": " + c.summary + (c.list_key.empty() ? "" : " {" + c.list_key + ": [...]}") + "\n";
  }
  if (out.empty()) {
    std::string known;
    for (const auto& k : component_kinds()) known += (known.empty() ? "" : ", ") + k;
    throw std::invalid_argument("no component kind '" + kind + "' (known: " + known + ")");
  }
  return out;
}

std::vector<std::string> controller_notes(const ComponentChoice& choice, const HeadSpec& head, double latency,
                                          double frame_period) {
  return detail::controllers().traits_of(choice).notes(choice.options, head, latency, frame_period);
}

std::vector<std::unique_ptr<JointDrive>> make_drives(const HeadSpec& head, const World& world) {
  std::vector<std::unique_ptr<JointDrive>> drives;
  for (size_t i = 0; i < head.joints.size(); ++i) {
    const JointSpec& j = head.joints[i];
    const int a = world.actuator_id(j.name);
    if (a < 0) throw std::invalid_argument("the head's MJCF has no actuator named " + j.name);
    const DriveContext ctx{.joint = j.name,
                           .lower = j.lower,
                           .upper = j.upper,
                           .q0 = world.joint_position(j.name),
                           .kv_over_kp = kv_over_kp_of(world.model(), a),
                           .t0 = world.time(),
                           .index = i,
                           .count = head.joints.size()};
    drives.push_back(detail::actuator_models().make({j.actuator, j.actuator_options, 0}, ctx));
  }
  return drives;
}

}  // namespace gazelab
