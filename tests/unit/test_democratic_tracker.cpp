// Democratic Integration on synthetic frames with known answers: a disc of the colour prior's colour on a grey
// field, moved and then held still, at the tracking resolution and at four times it; the motion cue's extent; the
// shape template taken on the disc; a disc creeping slower than the paper's difference image sees; a camera that
// turns and stops (the prediction in the world); a larger disc crossing in front (the occlusion hold).

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "gazelab/core/units.hpp"
#include "gazelab/vision/democratic_tracker.hpp"

namespace gazelab {
namespace {

// A colour as BGR: by default the prior's (the ColorChecker's yellow green).
cv::Scalar bgr_of(const cv::Vec3d& rgb = ColorPrior{}.rgb) { return {rgb[2], rgb[1], rgb[0]}; }

// A width x height frame: mid-grey with a darker checker (so that the shape cue has texture to tell apart), and
// a disc of the prior's colour (or rgb) of radius r at centre c, drawn with 4 bits of sub-pixel precision.
Frame disc_frame(int width, int height, cv::Point2d c, double r, double t, const cv::Vec3d& rgb = ColorPrior{}.rgb) {
  Frame f;
  f.t = t;
  f.image = cv::Mat(height, width, CV_8UC3, cv::Scalar(128, 128, 128));
  const int cell = width / 10;
  for (int y = 0; y < height; y += cell)
    for (int x = (y / cell) % 2 * cell; x < width; x += 2 * cell)
      cv::rectangle(f.image, cv::Rect(x, y, cell, cell), cv::Scalar(100, 100, 100), cv::FILLED);
  constexpr int kShift = 4;
  cv::circle(f.image, cv::Point(cvRound(c.x * (1 << kShift)), cvRound(c.y * (1 << kShift))), cvRound(r * (1 << kShift)),
             bgr_of(rgb), cv::FILLED, cv::LINE_AA, kShift);
  f.K = Intrinsics::from_fovy(width, height, 1.0);
  return f;
}

struct Track {
  std::vector<Target> moving;  // while the disc moves
  std::vector<Target> still;   // after it stops
};

// The disc moves right at 2 px a frame (tracking pixels) for 20 frames, then stays where it stopped for 30.
Track move_then_hold(DemocraticTracker& di, int scale, cv::Point2d start, cv::Point2d* stop) {
  const int w = 160 * scale, h = 120 * scale;
  Track run;
  cv::Point2d c = start * scale;
  double t = 0;
  for (int k = 0; k < 20; ++k, t += 1.0 / 30) {
    run.moving.push_back(di.track(disc_frame(w, h, c, 5.0 * scale, t)));
    c.x += 2.0 * scale;
  }
  c.x -= 2.0 * scale;
  *stop = c;
  for (int k = 0; k < 30; ++k, t += 1.0 / 30) run.still.push_back(di.track(disc_frame(w, h, c, 5.0 * scale, t)));
  return run;
}

double error(const Target& t, cv::Point2d c) { return std::hypot(t.pixel.x() - c.x, t.pixel.y() - c.y); }

}  // namespace

// Held still, the colour and shape cues are plateaus as wide as the disc: the estimate is their centre, to a
// fraction of a pixel. (The bare argmax of a plateau is its first pixel in raster order, about a radius off:
// 4-5 px here.)
TEST(DemocraticTracker, AStillDiscIsEstimatedAtItsCentre) {
  DemocraticTracker di;
  cv::Point2d stop;
  const Track run = move_then_hold(di, 1, {40.25, 60.5}, &stop);
  for (const Target& t : run.still) ASSERT_TRUE(t.valid);
  for (size_t k = 10; k < run.still.size(); ++k) EXPECT_LT(error(run.still[k], stop), 0.5) << "still frame " << k;
}

// The twin, the paper's eq. 2 as printed (estimate: argmax): on the same still frames the maximum is the plateau's
// first pixel, over 2 px off the centre on most of them (or the disc is lost once it stops).
TEST(DemocraticTracker, TheBareArgmaxOfAStillDiscIsOffItsCentre) {
  DemocraticOptions o;
  o.estimate = DemocraticOptions::Estimate::argmax;
  DemocraticTracker di(o);
  cv::Point2d stop;
  const Track run = move_then_hold(di, 1, {40.25, 60.5}, &stop);
  int off = 0;
  for (size_t k = 10; k < run.still.size(); ++k) off += !run.still[k].valid || error(run.still[k], stop) > 2.0;
  EXPECT_GE(off, 0.8 * (run.still.size() - 10));
}

// While it moves, the motion cue finds it from the first difference on, and the estimate stays on the disc.
TEST(DemocraticTracker, AMovingDiscIsFoundByMotionAndHeldOnTheDisc) {
  DemocraticTracker di;
  cv::Point2d stop;
  const Track run = move_then_hold(di, 1, {40.25, 60.5}, &stop);
  EXPECT_FALSE(run.moving[0].valid) << "no motion before a second frame";
  cv::Point2d c(40.25, 60.5);
  for (size_t k = 1; k < run.moving.size(); ++k) {
    c.x += 2.0;
    ASSERT_TRUE(run.moving[k].valid) << "frame " << k;
    EXPECT_LT(error(run.moving[k], c), 5.0) << "frame " << k << ": within the disc's radius";
  }
}

// The twin: with the colour, shape and prediction cues switched off the tracker has motion alone, and a disc that
// stops is lost (no motion, nothing above the threshold): what the other cues hold in the test above.
TEST(DemocraticTracker, MotionAloneLosesADiscThatStops) {
  DemocraticOptions o;
  o.disabled = {false, true, true, true};
  DemocraticTracker di(o);
  cv::Point2d stop;
  const Track run = move_then_hold(di, 1, {40.25, 60.5}, &stop);
  int held = 0;
  for (size_t k = 10; k < run.still.size(); ++k) held += run.still[k].valid && error(run.still[k], stop) < 0.5;
  EXPECT_EQ(held, 0);
}

// At four times the tracking resolution (640x480 frames, tracked at 160x120) the estimate comes back in the frame's
// pixels: the same disc, four times as large and as far, within 4 x 0.5 px.
TEST(DemocraticTracker, FullResolutionFramesAreAnsweredInTheirOwnPixels) {
  DemocraticTracker di;
  cv::Point2d stop;
  const Track run = move_then_hold(di, 4, {40.25, 60.5}, &stop);
  for (size_t k = 10; k < run.still.size(); ++k) {
    ASSERT_TRUE(run.still[k].valid);
    EXPECT_LT(error(run.still[k], stop), 2.0) << "still frame " << k << " at (" << run.still[k].pixel.x() << ", "
                                              << run.still[k].pixel.y() << ") for " << stop;
  }
}

// The motion cue: a square of 10 px moved 3 px to the right lights the two 3 x 10 strips it left and entered
// (60 px), spread by the 5 x 5 blur; nothing elsewhere.
TEST(DemocraticTracker, MotionCueCoversWhatMovedAndNothingElse) {
  DemocraticTracker di;
  auto frame = [](int x) {
    Frame f;
    f.image = cv::Mat(120, 160, CV_8UC3, cv::Scalar(128, 128, 128));
    cv::rectangle(f.image, cv::Rect(x, 50, 10, 10), cv::Scalar(30, 30, 30), cv::FILLED);
    return f;
  };
  di.track(frame(60));
  di.track(frame(63));
  const cv::Mat& m = di.saliency(DemocraticTracker::motion);
  const cv::Rect strips(60 - 2, 50 - 2, 16 + 4, 10 + 4);  // the strips' box and the blur's reach
  double inside = 0, outside = 0;
  for (int r = 0; r < m.rows; ++r)
    for (int c = 0; c < m.cols; ++c) (strips.contains({c, r}) ? inside : outside) += m.at<float>(r, c);
  EXPECT_NEAR(inside, 60.0, 6.0) << "the blur keeps the sum: 2 strips of 3 x 10";
  EXPECT_EQ(outside, 0.0);
}

// The shape cue: once the disc has been held, the template is the disc's patch, and its map peaks on the disc
// rather than on the checker around it.
TEST(DemocraticTracker, ShapeTemplateIsTakenOnTheTargetAndFindsIt) {
  DemocraticTracker di;
  cv::Point2d stop;
  move_then_hold(di, 1, {40.25, 60.5}, &stop);
  cv::Point at;
  cv::minMaxLoc(di.saliency(DemocraticTracker::shape), nullptr, nullptr, nullptr, &at);
  EXPECT_LE(std::hypot(at.x - stop.x, at.y - stop.y), 1.0) << "peak at " << at << " for " << stop;
  EXPECT_GT(di.reliability(DemocraticTracker::shape), 0.1) << "the shape cue earned a say";
}

// The twin, the paper's eq. 5 from the arbitrary first template (shape_start: blend): after the same 50 frames the
// template is still part the image centre's, and the shape cue has not earned the say it earns above.
TEST(DemocraticTracker, ABlendedInTemplateHasNotYetFoundTheDisc) {
  DemocraticOptions o;
  o.shape_start = DemocraticOptions::ShapeStart::blend;
  DemocraticTracker di(o);
  cv::Point2d stop;
  move_then_hold(di, 1, {40.25, 60.5}, &stop);
  cv::Point at;
  cv::minMaxLoc(di.saliency(DemocraticTracker::shape), nullptr, nullptr, nullptr, &at);
  EXPECT_FALSE(std::hypot(at.x - stop.x, at.y - stop.y) <= 1.0 && di.reliability(DemocraticTracker::shape) > 0.1)
      << "peak at " << at << " for " << stop << ", reliability " << di.reliability(DemocraticTracker::shape);
}

namespace {

// Mean read-out error, in tracking pixels, over the moving frames from the fifth on (the disc has been found by
// then), the frames `scale` times the tracking resolution.
double moving_error(const DemocraticOptions& o, int scale = 1) {
  DemocraticTracker di(o);
  cv::Point2d stop;
  const Track run = move_then_hold(di, scale, {40.25, 60.5}, &stop);
  double sum = 0;
  for (size_t k = 5; k < run.moving.size(); ++k) {
    EXPECT_TRUE(run.moving[k].valid) << "frame " << k;
    sum += error(run.moving[k], cv::Point2d(40.25 + 2.0 * k, 60.5) * scale) / scale;
  }
  return sum / (run.moving.size() - 5);
}

}  // namespace

// The sub-pixel read-out (the best preset): while the disc moves the result map's peak trails it by a pixel or
// more (the motion cue is strongest where it was), and the reported target is the colour region's centroid,
// within a fifth of a pixel of the drawn centre. The twin, eq. 2's estimate read out as it is, trails.
TEST(DemocraticTracker, TheSubpixelReadOutDoesNotTrailAMovingDisc) {
  DemocraticOptions o;
  o.subpixel = true;
  EXPECT_LT(moving_error(o), 0.2);
  o.subpixel = false;
  EXPECT_GT(moving_error(o), 1.0);
}

// The same at four times the tracking resolution: the read-out runs on the frame's own pixels.
TEST(DemocraticTracker, TheSubpixelReadOutRunsOnTheFramesOwnPixels) {
  DemocraticOptions o;
  o.subpixel = true;
  EXPECT_LT(moving_error(o, 4), 0.2);
  o.subpixel = false;
  EXPECT_GT(moving_error(o, 4), 1.0);
}

namespace {

// The disc held still (as in move_then_hold), then a second disc of its colour comes to touch it on its right for
// 10 frames: the worst read-out error on those frames.
double touched_error(const DemocraticOptions& o) {
  DemocraticTracker di(o);
  cv::Point2d stop;
  const Track run = move_then_hold(di, 1, {40.25, 60.5}, &stop);
  EXPECT_LT(error(run.still.back(), stop), 0.2);
  double worst = 0;
  for (int k = 0; k < 10; ++k) {
    Frame f = disc_frame(160, 120, stop, 5.0, 2.0 + k / 30.0);
    cv::circle(f.image, cv::Point(cvRound(stop.x + 10), cvRound(stop.y)), 5, bgr_of(), cv::FILLED, cv::LINE_AA);
    const Target t = di.track(f);
    EXPECT_TRUE(t.valid) << "frame " << k;
    worst = std::max(worst, error(t, stop));
  }
  return worst;
}

}  // namespace

// A region of the target's colour that suddenly grows has merged with something else of that colour: the read-out
// keeps its last offset from eq. 2's estimate instead of the merged centroid, and stays within half a pixel. The
// twin accepts any growth (refine_growth 100) and reads out the pair's centroid, pixels off.
TEST(DemocraticTracker, TheSubpixelReadOutSetsAsideARegionThatMerged) {
  DemocraticOptions o;
  o.subpixel = true;
  EXPECT_LT(touched_error(o), 0.5);
  o.refine_growth = 100.0;
  EXPECT_GT(touched_error(o), 2.0);
}

}  // namespace gazelab

namespace gazelab {
namespace {

// A disc creeping right at `speed` px a frame for 45 frames: how many frames from the 10th on have it found
// (within its 5 px radius). The disc is a bright yellow green (Y 204, 76-104 grey levels over the field), not the
// prior but the colour model set to it, so that the motion cue's threshold and not the contrast decides.
const cv::Vec3d kBrightDisc(204, 230, 70);

int found_creeping(DemocraticOptions o, double speed) {
  o.color.rgb = kBrightDisc;
  DemocraticTracker di(o);
  cv::Point2d c(60.25, 60.5);
  int found = 0;
  for (int k = 0; k < 45; ++k, c.x += speed) {
    const Target t = di.track(disc_frame(160, 120, c, 5.0, k / 30.0, o.color.rgb));
    if (k >= 10) found += t.valid && error(t, c) < 5.0;
  }
  return found;
}

// A disc creeping a fifth of a pixel a frame changes its edge pixels by a fifth of its contrast with the field
// between consecutive frames, near the motion cue's threshold (15 grey levels): the paper's difference image
// (motion_interval 1) is a sparse sliver, which once blurred does not lift colour (0.45 alone) over T, and the disc
// is never found. Differenced over 3 frames (0.6 px) the edges light up, motion and colour agree, and it is found
// on every frame from the 10th.
TEST(DemocraticTracker, ADiscCreepingAFifthOfAPixelAFrameIsFoundOverThreeFrames) {
  DemocraticOptions o;
  o.motion_interval = 3;
  EXPECT_EQ(found_creeping(o, 0.2), 35);
}

TEST(DemocraticTracker, ConsecutiveFramesMissADiscCreepingAFifthOfAPixelAFrame) {
  EXPECT_EQ(found_creeping(DemocraticOptions{}, 0.2), 0);
}

}  // namespace
}  // namespace gazelab

namespace gazelab {
namespace {

// The camera turned by yaw (rad) about its own y axis (down), in the convention of CameraPose (columns: its axes).
CameraPose turned(double yaw) {
  CameraPose p;
  p.rotation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return p;
}

// A disc fixed in the world, seen by a camera that turns 1.5 deg a frame for 15 frames (the disc sweeps about 2.9
// px a frame across the image) and then stops: where the prediction cue puts the disc on the first frame after the
// stop, against where it is.
double prediction_error_at_the_stop(const DemocraticOptions& o) {
  DemocraticTracker di(o);
  const Intrinsics K = Intrinsics::from_fovy(160, 120, 1.0);
  const Eigen::Vector3d disc = K.ray({110.0, 60.5}).normalized();  // its direction at yaw 0
  const double step = deg2rad(1.5);
  cv::Point2d at;
  for (int k = 0; k <= 15; ++k) {
    const CameraPose pose = turned(std::min(k, 14) * step);  // frames 14 and 15 at the same pose
    const Eigen::Vector2d c = K.project(pose.rotation.transpose() * disc);
    Frame f = disc_frame(160, 120, {c.x(), c.y()}, 5.0, k / 30.0);
    f.pose = pose;
    const Target t = di.track(f);
    EXPECT_TRUE(k == 0 || t.valid) << "frame " << k;
    at = {c.x(), c.y()};
  }
  cv::Point peak;
  cv::minMaxLoc(di.saliency(DemocraticTracker::prediction), nullptr, nullptr, nullptr, &peak);
  return std::hypot(peak.x - at.x, peak.y - at.y);
}

}  // namespace

// world_prediction (the best preset): the last two estimates are directions through the camera's pose at their
// frames, so a disc still in the world is predicted where it is when the camera stops, within a pixel. The twin,
// eq. 14 in the image, predicts the disc sweeping on as the camera did (about 3 px past it).
TEST(DemocraticTracker, TheWorldPredictionSeesTheCameraStop) {
  DemocraticOptions o;
  o.disabled = {true, false, true, true};
  o.initial_reliability = {0.0, 1.0, 0.0, 0.0};
  o.world_prediction = true;
  EXPECT_LT(prediction_error_at_the_stop(o), 1.0);
  o.world_prediction = false;
  EXPECT_GT(prediction_error_at_the_stop(o), 2.0);
}

}  // namespace gazelab

namespace gazelab {
namespace {

// A disc moving right at 2 px a frame for 20 frames (found by motion, as in move_then_hold), then drifting on at
// 0.3 px a frame, the camera still; from frame 50 a larger disc of its colour (radius 8 against 5, as the
// distractor is nearer than the face) comes from the right at 2 px a frame, passes over it (frames 70-82) and leaves
// on its left. The worst error from the first disc's centre from frame 50 on (1e9 for a frame without an estimate).
double crossing_error(const DemocraticOptions& o) {
  DemocraticTracker di(o);
  const CameraPose still;
  cv::Point2d a(30.25, 60.5), b(140.25, 61.5);
  double worst = 0;
  for (int k = 0; k < 120; ++k) {
    Frame f = disc_frame(160, 120, a, 5.0, k / 30.0);
    if (k >= 50) {
      cv::circle(f.image, cv::Point(cvRound(b.x * 16), cvRound(b.y * 16)), 8 * 16, bgr_of(), cv::FILLED, cv::LINE_AA,
                 4);
      b.x -= 2.0;
    }
    f.pose = still;
    const Target t = di.track(f);
    if (k >= 50) worst = std::max(worst, t.valid ? error(t, a) : 1e9);
    a.x += k < 20 ? 2.0 : 0.3;
  }
  return worst;
}

}  // namespace

// occlusion_hold (the best preset): while the larger disc covers the first, the colour region has grown past
// refine_growth, and the estimate coasts on the first disc's direction at its rate before (0.3 px a frame): within
// half a pixel of it throughout, and DI's models, not adapted meanwhile, are still the first disc's when it comes
// out. The twin, without the hold: eq. 2's maximum rides the larger disc, DI learns it and follows it away.
TEST(DemocraticTracker, TheOcclusionHoldCoastsThroughACrossingDisc) {
  DemocraticOptions o;
  o.subpixel = true;
  o.world_prediction = true;
  o.occlusion_hold = true;
  EXPECT_LT(crossing_error(o), 0.5);
  o.occlusion_hold = false;
  EXPECT_GT(crossing_error(o), 20.0);
}

}  // namespace gazelab
