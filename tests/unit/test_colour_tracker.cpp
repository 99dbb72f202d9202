// The Babybot colour tracker on synthetic scenes: a saturated disk passing back and forth over a textured background
// (Fig. 6) is bootstrapped from motion and then tracked to within 3 px; object and background histograms are told
// apart; the centroid survives the log-polar 0 / 2 pi seam. Twins: a moving head never lets it start; eq. 4 as printed
// cannot tell a saturated object from a desaturated background of its hue; a colourless disk does not start.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "gazelab/vision/colour_tracker.hpp"

namespace gazelab {
namespace {

constexpr int kSize = 256;
constexpr double kCentre = (kSize - 1) / 2.0;
constexpr double kPi = std::numbers::pi;

// The test's own reading of eqs. 3 and HSI saturation, for the bins the scene's colours fall in.
struct Bin {
  int hue = 0, sat = 0;
  bool operator==(const Bin&) const = default;
};
Bin bin_of(const cv::Vec3d& rgb, bool printed, int hue_bins = 14, int sat_bins = 10) {
  const double r = rgb[0], g = rgb[1], b = rgb[2];
  double h = std::atan2(std::sqrt(3.0) * (g - b), (r - g) + (r - b)) * 180.0 / kPi;
  if (h < 0) h += 360.0;
  const double m = std::min({r, g, b}), sum = r + g + b;
  const double s = printed ? 1.0 - m / sum : 1.0 - 3.0 * m / sum;
  return {std::min(hue_bins - 1, int(h / 360.0 * hue_bins)), std::min(sat_bins - 1, int(s * sat_bins))};
}

cv::Scalar bgr(const cv::Vec3d& rgb) { return {rgb[2], rgb[1], rgb[0]}; }

// Blobs of the given colours (RGB) at random, smoothed: a textured, many-coloured background.
cv::Mat blob_background(const std::vector<cv::Vec3d>& colours, uint64_t seed) {
  cv::RNG rng(seed);
  cv::Mat coarse(16, 16, CV_8UC3);
  for (int y = 0; y < coarse.rows; ++y)
    for (int x = 0; x < coarse.cols; ++x) {
      const cv::Vec3d c = colours[rng.uniform(0, int(colours.size()))] * rng.uniform(0.6, 1.0);
      coarse.at<cv::Vec3b>(y, x) =
          cv::Vec3b(cv::saturate_cast<uchar>(c[2]), cv::saturate_cast<uchar>(c[1]), cv::saturate_cast<uchar>(c[0]));
    }
  cv::Mat out;
  cv::resize(coarse, out, cv::Size(kSize, kSize), 0, 0, cv::INTER_LINEAR);
  return out;
}

// One colour at intensities 0.6..1 in blobs: texture without a second hue or saturation.
cv::Mat shaded_background(const cv::Vec3d& rgb, uint64_t seed) { return blob_background({rgb}, seed); }

// Back and forth along x (Fig. 6): 26 passes would be the paper's; a period of 50 frames (2 s at 25 Hz).
Eigen::Vector2d sweep(int k) { return {kCentre + 50.0 * std::sin(2.0 * kPi * k / 50.0), kCentre + 12.0}; }

struct Scene {
  explicit Scene(cv::Mat bg = {}, std::function<Eigen::Vector2d(int)> p = sweep)
      : background(std::move(bg)), path(std::move(p)) {}
  cv::Mat background;
  cv::Vec3d disk_rgb{255, 150, 0};  // saturated orange
  double radius = 16.0;
  std::function<Eigen::Vector2d(int)> path;  // disk centre at frame k
  cv::RNG noise{7};

  Frame render(int k) {
    Frame f;
    f.t = k / 25.0;
    f.image = background.clone();
    const Eigen::Vector2d c = path(k);
    constexpr int shift = 4;  // sub-pixel centre: coordinates in 1/16 px
    cv::circle(f.image, cv::Point(cvRound(c.x() * 16), cvRound(c.y() * 16)), cvRound(radius * 16), bgr(disk_rgb),
               cv::FILLED, cv::LINE_AA, shift);
    cv::Mat n(f.image.size(), CV_16SC3);
    noise.fill(n, cv::RNG::NORMAL, 0.0, 2.0);  // sensor noise, well under the motion threshold
    cv::Mat img16;
    f.image.convertTo(img16, CV_16SC3);
    img16 += n;
    img16.convertTo(f.image, CV_8UC3);
    GroundTruth truth;
    truth.pixel = c;
    truth.radius_px = radius;
    truth.in_view = true;
    f.truth = truth;
    return f;
  }
};

const std::vector<cv::Vec3d> kCoolColours{{40, 80, 200}, {60, 160, 70}, {120, 60, 170}, {90, 150, 160}, {70, 70, 80}};

struct Outcome {
  int started = -1;  // first frame with a valid target
  int valid = 0, close = 0, evaluated = 0;
};

Outcome play(ColourTracker& tracker, Scene& scene, int frames, double tolerance = 3.0,
             const std::function<void(int, const Target&, const Frame&)>& each = {}) {
  Outcome r;
  for (int k = 0; k < frames; ++k) {
    const Frame f = scene.render(k);
    const Target t = tracker.track(f);
    if (t.valid && r.started < 0) r.started = k;
    if (tracker.state() == ColourTracker::tracking) {
      ++r.evaluated;
      r.valid += t.valid;
      r.close += t.valid && (t.pixel - f.truth->pixel).norm() <= tolerance;
    }
    if (each) each(k, t, f);
  }
  return r;
}

TEST(ColourTracker, BootstrapsFromMotionAndTracksTheDisk) {
  Scene scene(blob_background(kCoolColours, 1));
  ColourTracker tracker;
  const Outcome r = play(tracker, scene, 200);
  ASSERT_GE(r.started, 0) << "never started";
  EXPECT_LT(r.started, 50);
  ASSERT_GT(r.evaluated, 100);
  EXPECT_GE(r.close, 0.9 * r.evaluated) << r.close << " of " << r.evaluated << " frames within 3 px";
  // The diagnostics name what the accessors hold.
  const auto names = tracker.diagnostic_names();
  const auto values = tracker.diagnostics();
  ASSERT_EQ(names, (std::vector<std::string>{"colour_distance", "colour_pixels", "colour_state"}));
  EXPECT_DOUBLE_EQ(values[0], tracker.distance());
  EXPECT_GE(values[1], tracker.options().min_pixels);
  EXPECT_EQ(values[2], 1.0);
  // The last segmentation, shown in Cartesian view, lies on the disk (its rim cells blend with the background).
  const cv::Mat shown = tracker.sampler()->to_cartesian(tracker.segmented());
  ASSERT_EQ(shown.size(), cv::Size(kSize, kSize));
  const Eigen::Vector2d last = sweep(199);
  int on = 0, off = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x)
      if (shown.at<uchar>(y, x)) ((Eigen::Vector2d(x, y) - last).norm() <= scene.radius + 1.0 ? on : off)++;
  EXPECT_GT(on, 0.5 * kPi * scene.radius * scene.radius);
  EXPECT_EQ(off, 0);
}

TEST(ColourTracker, ObjectAndBackgroundHistogramsAreToldApart) {
  Scene scene(blob_background(kCoolColours, 2));
  ColourTracker tracker;
  play(tracker, scene, 80);
  ASSERT_EQ(tracker.state(), ColourTracker::tracking);
  const cv::Mat& o = tracker.object_histogram();
  const cv::Mat& b = tracker.background_histogram();
  ASSERT_EQ(o.type(), CV_32F);
  ASSERT_EQ(o.size(), cv::Size(10, 14));  // hue rows, saturation columns
  EXPECT_NEAR(cv::sum(o)[0], 1.0, 1e-4);
  EXPECT_NEAR(cv::sum(b)[0], 1.0, 1e-4);
  EXPECT_GE(tracker.distance(), tracker.options().start_distance);
  // The object model peaks at the disk's colour, which the background hardly holds.
  cv::Point peak;
  cv::minMaxLoc(o, nullptr, nullptr, nullptr, &peak);
  const Bin disk = bin_of(scene.disk_rgb, false);
  EXPECT_EQ(peak, cv::Point(disk.sat, disk.hue));
  EXPECT_LT(b.at<float>(disk.hue, disk.sat), 0.1);
}

TEST(ColourTracker, CentroidSurvivesTheSectorSeam) {
  // The disk passes up and down through angle 0, right of the centre, where sectors 0 and N-1 meet.
  Scene scene(blob_background(kCoolColours, 3));
  scene.path = [](int k) { return Eigen::Vector2d(kCentre + 45.0, kCentre + 35.0 * std::sin(2.0 * kPi * k / 40.0)); };
  ColourTracker tracker;
  int seam_frames = 0, seam_close = 0, naive_off = 0;
  play(tracker, scene, 160, 3.0, [&](int, const Target& t, const Frame& f) {
    if (!t.valid || std::abs(f.truth->pixel.y() - kCentre) > 0.5 * scene.radius) return;
    ++seam_frames;
    seam_close += (t.pixel - f.truth->pixel).norm() <= 3.0;
    // Twin: the centroid from averaged ring radius and sector angle, as a naive log-polar centroid would take it.
    const LogPolarSampler& lp = *tracker.sampler();
    double sector = 0.0, rho = 0.0;
    int n = 0;
    for (int r = 0; r < lp.rings(); ++r)
      for (int s = 0; s < lp.sectors(); ++s)
        if (tracker.segmented().at<uchar>(r, s)) {
          sector += s;
          rho += (lp.cell_centre(r, s) - lp.centre()).norm();
          ++n;
        }
    const double theta = 2.0 * kPi * (sector / n + 0.5) / lp.sectors();
    const Eigen::Vector2d naive = lp.centre() + rho / n * Eigen::Vector2d(std::cos(theta), std::sin(theta));
    naive_off += (naive - f.truth->pixel).norm() > 3.0 * scene.radius;
  });
  ASSERT_GE(seam_frames, 10);
  EXPECT_GE(seam_close, 0.9 * seam_frames) << seam_close << " of " << seam_frames;
  EXPECT_GE(naive_off, 0.9 * seam_frames) << "the naive angle average should land far off at the seam";
}

TEST(ColourTracker, NeverStartsWhileTheHeadMoves) {
  Scene scene(blob_background(kCoolColours, 4));
  ColourTracker tracker;
  tracker.set_head_still(false);
  const Outcome r = play(tracker, scene, 150);
  EXPECT_EQ(r.started, -1);
  EXPECT_EQ(tracker.state(), ColourTracker::bootstrapping);
  EXPECT_EQ(tracker.diagnostics()[2], 0.0);
  // The same scene with the head still does start.
  ColourTracker still;
  EXPECT_GE(play(still, scene, 150).started, 0);
}

TEST(ColourTracker, PrintedSaturationCannotSeparateADesaturatedBackgroundOfTheSameHue) {
  // The background: the disk's orange mixed with grey to HSI saturation ~0.55 (same hue), shaded in intensity.
  Scene scene;
  const double t = 0.463;
  const cv::Vec3d dull = (1.0 - t) * scene.disk_rgb + t * cv::Vec3d(128, 128, 128);
  scene.background = shaded_background(dull, 5);
  // The premise, from the colours: HSI puts them 4 saturation bins apart, with room for the blends of the disk's rim
  // between; eq. 4 as printed, S_printed = (2 + S_hsi) / 3, squeezes the gap to adjacent bins, and the background the
  // disk uncovers (about half its moving pixels) joins the object's region.
  const Bin disk_hsi = bin_of(scene.disk_rgb, false), dull_hsi = bin_of(dull, false);
  const Bin disk_printed = bin_of(scene.disk_rgb, true), dull_printed = bin_of(dull, true);
  ASSERT_EQ(disk_hsi.hue, dull_hsi.hue);
  ASSERT_GE(disk_hsi.sat - dull_hsi.sat, 4);
  ASSERT_EQ(disk_printed.sat - dull_printed.sat, 1);
  ASSERT_NEAR(
      ColourTracker::saturation_of(cv::Vec3b(cv::saturate_cast<uchar>(dull[2]), cv::saturate_cast<uchar>(dull[1]),
                                             cv::saturate_cast<uchar>(dull[0])),
                                   ColourTrackerOptions::hsi),
      0.55, 0.01);

  ColourTracker hsi;
  const Outcome good = play(hsi, scene, 150);
  EXPECT_GE(good.started, 0);
  EXPECT_GE(hsi.distance(), hsi.options().start_distance);
  EXPECT_GE(good.close, 0.9 * good.evaluated);

  ColourTrackerOptions o;
  o.saturation = ColourTrackerOptions::printed;
  o.min_contrast = 0.0;  // the distance alone keeps it off
  ColourTracker printed(o);
  scene.noise = cv::RNG(7);
  const Outcome bad = play(printed, scene, 150);
  EXPECT_EQ(bad.started, -1);
  EXPECT_LT(printed.distance(), o.start_distance);
  // Eq. 4 as printed spans only [2/3, 1]: every pixel sits in the top saturation bins.
  const cv::Mat& b = printed.background_histogram();
  EXPECT_NEAR(cv::sum(b.colRange(6, 10))[0], 1.0, 1e-4);
}

TEST(ColourTracker, AColourlessDiskDoesNotStart) {
  Scene scene(blob_background(kCoolColours, 6));
  scene.disk_rgb = {128, 128, 128};
  scene.path = sweep;
  ColourTracker tracker;
  const Outcome r = play(tracker, scene, 150);
  EXPECT_EQ(r.started, -1);
  EXPECT_EQ(tracker.state(), ColourTracker::bootstrapping);
  // Twin: without the contrast gate, the Bhattacharyya test alone passes on the background colours the disk
  // uncovers, and the tracker starts on them.
  ColourTrackerOptions o;
  o.min_contrast = 0.0;
  ColourTracker ungated(o);
  scene.noise = cv::RNG(7);
  EXPECT_GE(play(ungated, scene, 150).started, 0);
}

TEST(ColourTracker, ForgetsALostObjectAndBootstrapsAgain) {
  Scene scene(blob_background(kCoolColours, 8));
  ColourTracker tracker;
  play(tracker, scene, 60);
  ASSERT_EQ(tracker.state(), ColourTracker::tracking);
  // The disk leaves the view: no target, and after lost_frames the tracker bootstraps again.
  scene.path = [](int) { return Eigen::Vector2d(-100.0, -100.0); };
  const Outcome gone = play(tracker, scene, tracker.options().lost_frames);
  EXPECT_EQ(gone.valid, 0);
  EXPECT_EQ(tracker.state(), ColourTracker::bootstrapping);
  EXPECT_EQ(tracker.diagnostics()[2], 0.0);
}

// "Temporarily labeled as uninteresting": a large green disk near the centre that moves fast and blinks (there for 48
// frames, gone for 12) and a smaller orange disk that keeps moving. The first guess is the green one, the larger share
// of what moves; each time it vanishes the guess fails, and it is back before the next bootstrap has decided.
// Returns the share of frames 150-400 on which the tracker follows the orange disk. (Under the options' default start
// rules, best's: with the paper preset's none, the bootstrap after a reset starts on the background uncovered around
// the disks, aside or not.)
double share_on_the_steady_disk(int uninteresting_frames) {
  Scene scene(blob_background(kCoolColours, 3));
  scene.radius = 14.0;
  scene.path = [](int k) { return Eigen::Vector2d(kCentre + 50.0 * std::sin(2.0 * kPi * k / 50.0), kCentre + 45.0); };
  ColourTrackerOptions o;
  o.lost_frames = 10;
  o.uninteresting_frames = uninteresting_frames;
  ColourTracker tracker(o);
  int on = 0, frames = 0;
  for (int k = 0; k < 400; ++k) {
    Frame f = scene.render(k);
    if (k % 60 < 48) {
      const cv::Point c(cvRound(kCentre + 40.0 * std::cos(2.0 * kPi * k / 20.0)), cvRound(kCentre - 15.0));
      cv::circle(f.image, c, 26, bgr({40, 200, 60}), cv::FILLED, cv::LINE_AA);
    }
    const Target t = tracker.track(f);
    if (k < 150) continue;
    ++frames;
    on += t.valid && (t.pixel - f.truth->pixel).norm() <= 4.0;
  }
  return static_cast<double>(on) / frames;
}

TEST(ColourTracker, AGuessThatFailsIsSetAsideAndTheBootstrapLooksElsewhere) {
  EXPECT_GE(share_on_the_steady_disk(ColourTrackerOptions{}.uninteresting_frames), 0.8);
}

TEST(ColourTracker, WithoutSettingAFailedGuessAsideItIsGuessedAgain) {
  // The twin: every bootstrap after a failure takes the blinking disk again.
  EXPECT_LT(share_on_the_steady_disk(0), 0.8);
}

TEST(ColourTracker, CartesianModeTracksToo) {
  Scene scene(blob_background(kCoolColours, 1));
  ColourTrackerOptions o;
  o.logpolar = false;
  ColourTracker tracker(o);
  // A working pixel is 4 frame pixels across: within 4 px.
  const Outcome r = play(tracker, scene, 200, 4.0);
  ASSERT_GE(r.started, 0);
  EXPECT_EQ(tracker.sampler(), nullptr);
  EXPECT_EQ(tracker.segmented().size(), cv::Size(64, 64));
  EXPECT_GE(r.close, 0.9 * r.evaluated) << r.close << " of " << r.evaluated;
}

}  // namespace
}  // namespace gazelab
