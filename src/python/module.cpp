// gazelab._gazelab: the compiled half of the Python module (python/gazelab/ wraps it). A run as the command line
// makes it, and the loop stepped from Python (Session), with bad input raised as gazelab.ConfigError (file, line,
// key) and images handed over as numpy arrays.

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <atomic>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gazelab/batch/suite.hpp"
#include "gazelab/core/error.hpp"
#include "gazelab/loop/loop.hpp"
#include "gazelab/loop/runner.hpp"
#include "gazelab/scenario/scenario.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;

namespace gazelab {
namespace {

using Loaded = ScenarioAndRig;

// out, or a fresh runs/NAME-DATE-TIME.
fs::path run_folder(const std::string& out, const std::string& name) {
  if (!out.empty()) {
    if (fs::exists(out)) throw ConfigError(out, 0, "out", "run folder already exists");
    return out;
  }
  return create_fresh_dir(fs::path("runs") / (name + "-" + time_stamp()));
}

// Ctrl-C in Python during a run: the loop ends as the command line's does (rest pose, a complete shorter folder).
struct InterruptWatch {
  std::atomic<bool> interrupted{false};
  void check() {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {
      PyErr_Clear();
      interrupted = true;
    }
  }
};

std::string run(const std::string& scenario, const std::vector<std::string>& sets, const std::string& rig,
                long long seed, const std::string& out, bool report) {
  const Loaded l = load_for_run(scenario, sets, rig, seed);
  const fs::path dir = run_folder(out, l.scenario.name);
  InterruptWatch watch;
  RunOptions options{.out_dir = dir, .report = report, .observer_reads_images = false, .interrupt = &watch.interrupted};
  options.on_frame = [&watch](const FrameRecord&) { watch.check(); };
  {
    py::gil_scoped_release release;
    run_scenario(l.scenario, l.rig, options);
  }
  return dir.string();
}

py::array image_array(const cv::Mat& m) {
  if (m.empty()) return py::array_t<std::uint8_t>(std::vector<py::ssize_t>{0, 0, 3});
  const cv::Mat c = m.isContinuous() ? m : m.clone();
  const std::vector<py::ssize_t> shape = c.channels() == 1 ? std::vector<py::ssize_t>{c.rows, c.cols}
                                                           : std::vector<py::ssize_t>{c.rows, c.cols, c.channels()};
  return py::array(py::dtype::of<std::uint8_t>(), shape, c.data);  // a copy: the loop reuses its buffers
}

py::object pixel_or_none(const std::optional<Eigen::Vector2d>& p) {
  if (!p) return py::none();
  return py::make_tuple(p->x(), p->y());
}

// The loop stepped from Python: one episode at a time, each its own run folder.
class Session {
 public:
  Session(std::string scenario, std::vector<std::string> sets, std::string rig, std::string out)
      : file_(std::move(scenario)), sets_(std::move(sets)), rig_(std::move(rig)), out_(std::move(out)) {
    loaded_ =
        std::make_unique<Loaded>(load_for_run(file_, sets_, rig_, -1));  // bad input raises here, before any reset
  }

  // A new episode (the last one's folder completed first); seed < 0 keeps the scenario's.
  void reset(long long seed, bool report) {
    close(report);
    loaded_ = std::make_unique<Loaded>(load_for_run(file_, sets_, rig_, seed));
    ++episode_;
    const std::string out = out_.empty() || episode_ == 1 ? out_ : out_ + "-" + std::to_string(episode_);
    folder_ = std::make_unique<RunFolder>(loaded_->scenario, loaded_->rig, run_folder(out, loaded_->scenario.name));
    options_ = RunOptions{.out_dir = folder_->out(), .report = report};
    loop_ = std::make_unique<Loop>(loaded_->scenario, loaded_->rig, folder_->partial(), options_);
    step_loop();
  }

  // The action (joint name -> (mode, value)), as if the controller had made it at the last frame, then one frame.
  // Mode "" is the joint's position if it takes positions, else its rate; "position" or "velocity" say which. SI
  // units: rad, rad/s.
  void step(const std::map<std::string, std::pair<std::string, double>>& action) {
    if (!loop_) throw std::runtime_error("Session.step: call reset() first");
    if (!loop_->running()) throw std::runtime_error("Session.step: the episode is over (reset() starts another)");
    std::vector<JointCommand> commands;
    const auto caps = loop_->capabilities();
    for (const auto& [joint, command] : action) {
      const auto cap = std::find_if(caps.begin(), caps.end(), [&](const auto& c) { return c.joint == joint; });
      if (cap == caps.end()) {
        std::string known;
        for (const auto& c : caps) known += (known.empty() ? "" : ", ") + c.joint;
        throw ConfigError("action", 0, joint, "no such joint on this head's drives (" + known + ")");
      }
      const auto& [mode_name, value] = command;
      CommandMode mode = cap->position_mode ? CommandMode::position : CommandMode::velocity;
      if (mode_name == "velocity")
        mode = CommandMode::velocity;
      else if (mode_name == "position")
        mode = CommandMode::position;
      else if (!mode_name.empty())
        throw ConfigError("action", 0, joint, "mode '" + mode_name + "': position or velocity");
      if (!cap->accepts(mode))
        throw ConfigError("action", 0, joint,
                          std::string("this joint's drive takes no ") + gazelab::mode_name(mode) + " commands");
      commands.push_back({joint, mode, value});
    }
    loop_->command(std::move(commands));
    step_loop();
  }

  bool running() const { return loop_ && loop_->running(); }
  std::string note() const { return loop_ ? loop_->note() : ""; }

  py::dict observation() const {
    if (!loop_) throw std::runtime_error("Session: call reset() first");
    const HeadSpec& head = loaded_->scenario.head;
    py::dict obs, images, K, truth, targets, joints, velocities;
    const auto& frames = loop_->frames();
    for (size_t c = 0; c < head.cameras.size() && c < frames.size(); ++c) {
      const std::string& name = head.cameras[c].name;
      const Frame& f = frames[c];
      images[name.c_str()] = image_array(f.image);
      Eigen::Matrix3d k;
      k << f.K.fx, 0, f.K.cx, 0, f.K.fy, f.K.cy, 0, 0, 1;
      K[name.c_str()] = k;
      truth[name.c_str()] = pixel_or_none(f.truth_pixel());
      const auto& t = loop_->targets();
      targets[name.c_str()] = pixel_or_none(c < t.size() && t[c].valid ? std::optional(t[c].pixel) : std::nullopt);
    }
    for (const auto& st : loop_->joints()) {
      joints[st.joint.c_str()] = st.position;
      velocities[st.joint.c_str()] = st.velocity;
    }
    obs["t"] = loop_->time();
    obs["images"] = images;
    obs["K"] = K;
    obs["truth"] = truth;
    obs["targets"] = targets;
    obs["joints"] = joints;
    obs["velocities"] = velocities;
    obs["gyro"] = loop_->gyro() ? py::cast(Eigen::Vector3d(*loop_->gyro())) : py::none();
    obs["dominant"] = head.dominant().name;
    return obs;
  }

  // Per joint: the modes it takes and its limits; per camera: its images' shape.
  py::dict spaces() const {
    const Loaded& l = *loaded_;
    py::dict action, cameras;
    Loop* loop = loop_.get();
    std::vector<JointCapabilities> caps;
    if (loop) caps = loop->capabilities();
    for (const auto& c : caps) {
      py::list modes;
      if (c.position_mode) modes.append("position");
      if (c.velocity_mode) modes.append("velocity");
      if (c.speed_mode) modes.append("position_speed");
      action[c.joint.c_str()] = py::dict(py::arg("modes") = modes, py::arg("low") = c.min_position,
                                         py::arg("high") = c.max_position, py::arg("max_velocity") = c.max_velocity);
    }
    for (const auto& c : l.scenario.head.cameras)
      cameras[c.name.c_str()] = py::make_tuple(l.scenario.cameras.height, l.scenario.cameras.width, 3);
    return py::dict(py::arg("action") = action, py::arg("cameras") = cameras);
  }

  // Ends the episode: the head to rest, the run folder completed. Its path ("" when there was none).
  std::string close(bool report) {
    if (!loop_) return "";
    std::string out = folder_->out().string();
    RunSummary summary;
    {
      py::gil_scoped_release release;
      summary = loop_->finish();
      loop_.reset();
    }
    options_.report = report;
    auto folder = std::move(folder_);
    folder->complete(summary, options_);
    return out;
  }

  ~Session() {
    try {
      if (loop_) close(false);
    } catch (...) {  // a destructor reports nothing; close() says what went wrong
    }
  }

 private:
  void step_loop() {
    py::gil_scoped_release release;
    loop_->step();
  }

  std::string file_;
  std::vector<std::string> sets_;
  std::string rig_, out_;
  std::unique_ptr<Loaded> loaded_;
  std::unique_ptr<RunFolder> folder_;
  RunOptions options_;
  std::unique_ptr<Loop> loop_;
  int episode_ = 0;
};

}  // namespace
}  // namespace gazelab

PYBIND11_MODULE(_gazelab, m) {
  using namespace gazelab;
  m.doc() = "gazelab's compiled core; use the gazelab package around it";
  static py::exception<ConfigError> config_error(m, "ConfigError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ConfigError& e) {
      py::object error = py::handle(config_error.ptr())(e.what());
      error.attr("file") = e.file();
      error.attr("line") = e.line();
      error.attr("key") = e.key();
      PyErr_SetObject(config_error.ptr(), error.ptr());
    }
  });
  m.def("run", &run, py::arg("scenario"), py::arg("sets"), py::arg("rig"), py::arg("seed"), py::arg("out"),
        py::arg("report"), "Runs a scenario to its end into a run folder; returns the folder's path.");
  py::class_<Session>(m, "Session")
      .def(py::init<std::string, std::vector<std::string>, std::string, std::string>(), py::arg("scenario"),
           py::arg("sets"), py::arg("rig"), py::arg("out"))
      .def("reset", &Session::reset, py::arg("seed"), py::arg("report"))
      .def("step", &Session::step, py::arg("action"))
      .def("observation", &Session::observation)
      .def("spaces", &Session::spaces)
      .def("running", &Session::running)
      .def("note", &Session::note)
      .def("close", &Session::close, py::arg("report"));
}
