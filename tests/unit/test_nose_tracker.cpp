// The PTZ paper's face and nose pipeline on frames rendered here through the scenario runner (tests/data/
// nose_frontal.yaml: a person walking 2.3 m from the rig, the face within 15 degrees of frontal; nose_profile.yaml:
// the head turning through profile), judged on the simulator's nose tip. The best preset puts the tip within 4 px
// on at least 90% of frontal frames; the paper's preset is reported beside it. Twins: without the nose stage the
// head box's centre misses that bound; without the search window the result is the same (its speed is
// tests/bench's); without the profile cascade turned heads are lost; best's BlazeFace in the window keeps the
// turning heads that best's cascades lose. Also: the search window's geometry, the stage
// images, a missing cascade, determinism, and the registered tracker in a run on both cameras.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <opencv2/imgproc.hpp>

#include "gazelab/loop/runner.hpp"
#include "gazelab/scenario/components.hpp"
#include "gazelab/vision/nose_tracker.hpp"
#include "test_support.hpp"

namespace gazelab {
namespace {

struct Shot {
  Frame frame;              // the dominant (left) camera's
  double face_angle = 0.0;  // deg, 0 frontal to the left camera
};

// Every frame of the left camera in a scenario from tests/data, with its truth and how far the face is turned.
std::vector<Shot> render(const std::string& name) {
  const Scenario s = load_scenario(std::string(GAZELAB_TEST_DATA) + "/" + name);
  const size_t left = s.head.dominant_index();
  const auto dir = test::scratch_dir("nose-frames");
  std::vector<Shot> shots;
  RunOptions options{.out_dir = dir / "run"};
  options.on_frame = [&](const FrameRecord& r) {
    const auto angle = std::find(r.extra_names.begin(), r.extra_names.end(), "left_face_angle_deg");
    Shot shot{r.frames[left], r.row.extra[angle - r.extra_names.begin()]};
    shot.frame.image = shot.frame.image.clone();
    shots.push_back(std::move(shot));
  };
  run_scenario(s, load_rig(s.rig), options);
  std::filesystem::remove_all(dir);
  return shots;
}

// Each corpus is rendered once per process (ctest runs this program as one test, so once in all).
const std::vector<Shot>& frontal() {
  static const std::vector<Shot> shots = render("nose_frontal.yaml");
  return shots;
}

const std::vector<Shot>& profile() {
  static const std::vector<Shot> shots = render("nose_profile.yaml");
  return shots;
}

// The whole head inside the image (the cap is 0.20 m tall, 0.15 m wide, hair above it): a head the image cuts is
// no test of a face detector.
bool head_in_view(const Frame& f) {
  if (!f.truth || !f.truth->in_view) return false;
  const double half_h = 0.12 * f.K.fy / f.truth->depth, half_w = 0.09 * f.K.fx / f.truth->depth;
  const Eigen::Vector2d p = f.truth->pixel;
  return p.x() - half_w >= 0 && p.x() + half_w <= f.K.width - 1 && p.y() - half_h >= 0 &&
         p.y() + half_h <= f.K.height - 1;
}

struct Score {
  int frames = 0;                                // frames scored
  int faces = 0;                                 // with a head found
  int profile = 0;                               // with the head found by the profile cascade
  double within = 0.0, median = 0.0, p90 = 0.0;  // share within 4 px; error quantiles (px, a lost frame: infinite)
  std::vector<Eigen::Vector2d> tips;             // per frame scored (NaN when lost)
};

// Runs a tracker over every shot in order (the window follows the head) and scores those `scored` selects.
Score run(const std::vector<Shot>& shots, const NoseTrackerOptions& options,
          const std::function<bool(const Shot&)>& scored) {
  NoseTracker tracker(options, 7);
  Score s;
  std::vector<double> errors;
  for (const Shot& shot : shots) {
    const Target t = tracker.track(shot.frame);
    if (!scored(shot)) continue;
    ++s.frames;
    s.faces += tracker.face_found();
    s.profile += tracker.face_cascade() == 2;
    s.tips.push_back(t.valid ? t.pixel : Eigen::Vector2d::Constant(std::nan("")));
    errors.push_back(t.valid ? (t.pixel - shot.frame.truth->pixel).norm() : INFINITY);
  }
  if (errors.empty()) return s;
  std::sort(errors.begin(), errors.end());
  s.within = double(std::count_if(errors.begin(), errors.end(), [](double e) { return e <= 4.0; })) / errors.size();
  s.median = errors[errors.size() / 2];
  s.p90 = errors[static_cast<size_t>(0.9 * (errors.size() - 1))];
  return s;
}

bool is_frontal(const Shot& s) { return head_in_view(s.frame) && std::abs(s.face_angle) <= 20.0; }

void report(const char* what, const Score& s) {
  std::cout << what << ": " << s.frames << " frames, head found on " << s.faces << ", tip within 4 px on "
            << 100.0 * s.within << "%, median " << s.median << " px, p90 " << s.p90 << " px\n";
}

const std::string kBlazeFace = blazeface_model_path().string();

NoseTrackerOptions preset(const std::string& name) {
  NoseTrackerOptions o = NoseTrackerOptions::preset(name);
  o.blazeface_model = kBlazeFace;
  return o;
}

TEST(NoseTracker, BestPresetPutsTheTipWithin4PxOnFrontalFrames) {
  const Score best = run(frontal(), preset("best"), is_frontal);
  report("best", best);
  ASSERT_GE(best.frames, 100);  // the scenario keeps the head in view and frontal
  EXPECT_GE(best.within, 0.9);
  EXPECT_LE(best.p90, 4.0);
}

TEST(NoseTracker, PaperPresetFindsTheHeadsButTheNoseLessOften) {
  // The stages as written: the heads are found, and the central third of the head box with k-means on the ANDed
  // image puts the tip near the nose on most frames, but the cluster taken straddles nose and skin often enough
  // to miss the 4 px bound.
  const Score paper = run(frontal(), preset("paper"), is_frontal);
  const Score best = run(frontal(), preset("best"), is_frontal);
  report("paper", paper);
  EXPECT_GE(paper.faces, 0.85 * paper.frames);
  EXPECT_LE(paper.median, 4.0);
  EXPECT_LT(paper.within, best.within);
  EXPECT_GT(paper.p90, best.p90);
}

TEST(NoseTracker, WithoutTheNoseStageTheHeadBoxCentreMissesTheBound) {
  NoseTrackerOptions box = preset("best");
  box.region_on_keypoint = false;  // the tip is the head box's centre
  box.nose_stage = false;
  const Score s = run(frontal(), box, is_frontal);
  report("best without the nose stage", s);
  EXPECT_GE(s.faces, 0.9 * s.frames);  // the heads are still found: the loss is the nose stage's
  EXPECT_LT(s.within, 0.9);
}

// best with the paper's detector, the cascades, in the window too.
NoseTrackerOptions haar_best() {
  NoseTrackerOptions o = preset("best");
  o.detector = NoseTrackerOptions::Detector::haar;
  return o;
}

TEST(NoseTracker, WithoutTheSearchWindowTheResultIsTheSame) {
  // The cascades' search window: the whole image gives the same heads.
  NoseTrackerOptions full = haar_best();
  full.search_window = false;
  const Score windowed = run(frontal(), haar_best(), is_frontal), whole = run(frontal(), full, is_frontal);
  report("best on the full image", whole);
  EXPECT_GE(whole.within, 0.9);
  EXPECT_NEAR(whole.within, windowed.within, 0.05);
  EXPECT_NEAR(whole.median, windowed.median, 0.3);
  EXPECT_NEAR(whole.p90, windowed.p90, 0.5);
  // Frame by frame the same head gives the same nose, up to the detector's sliding grid: it starts at the window's
  // corner, so a head box can shift by a pixel or two, the nose region with it, and k-means sees other pixels.
  int same = 0, one_lost = 0;
  double most = 0.0;
  for (size_t k = 0; k < windowed.tips.size(); ++k) {
    const double d = (windowed.tips[k] - whole.tips[k]).norm();
    one_lost += std::isnan(windowed.tips[k].x()) != std::isnan(whole.tips[k].x());
    same += d == 0.0;
    if (!std::isnan(d)) most = std::max(most, d);
  }
  EXPECT_LE(one_lost, 0.02 * windowed.tips.size());
  std::cout << "the same tip on " << same << " of " << windowed.tips.size() << " frames, the others at most " << most
            << " px apart\n";
  EXPECT_LE(most, 4.0);
}

TEST(NoseTracker, TheProfileCascadeFindsTurnedHeads) {
  const auto& shots = profile();
  auto turned = [](const Shot& s) { return head_in_view(s.frame) && std::abs(s.face_angle) >= 60.0; };
  NoseTrackerOptions frontal_only = haar_best();
  frontal_only.profile = NoseTrackerOptions::Profile::off;
  const Score best = run(shots, haar_best(), turned), paper = run(shots, preset("paper"), turned);
  const Score off = run(shots, frontal_only, turned);
  std::cout << "heads turned 60-90 degrees: " << best.frames << " frames; found by best's cascades on " << best.faces
            << " (" << best.profile << " by the profile cascade), by paper on " << paper.faces << " (" << paper.profile
            << "), without the profile cascade on " << off.faces << "\n";
  ASSERT_GE(best.frames, 50);
  EXPECT_GE(best.faces - off.faces, 0.2 * best.frames);
  EXPECT_GT(paper.profile, 0);
}

// BlazeFace in the window (best): the heads turning through profile are kept on more frames than the cascades keep
// them, and the tip is nearer the nose; a head the window holds is BlazeFace's on nearly every frame.
TEST(NoseTracker, BlazeFaceInTheWindowKeepsTurningHeads) {
  const auto& shots = profile();
  auto in_view = [](const Shot& s) { return head_in_view(s.frame); };
  const Score blaze = run(shots, preset("best"), in_view), cascades = run(shots, haar_best(), in_view);
  report("best (BlazeFace) turning", blaze);
  report("best's cascades turning", cascades);
  ASSERT_GE(blaze.frames, 100);
  EXPECT_GE(blaze.faces, 0.95 * blaze.frames);
  EXPECT_LE(cascades.faces, 0.8 * cascades.frames);
  EXPECT_LT(blaze.median, cascades.median);
}

TEST(NoseTracker, BlazeFaceFindsTheFrontalHeadsInItsWindow) {
  NoseTracker tracker(preset("best"), 7);
  int blaze = 0, frames = 0;
  for (const Shot& shot : frontal()) {
    tracker.track(shot.frame);
    if (!is_frontal(shot)) continue;
    ++frames;
    blaze += tracker.face_cascade() == 3;
  }
  EXPECT_GE(blaze, frames - 1);  // all but the first, which the cascades find on the whole image
}

TEST(NoseTracker, AMissingBlazeFaceModelIsAClearError) {
  NoseTrackerOptions o = preset("best");
  o.blazeface_model = "/nonexistent/blazeface.onnx";
  try {
    NoseTracker tracker(o, 1);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/blazeface.onnx"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("scripts/setup.sh"), std::string::npos) << e.what();
  }
}

// best with the paper's search: the whole image after a miss.
NoseTrackerOptions papers_search() {
  NoseTrackerOptions o = preset("best");
  o.reacquire_frames = 0;
  return o;
}

TEST(NoseTracker, TheSearchWindowIsTheLastHeadWithItsBlocks) {
  const auto& shots = frontal();
  NoseTracker tracker(papers_search(), 7);
  const cv::Rect image(0, 0, 640, 480);
  tracker.track(shots[0].frame);
  ASSERT_TRUE(tracker.face_found());
  EXPECT_EQ(tracker.search_area(), image);  // start-up: the whole image
  const cv::Rect head = tracker.face_box();
  tracker.track(shots[1].frame);
  const cv::Rect blocks(head.x - head.width, head.y - head.height, 3 * head.width, 3 * head.height);
  EXPECT_EQ(tracker.search_area(), blocks & image);
  // A miss (an empty room): the next frame searches the whole image again.
  Frame empty = shots[2].frame;
  empty.image = cv::Mat(480, 640, CV_8UC3, cv::Scalar(120, 120, 120));
  tracker.track(empty);
  EXPECT_FALSE(tracker.face_found());
  tracker.track(shots[3].frame);
  EXPECT_EQ(tracker.search_area(), image);
  // A head in the image's top left corner (the head cut out of a frame): the window would leave the image across
  // two edges, and is clipped to it (the paper: the regions inside the image that could contain the head).
  const cv::Rect box = tracker.face_box();
  const cv::Rect crop =
      cv::Rect(box.x - box.width / 4, box.y - box.height / 4, box.width * 3 / 2, box.height * 3 / 2) & image;
  Frame corner = empty;
  corner.image = empty.image.clone();
  shots[3].frame.image(crop).copyTo(corner.image(cv::Rect(0, 0, crop.width, crop.height)));
  tracker.track(empty);
  tracker.track(corner);
  ASSERT_TRUE(tracker.face_found());
  ASSERT_LT(tracker.face_box().x, tracker.face_box().width);
  ASSERT_LT(tracker.face_box().y, tracker.face_box().height);
  const cv::Rect last = tracker.face_box();
  tracker.track(corner);
  EXPECT_TRUE(tracker.face_found());
  EXPECT_EQ(tracker.search_area(),
            cv::Rect(last.x - last.width, last.y - last.height, 3 * last.width, 3 * last.height) & image);
  EXPECT_LT(tracker.search_area().area(), image.area() / 4);
  // Close: a window over more than close_share of the image is the whole image.
  NoseTrackerOptions close = papers_search();
  close.close_share = 0.05;  // a 3w x 3h window around a 60 px head covers 11% of the image
  NoseTracker near(close, 7);
  near.track(shots[0].frame);
  near.track(shots[1].frame);
  EXPECT_TRUE(near.face_found());
  EXPECT_EQ(near.search_area(), image);
}

TEST(NoseTracker, ARunOfMissesSearchesTheLastHeadsWindowAndTheWholeImageOnlyNowAndThen) {
  // best: in a run of misses, the last head's window (it and its blocks), and the whole image every third frame.
  const auto& shots = frontal();
  const cv::Rect image(0, 0, 640, 480);
  NoseTracker tracker(preset("best"), 7);
  tracker.track(shots[0].frame);
  ASSERT_TRUE(tracker.face_found());
  const cv::Rect head = tracker.face_box();
  const cv::Rect window = cv::Rect(head.x - head.width, head.y - head.height, 3 * head.width, 3 * head.height) & image;
  Frame empty = shots[1].frame;
  empty.image = cv::Mat(480, 640, CV_8UC3, cv::Scalar(120, 120, 120));
  std::vector<cv::Rect> searched;
  for (int k = 0; k < 6; ++k) {
    tracker.track(empty);
    EXPECT_FALSE(tracker.face_found());
    searched.push_back(tracker.search_area());
  }
  // The frame after the hit and the two after the first miss search the window, the third after it the whole
  // image, and so on.
  const std::vector<cv::Rect> expected = {window, window, window, image, window, window};
  EXPECT_EQ(searched, expected);
  // The sixth miss: the whole image, where the head is found again; the run is over, and the next frame searches
  // the window about the new head.
  tracker.track(shots[2].frame);
  EXPECT_TRUE(tracker.face_found());
  EXPECT_EQ(tracker.search_area(), image);
  tracker.track(shots[3].frame);
  EXPECT_TRUE(tracker.face_found());
  EXPECT_LT(tracker.search_area().area(), image.area() / 4);
  // The twin, the paper's way: after a miss the whole image on every frame.
  NoseTracker paper(papers_search(), 7);
  paper.track(shots[0].frame);
  for (int k = 0; k < 3; ++k) {
    paper.track(empty);
    if (k > 0) {
      EXPECT_EQ(paper.search_area(), image);
    }
  }
}

TEST(NoseTracker, StagesShowTheLastFrame) {
  NoseTracker tracker(preset("best"), 7);
  const Frame& f = frontal()[0].frame;
  const Target t = tracker.track(f);
  ASSERT_TRUE(t.valid && tracker.nose_found());
  const cv::Rect head = tracker.face_box();
  EXPECT_EQ(t.size_px, head.height);
  const cv::Size region(cvRound(0.55 * head.width), cvRound(0.55 * head.height));
  const std::vector<std::pair<std::string, cv::Size>> expected = {{"search_window", f.image.size()},
                                                                  {"head", head.size()},
                                                                  {"nose_region", region},
                                                                  {"lab_a_equalised", region},
                                                                  {"and_image", region},
                                                                  {"gradient_b", region},
                                                                  {"kmeans", region},
                                                                  {"nose_contour", region},
                                                                  {"nose_tip", head.size()}};
  const auto stages = tracker.stages();
  ASSERT_EQ(stages.size(), expected.size());
  for (size_t i = 0; i < stages.size(); ++i) {
    EXPECT_EQ(stages[i].first, expected[i].first);
    EXPECT_EQ(stages[i].second.size(), expected[i].second) << stages[i].first;
  }
  // The tip lies on the nose: redder (a*) than most of the nose region around it, which is mostly skin.
  cv::Mat lab, region_lab;
  cv::cvtColor(f.image, lab, cv::COLOR_BGR2Lab);
  cv::cvtColor(stages[2].second, region_lab, cv::COLOR_BGR2Lab);
  std::vector<uchar> a;
  for (auto it = region_lab.begin<cv::Vec3b>(); it != region_lab.end<cv::Vec3b>(); ++it) a.push_back((*it)[1]);
  std::nth_element(a.begin(), a.begin() + a.size() * 3 / 4, a.end());
  EXPECT_GT(lab.at<cv::Vec3b>(cvRound(t.pixel.y()), cvRound(t.pixel.x()))[1], a[a.size() * 3 / 4]);
}

TEST(NoseTracker, AMissingCascadeIsAClearError) {
  NoseTrackerOptions o;
  o.cascade_dir = "/nonexistent/haarcascades";
  try {
    NoseTracker t(o, 1);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/haarcascades/haarcascade_frontalface_default.xml"),
              std::string::npos)
        << e.what();
  }
}

TEST(NoseTracker, TheSameSeedGivesTheSameTips) {
  // k-means draws random centres: from the tracker's own seeded generator, whatever else uses OpenCV's.
  NoseTracker a(preset("paper"), 5), b(preset("paper"), 5);
  for (int k = 0; k < 20; ++k) {
    const Target ta = a.track(frontal()[k].frame);
    cv::theRNG().next();
    const Target tb = b.track(frontal()[k].frame);
    ASSERT_EQ(ta.valid, tb.valid);
    if (ta.valid) {
      EXPECT_EQ(ta.pixel, tb.pixel) << "frame " << k;
    }
  }
}

TEST(NoseTracker, RegisteredAsNoseItTracksOnBothCameras) {
  ComponentChoice choice = default_component(ComponentKind::tracker, "nose");
  EXPECT_TRUE(tracks_every_camera(choice));
  Scenario s = load_scenario(std::string(GAZELAB_TEST_DATA) + "/nose_frontal.yaml",
                             {"tracker={type: nose, preset: best}", "duration=2.0"});
  const auto dir = test::scratch_dir("nose-run");
  int frames = 0, faces = 0;
  std::vector<int> close(s.head.cameras.size(), 0);
  RunOptions options{.out_dir = dir / "run"};
  options.on_frame = [&](const FrameRecord& r) {
    ++frames;
    const auto found = std::find(r.extra_names.begin(), r.extra_names.end(), "face_found");
    const auto height = std::find(r.extra_names.begin(), r.extra_names.end(), "face_h");
    ASSERT_NE(found, r.extra_names.end());
    ASSERT_NE(height, r.extra_names.end());
    if (r.row.extra[found - r.extra_names.begin()] == 1.0) {
      ++faces;
      EXPECT_EQ(r.targets[s.head.dominant_index()].size_px, r.row.extra[height - r.extra_names.begin()]);
    }
    for (size_t c = 0; c < close.size(); ++c)
      if (r.row.truth[c] && r.row.estimate[c] && (*r.row.truth[c] - *r.row.estimate[c]).norm() <= 4.0) ++close[c];
  };
  run_scenario(s, load_rig(s.rig), options);
  std::filesystem::remove_all(dir);
  ASSERT_EQ(frames, 50);
  EXPECT_GE(faces, 0.9 * frames);
  for (size_t c = 0; c < close.size(); ++c) EXPECT_GE(close[c], 0.9 * frames) << s.head.cameras[c].name;
}

}  // namespace
}  // namespace gazelab
