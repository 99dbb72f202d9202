#include "gazelab/report/frame_archive.hpp"

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "gazelab/core/error.hpp"

namespace gazelab {
namespace {

std::string image_name(size_t k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%06zu.png", k);
  return buf;
}

}  // namespace

FrameArchiveWriter::FrameArchiveWriter(std::filesystem::path dir) : dir_(std::move(dir)) {
  std::filesystem::create_directories(dir_);
}

void FrameArchiveWriter::add(const Frame& frame) {
  png_.post([file = dir_ / image_name(index_.size()), image = frame.image] {
    if (!cv::imwrite(file.string(), image)) throw std::runtime_error("cannot write " + file.string());
  });
  Frame meta = frame;
  meta.image = cv::Mat();
  index_.push_back(std::move(meta));
}

void FrameArchiveWriter::finish() {
  png_.finish();
  nlohmann::ordered_json j;
  j["camera"] = index_.empty() ? "" : index_.front().camera;
  nlohmann::ordered_json frames = nlohmann::json::array();
  for (size_t k = 0; k < index_.size(); ++k) {
    const Frame& f = index_[k];
    nlohmann::ordered_json e;
    e["image"] = image_name(k);
    e["t"] = f.t;
    e["K"] = {f.K.width, f.K.height, f.K.fx, f.K.fy, f.K.cx, f.K.cy};
    if (f.truth) {
      e["truth"] = {{"x", f.truth->pixel.x()},
                    {"y", f.truth->pixel.y()},
                    {"radius_px", f.truth->radius_px},
                    {"in_view", f.truth->in_view}};
    }
    if (f.pose) {
      const Eigen::Matrix3d& r = f.pose->rotation;
      e["pose"] = {{"position", {f.pose->position.x(), f.pose->position.y(), f.pose->position.z()}},
                   {"rotation", {r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)}}};
    }
    frames.push_back(e);
  }
  j["frames"] = frames;
  std::ofstream out(dir_ / "index.json");
  out << j.dump(1) << "\n";
  if (!out.flush()) throw std::runtime_error("writing " + (dir_ / "index.json").string() + " failed");
}

std::vector<Frame> read_frame_archive(const std::filesystem::path& dir) {
  const auto index = dir / "index.json";
  std::ifstream in(index);
  if (!in)
    throw ConfigError(
        index.string(), 0, "",
        "no recorded frames: frames are recorded on request (run the scenario again with --set record.frames=true, "
        "or record: {frames: true} in its file)");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError(index.string(), 0, "", std::string("damaged index: ") + e.what());
  }
  std::vector<Frame> frames;
  try {
    for (const auto& e : j.at("frames")) {
      Frame f;
      f.camera = j.value("camera", "");
      f.t = e.at("t").get<double>();
      const auto& k = e.at("K");
      f.K = {k.at(0).get<int>(),    k.at(1).get<int>(),    k.at(2).get<double>(),
             k.at(3).get<double>(), k.at(4).get<double>(), k.at(5).get<double>()};
      if (e.contains("truth")) {
        GroundTruth t;
        t.pixel = {e["truth"].at("x").get<double>(), e["truth"].at("y").get<double>()};
        t.radius_px = e["truth"].at("radius_px").get<double>();
        t.in_view = e["truth"].at("in_view").get<bool>();
        f.truth = t;
      }
      if (e.contains("pose")) {
        // The camera's pose as the joints reported it (Frame::pose): rotation row by row.
        const auto& p = e["pose"].at("position");
        const auto& r = e["pose"].at("rotation");
        if (p.size() != 3 || r.size() != 9)
          throw ConfigError(index.string(), 0, "frames.pose", "a pose is a position of 3 and a rotation of 9 numbers");
        CameraPose pose;
        pose.position = {p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>()};
        for (int i = 0; i < 9; ++i) pose.rotation(i / 3, i % 3) = r.at(i).get<double>();
        f.pose = pose;
      }
      const auto file = dir / e.at("image").get<std::string>();
      f.image = cv::imread(file.string(), cv::IMREAD_COLOR);
      if (f.image.empty()) throw ConfigError(file.string(), 0, "", "cannot read the recorded frame");
      frames.push_back(std::move(f));
    }
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError(index.string(), 0, "frames", std::string("damaged index: ") + e.what());
  }
  return frames;
}

}  // namespace gazelab
