// Stimulus variety as settings: stimulus.image puts any picture on the face, lighting scales, tints and turns the
// room's lights. Each is checked on the rendered frames against the same run without it.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "gazelab/core/error.hpp"
#include "gazelab/loop/runner.hpp"
#include "test_support.hpp"

namespace gazelab {
namespace {

struct Seen {
  cv::Scalar face;   // mean BGR of the 9x9 patch at the face's true centre
  cv::Scalar image;  // mean BGR of the whole frame
};

// uc9_face for a few frames, the head still, with `sets`: what its left eye sees on its third frame.
Seen seen_with(const std::vector<std::string>& sets, const std::string& tag) {
  const auto dir = test::scratch_dir("variety-" + tag);
  std::vector<std::string> all{"duration=0.1", "controller_start=0", "record.frames=true", "record.video=false",
                               "controller=none"};
  all.insert(all.end(), sets.begin(), sets.end());
  const Scenario s = load_scenario(data_dir() / "scenarios/uc9_face.yaml", all);
  run_scenario(s, load_rig(s.rig), {.out_dir = dir / "run"});
  const auto frames = dir / "run/frames/left_eye";
  const auto index = nlohmann::json::parse(test::read_file(frames / "index.json"));
  const auto& f = index["frames"].at(2);
  const cv::Mat img = cv::imread((frames / f["image"].get<std::string>()).string());
  EXPECT_FALSE(img.empty());
  const cv::Point c(cvRound(f["truth"]["x"].get<double>()), cvRound(f["truth"]["y"].get<double>()));
  Seen seen{cv::mean(img(cv::Rect(c.x - 4, c.y - 4, 9, 9))), cv::mean(img)};
  std::filesystem::remove_all(dir);
  return seen;
}

double grey(const cv::Scalar& bgr) { return 0.114 * bgr[0] + 0.587 * bgr[1] + 0.299 * bgr[2]; }

// The corpus's darkest skin (Fitzpatrick type VI) on the face in place of the shipped photograph: the face's
// centre renders at under 70% of the photograph's brightness there (62%: the texture's skin is 40% as
// bright, the light and the material's glow add to both), while the whole view, the small face included, stays
// within 2% of its brightness.
TEST(StimulusVariety, TheFaceShowsThePictureItIsGiven) {
  const Seen shipped = seen_with({}, "shipped");
  const Seen dark = seen_with({"stimulus.image=models/textures/faces/f6_type6_old_grey.png"}, "dark");
  EXPECT_LT(grey(dark.face), 0.7 * grey(shipped.face)) << grey(dark.face) << " vs " << grey(shipped.face);
  EXPECT_NEAR(grey(dark.image), grey(shipped.image), 0.02 * grey(shipped.image));
}

// Half the light: the view darkens, though not by half (the face and the ball glow a little of their own, as
// their materials' emission has it); a cool tint raises blue against red on the walls; the key light turned to
// shine from the other side changes what is lit. The room as it is (intensity 1, no tint) renders the same frames.
TEST(StimulusVariety, TheLightingScalesTintsAndTurnsTheRoomsLights) {
  const Seen room = seen_with({}, "room");
  const Seen same = seen_with({"lighting.intensity=1", "lighting.colour=[1, 1, 1]"}, "same");
  EXPECT_EQ(grey(same.image), grey(room.image));
  const Seen dim = seen_with({"lighting.intensity=0.5"}, "dim");
  EXPECT_LT(grey(dim.image), 0.8 * grey(room.image));
  EXPECT_GT(grey(dim.image), 0.4 * grey(room.image));
  const Seen cool = seen_with({"lighting.colour=[0.8, 0.95, 1.2]"}, "cool");
  EXPECT_GT(cool.image[0] / cool.image[2], 1.2 * room.image[0] / room.image[2]);
  const Seen turned = seen_with({"lighting.direction=[-0.4, -0.3, -1]"}, "turned");
  EXPECT_GT(std::abs(grey(turned.image) - grey(room.image)), 1.0);
}

// A picture that is not there, a tint out of range or a direction without a length is refused at its key.
TEST(StimulusVariety, ABadPictureOrLightIsRefusedAtItsKey) {
  const auto file = data_dir() / "scenarios/uc9_face.yaml";
  auto refused = [&](const std::string& set, const std::string& key) {
    try {
      load_scenario(file, {set});
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      return what.find(file.string() + ":") != std::string::npos && what.find(key) != std::string::npos;
    }
    return false;
  };
  EXPECT_TRUE(refused("stimulus.image=models/textures/faces/nobody.png", "stimulus.image"));
  EXPECT_TRUE(refused("stimulus.image=models/textures/PROVENANCE.md", "not a PNG file"));
  EXPECT_TRUE(refused("lighting.colour=[1, 1, 3]", "lighting.colour"));
  EXPECT_TRUE(refused("lighting.direction=[0, 0, 0]", "lighting.direction"));
  EXPECT_TRUE(refused("lighting.intensity=-1", "lighting.intensity"));
  EXPECT_FALSE(refused("lighting.direction=[]", "lighting.direction"));
}

}  // namespace
}  // namespace gazelab
