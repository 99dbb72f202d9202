#include "gazelab/scenario/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <fstream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <thread>

#include "gazelab/control/partitioned_controller.hpp"
#include "gazelab/control/script_controller.hpp"
#include "gazelab/core/error.hpp"
#include "gazelab/core/units.hpp"
#include "gazelab/hw/safe_actuators.hpp"
#include "gazelab/hw/urdf_limits.hpp"
#include "gazelab/hw/video_cameras.hpp"
#include "gazelab/report/frame_archive.hpp"
#include "gazelab/report/recorder.hpp"
#include "gazelab/report/report_builder.hpp"
#include "gazelab/scenario/hardware_tools.hpp"
#include "gazelab/sim/sim_actuators.hpp"
#include "gazelab/sim/sim_cameras.hpp"
#include "gazelab/sim/stimuli.hpp"
#include "gazelab/sim/world.hpp"
#include "gazelab/vision/democratic_tracker.hpp"
#include "gazelab/vision/gabor_vergence.hpp"
#include "gazelab/vision/truth_tracker.hpp"

namespace gazelab {
namespace {

namespace fs = std::filesystem;

std::unique_ptr<Tracker> make_tracker(const Scenario& s, int eye) {
  if (s.tracker.type == "truth") return std::make_unique<TruthTracker>(s.tracker.truth, s.seed + eye);
  if (s.tracker.type == "democratic") return std::make_unique<DemocraticTracker>(s.tracker.democratic);
  throw std::invalid_argument("unknown tracker " + s.tracker.type);
}

std::unique_ptr<GazeController> make_controller(const Scenario& s, const std::vector<JointCapabilities>& caps) {
  if (s.controller.type == "script")
    return std::make_unique<ScriptController>(s.controller.steps, s.controller.sines, s.initial_pose);
  if (s.controller.type == "partitioned") {
    PartitionedOptions o = s.controller.partitioned;
    o.tracking_width = s.tracker.type == "democratic" ? s.tracker.democratic.width : s.cameras.width;
    return std::make_unique<PartitionedController>(o, caps, s.initial_pose);
  }
  if (s.controller.type == "none") return std::make_unique<NoController>();
  throw std::invalid_argument("unknown controller " + s.controller.type);
}

fs::path urdf_of(const fs::path& head_file) { return fs::path(head_file).replace_extension(".urdf"); }

bool wants_vergence(const Scenario& s) {
  return s.controller.type == "partitioned" &&
         s.controller.partitioned.binocular == PartitionedOptions::Binocular::vergence;
}

std::optional<Eigen::Vector2d> in_view_pixel(const Frame& f) {
  if (f.truth && f.truth->in_view) return f.truth->pixel;
  return std::nullopt;
}

void write_text(const fs::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  if (!out.flush()) throw std::runtime_error("writing " + file.string() + " failed");
}

// One frame's cue saliency maps and result map as 8-bit PNGs (1.0 = 255) with the reliabilities, for the
// report's Fig. 9 picture.
void save_saliency(const DemocraticTracker& di, const Frame& frame, const fs::path& folder) {
  fs::create_directories(folder);
  auto write = [&](const std::string& name, const cv::Mat& m) {
    if (!cv::imwrite((folder / (name + ".png")).string(), m)) throw std::runtime_error("cannot write " + name + ".png");
  };
  cv::Mat small;
  cv::resize(frame.image, small, di.result().size(), 0, 0, cv::INTER_AREA);
  write("frame", small);
  nlohmann::ordered_json info;
  info["t"] = frame.t;
  for (int c = 0; c < 4; ++c) {
    const auto cue = static_cast<DemocraticTracker::Cue>(c);
    cv::Mat m8;
    di.saliency(cue).convertTo(m8, CV_8U, 255.0);
    write(DemocraticTracker::kCueNames[c], m8);
    info["reliability"][DemocraticTracker::kCueNames[c]] = di.reliability(cue);
  }
  cv::Mat r8;
  di.result().convertTo(r8, CV_8U, 255.0);
  write("result", r8);
  info["result_max"] = di.result_max();
  write_text(folder / "info.json", info.dump(2) + "\n");
}

// Wall time per stage of the loop, so a slow run says where its time went.
class StageClock {
 public:
  void start() { last_ = std::chrono::steady_clock::now(); }
  void lap(const char* stage) {
    const auto now = std::chrono::steady_clock::now();
    auto it = std::find_if(totals_.begin(), totals_.end(), [&](const auto& e) { return e.first == stage; });
    if (it == totals_.end()) it = totals_.insert(totals_.end(), {stage, 0.0});
    it->second += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }
  const std::vector<std::pair<std::string, double>>& totals() const { return totals_; }

 private:
  std::chrono::steady_clock::time_point last_;
  std::vector<std::pair<std::string, double>> totals_;
};

// What the loop sees in one frame, shared by the simulated and the hardware loop: the dominant (left) eye's
// tracker, the right eye's in the two-tracker scheme of Sec. 4.2, and the vergence disparity.
class Perception {
 public:
  Perception(const Scenario& s, size_t eyes) {
    trackers_.push_back(make_tracker(s, 0));
    if (s.tracker.both_eyes && eyes > 1) trackers_.push_back(make_tracker(s, 1));
    if (wants_vergence(s) && eyes > 1) vergence_.emplace();
    columns_ = trackers_[0]->diagnostic_names();
    diagnostics_ = columns_.size();
    columns_.insert(columns_.end(), {"vergence_disp_x", "vergence_disp_y"});
  }

  // The log columns it fills, in order.
  const std::vector<std::string>& columns() const { return columns_; }
  const Tracker& dominant() const { return *trackers_[0]; }

  void see(const std::vector<Frame>& images, StageClock& clock) {
    targets_.assign(2, Target{});
    targets_[0] = trackers_[0]->track(images[0]);
    if (trackers_.size() > 1) {
      if (auto* left = dynamic_cast<DemocraticTracker*>(trackers_[0].get()))
        static_cast<DemocraticTracker*>(trackers_[1].get())->share_models_from(*left);
      targets_[1] = trackers_[1]->track(images[1]);
    }
    clock.lap("track");
    disparity_.reset();
    if (vergence_) disparity_ = vergence_->disparity(images[0].image, images[1].image);
    clock.lap("vergence");
  }
  const std::vector<Target>& targets() const { return targets_; }
  const std::optional<Eigen::Vector2d>& disparity() const { return disparity_; }

  // Estimates and this object's columns into a log row (its extra values start here).
  void log(LogRow& row) const {
    row.estimate.clear();
    for (const auto& t : targets_) row.estimate.push_back(t.valid ? std::optional(t.pixel) : std::nullopt);
    row.extra = trackers_[0]->diagnostics();
    row.extra.resize(diagnostics_, std::nan(""));
    row.extra.push_back(disparity_ ? disparity_->x() : std::nan(""));
    row.extra.push_back(disparity_ ? disparity_->y() : std::nan(""));
  }

 private:
  std::vector<std::unique_ptr<Tracker>> trackers_;
  std::optional<GaborVergence> vergence_;
  std::vector<std::string> columns_;
  size_t diagnostics_ = 0;
  std::vector<Target> targets_;
  std::optional<Eigen::Vector2d> disparity_;
};

RunSummary run_in(const Scenario& s, const Rig& rig, const fs::path& dir, const RunOptions& options) {
  const bool progress = options.progress;
  const auto wall_start = std::chrono::steady_clock::now();
  World world({.models_dir = data_dir() / "models",
               .head_file = s.head_file,
               .stimulus_mjcf = Stimuli::mjcf(s.stimulus),
               .timestep = s.timestep});
  for (const auto& [role, q] : s.initial_pose) world.set_joint_position(role, q);
  world.forward();

  Stimuli stimuli(s.stimulus, s.seed);
  const std::vector<std::string> eyes{"left_eye", "right_eye"};
  SimCameras cameras(
      world, eyes, s.cameras.width, s.cameras.height,
      [&]() -> std::optional<Eigen::Vector3d> {
        if (!stimuli.has_target()) return std::nullopt;
        return stimuli.target_position(world);
      },
      stimuli.target_radius());
  stimuli.place(world, world.camera_pose(world.camera_id(eyes[0])), cameras.intrinsics(0));
  // The actuation chain: controller -> SafeActuators -> backend. The backend is the simulated servos, or a serial
  // board's protocol over a pseudo-terminal whose emulator's decoded positions drive those servos
  // (hardware in the loop, every command through real serial bytes).
  SimActuators servos(world);
  SerialConnection connection;
  Actuators* backend = &servos;
  double tick_period = servos.update_period();
  if (rig.actuators.type != "sim") {
    if (!rig.actuators.emulated() || rig.actuators.type != "minissc")
      throw ConfigError(rig.file.string(), 0, "actuators.port",
                        "a scenario run drives the simulated head: only the emulated Mini SSC (port: emulated) "
                        "can stand in for its servos");
    connection = connect_rig(rig, urdf_of(s.head_file));
    backend = connection.backend.get();
    tick_period = rig.actuators.update_period;
  }
  SerialServoBackend* serial = connection.backend.get();
  std::unique_ptr<EmulatorThread>& board = connection.board;
  auto controller = make_controller(s, backend->capabilities());
  for (JointRole r : controller->required_roles())
    if (!world.has_role(r)) throw std::invalid_argument("the controller needs joint " + std::string(role_name(r)));
  // A one-way board cannot be asked where its servos are: the safety layer assumes the scenario's initial pose.
  std::map<JointRole, double> assumed;
  for (JointRole r : world.roles()) assumed[r] = world.joint_position(r);
  SafeActuators actuators(
      *backend, read_urdf_limits(urdf_of(s.head_file)), world.roles(), controller->required_roles(),
      [&world] { return world.time(); }, SafetyOptions{}, serial ? std::optional(assumed) : std::nullopt);
  // Where the emulated board's servos stand, in joint angles, handed to the simulated servos.
  long packets_seen = 0;
  auto follow_board = [&] {
    if (!board) return;
    const long sent = serial->packets_sent();
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (board->packets() < sent) {
      if (std::chrono::steady_clock::now() > deadline)
        throw TransportError(serial->transport().describe() + ": the board stopped reading");
      std::this_thread::sleep_for(std::chrono::microseconds(50));
    }
    if (sent == packets_seen) return;
    packets_seen = sent;
    std::vector<JointCommand> pose;
    for (const auto& c : rig.actuators.joints)
      if (auto v = board->mini_ssc_position(c.channel)) pose.push_back({c.role, CommandMode::position, c.to_joint(*v)});
    servos.write(pose);
  };
  // The dominant (left) eye always has a tracker; the right one only in the two-tracker scheme of Sec. 4.2.
  Perception perception(s, eyes.size());
  std::optional<FrameArchiveWriter> archive, archive_right;
  if (s.record_frames) {
    archive.emplace(dir / "frames");
    archive_right.emplace(dir / "frames_right");
  }

  const auto roles = world.roles();
  std::vector<std::string> extra = perception.columns();
  extra.insert(extra.end(), {"left_gaze_err_deg", "right_gaze_err_deg"});
  Recorder recorder(dir, roles, eyes, s.cameras.fps, s.record_video, extra);

  // Commands reach the actuators one processing latency after the frame that caused them.
  struct Pending {
    double due;
    std::vector<JointCommand> commands;
  };
  std::deque<Pending> pending;
  std::vector<double> commanded(std::size(kAllRoles), std::numeric_limits<double>::quiet_NaN());
  for (JointRole r : roles) commanded[static_cast<size_t>(r)] = world.joint_position(r);

  const long frames = std::lround(std::floor(s.duration * s.cameras.fps + 1e-9));
  std::string summary_note;
  const double dt = world.timestep();
  long steps = 0;
  std::vector<Intrinsics> intrinsics{cameras.intrinsics(0), cameras.intrinsics(1)};
  LogRow row;
  StageClock clock;
  const auto loop_start = std::chrono::steady_clock::now();
  double next_tick = world.time();
  long k = 0;
  try {
    for (; k < frames; ++k) {
      if (options.interrupt && options.interrupt->load()) {
        summary_note = "interrupted";
        break;
      }
      const double t_frame = static_cast<double>(k) / s.cameras.fps;
      clock.start();
      while (world.time() < t_frame - 0.5 * dt) {
        if (board && world.time() >= options.unplug_at) board.reset();  // the board's cable is pulled
        while (!pending.empty() && pending.front().due <= world.time() + 1e-9) {
          actuators.write(pending.front().commands);
          for (const auto& c : pending.front().commands) commanded[static_cast<size_t>(c.role)] = c.value;
          pending.pop_front();
        }
        // One round of commands per update period, as the serial line allows.
        if (world.time() >= next_tick - 1e-9) {
          actuators.tick();
          next_tick += tick_period;
        }
        follow_board();
        stimuli.update(world, world.time());
        servos.advance();
        world.step();
        ++steps;
      }
      world.forward();  // camera poses and sites at this instant
      clock.lap("physics");
      const double t = world.time();
      std::vector<Frame> images = cameras.grab(t);
      clock.lap("render");
      perception.see(images, clock);
      const auto& targets = perception.targets();
      const auto& disparity = perception.disparity();
      const auto states = servos.read();
      if (t >= s.controller_start - 1e-9) {
        auto commands = controller->update(
            {.t = t, .targets = targets, .cameras = intrinsics, .joints = states, .disparity = disparity});
        if (!commands.empty()) pending.push_back({t + s.latency, std::move(commands)});
      }
      clock.lap("control");

      row.t = t;
      row.command.clear();
      row.position.clear();
      for (JointRole r : roles) {
        row.command.push_back(commanded[static_cast<size_t>(r)]);
        row.position.push_back(world.joint_position(r));
      }
      row.truth = {in_view_pixel(images[0]), in_view_pixel(images[1])};
      perception.log(row);
      for (const Frame& f : images)
        row.extra.push_back(f.truth && stimuli.has_target() ? rad2deg(f.truth->angle) : std::nan(""));
      recorder.write(row);
      if (archive) {
        archive->add(images[0]);
        archive_right->add(images[1]);
      }
      clock.lap("log");
      recorder.video_frame(images, targets);
      clock.lap("video");
      if (options.on_frame) options.on_frame({row, roles, images, targets, extra});
      if (k == frames / 2)
        if (auto* di = dynamic_cast<const DemocraticTracker*>(&perception.dominant()))
          save_saliency(*di, images[0], dir / "saliency");

      if (progress && (k % 30 == 0 || k + 1 == frames)) {
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
        std::fprintf(stderr, "\r[%3d%%] t = %6.2f / %.2f s, %.1fx real time ", static_cast<int>(100 * (k + 1) / frames),
                     t, s.duration, wall > 0 ? t / wall : 0.0);
      }
    }
  } catch (const TransportError& e) {
    // The line is gone: stop what can be stopped, keep what was recorded, and say so.
    summary_note = std::string("stopped: ") + e.what();
    servos.stop();
  }
  if (summary_note == "interrupted") {
    try {
      actuators.rest();
      follow_board();
    } catch (const TransportError&) {
      servos.stop();
    }
  }
  if (progress) std::fprintf(stderr, "\n");
  recorder.finish();
  if (archive) {
    archive->finish();
    archive_right->finish();
  }

  RunSummary summary;
  const auto end = std::chrono::steady_clock::now();
  summary.sim_seconds = world.time();
  summary.wall_seconds = std::chrono::duration<double>(end - wall_start).count();
  summary.setup_seconds = std::chrono::duration<double>(loop_start - wall_start).count();
  const double loop_seconds = std::chrono::duration<double>(end - loop_start).count();
  summary.loop_real_time_factor = loop_seconds > 0 ? summary.sim_seconds / loop_seconds : 0.0;
  summary.frames = k;
  summary.note = summary_note;
  summary.physics_steps = steps;
  summary.real_time_factor = summary.wall_seconds > 0 ? summary.sim_seconds / summary.wall_seconds : 0.0;
  summary.renderer = cameras.context_description();
  summary.stage_seconds = clock.totals();
  return summary;
}

// The hardware loop: real (or recorded) cameras, a serial board, the wall clock. No simulator, so no ground truth.
RunSummary run_hardware_in(const Scenario& s, const Rig& rig, const fs::path& dir, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  if (rig.actuators.type == "sim")
    throw ConfigError(rig.file.string(), 0, "actuators",
                      "real cameras drive a real (or emulated) board, not the simulator");
  if (s.tracker.type == "truth")
    throw ConfigError(s.file.string(), 0, "tracker", "real cameras have no ground truth: use the democratic tracker");
  // The head's description: its URDF for limits, its MJCF for the eyes' field of view.
  const auto urdf = read_urdf_limits(urdf_of(s.head_file));
  const double fovy = World::describe_head(s.head_file).camera_fovy.at("left_eye");
  VideoCameras cameras(rig.cameras.sources, rig.cameras.type == "v4l2", s.cameras.width, s.cameras.height,
                       s.cameras.fps, fovy);

  std::vector<JointRole> roles;
  for (const auto& entry : urdf) roles.push_back(entry.first);
  SerialConnection connection = connect_rig(rig, urdf_of(s.head_file));
  SerialServoBackend* backend = connection.backend.get();
  auto controller = make_controller(s, backend->capabilities());
  const auto clock = [wall_start] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  };
  SafeActuators actuators(*backend, urdf, roles, controller->required_roles(), clock, SafetyOptions{}, s.initial_pose);

  Perception perception(s, cameras.names().size());
  const std::vector<std::string>& extra = perception.columns();
  StageClock stages;
  std::vector<JointRole> mapped;
  for (const auto& c : backend->capabilities()) mapped.push_back(c.role);
  Recorder recorder(dir, mapped, {"left_eye", "right_eye"}, s.cameras.fps, s.record_video, extra);

  std::string note;
  long k = 0;
  LogRow row;
  try {
    for (; clock() < s.duration; ++k) {
      if (options.interrupt && options.interrupt->load()) {
        note = "interrupted";
        break;
      }
      std::vector<Frame> images = cameras.grab(clock());
      if (images.empty()) {
        note = "the video ended";
        break;
      }
      stages.start();
      perception.see(images, stages);
      const auto& targets = perception.targets();
      const auto& disparity = perception.disparity();
      std::vector<Intrinsics> intrinsics;
      for (const auto& f : images) intrinsics.push_back(f.K);
      const double t = images[0].t;
      if (t >= s.controller_start - 1e-9)
        actuators.write(controller->update(
            {.t = t, .targets = targets, .cameras = intrinsics, .joints = backend->read(), .disparity = disparity}));
      actuators.tick();
      row.t = t;
      row.command.clear();
      row.position.clear();
      for (const auto& st : backend->read()) {
        row.command.push_back(actuators.sent(st.role));
        row.position.push_back(st.position);
      }
      row.truth = {std::nullopt, std::nullopt};
      perception.log(row);
      recorder.write(row);
      recorder.video_frame(images, targets);
      if (options.on_frame) options.on_frame({row, mapped, images, targets, extra});
    }
  } catch (const TransportError& e) {
    note = std::string("stopped: ") + e.what();
  } catch (const std::exception& e) {
    // Anything else on real hardware: the head still goes to rest and the run folder still closes.
    note = std::string("stopped: ") + e.what();
    try {
      actuators.rest();
    } catch (const TransportError&) {
    }
  }
  if (note.rfind("stopped: ", 0) != 0) {
    try {
      actuators.rest();
    } catch (const TransportError& e) {
      note = std::string("stopped: ") + e.what();
    }
  }
  recorder.finish();
  RunSummary summary;
  summary.wall_seconds = clock();
  summary.sim_seconds = 0.0;
  summary.frames = k;
  summary.note = note;
  summary.renderer = rig.cameras.type + ": " + rig.cameras.sources[0];
  summary.stage_seconds = stages.totals();
  return summary;
}

}  // namespace

RunSummary run_scenario(const Scenario& scenario, const Rig& rig, const RunOptions& options) {
  if (rig.cameras.type == "sim" && rig.actuators.type != "sim" && !rig.actuators.emulated())
    throw ConfigError(rig.file.string(), 0, "cameras",
                      "a real board moves a real head: its cameras must be real too (v4l2, or video to replay)");
  const fs::path out = options.out_dir;
  if (fs::exists(out)) throw std::invalid_argument("run folder already exists: " + out.string());
  const fs::path partial = out.string() + ".partial";
  fs::remove_all(partial);
  fs::create_directories(partial);
  try {
    write_text(partial / "scenario.yaml", to_yaml(scenario));
    RunSummary summary = rig.cameras.type == "sim" ? run_in(scenario, rig, partial, options)
                                                   : run_hardware_in(scenario, rig, partial, options);
    nlohmann::ordered_json j;
    j["scenario"] = scenario.name;
    j["sim_seconds"] = summary.sim_seconds;
    j["wall_seconds"] = summary.wall_seconds;
    j["frames"] = summary.frames;
    j["real_time_factor"] = summary.real_time_factor;
    j["setup_seconds"] = summary.setup_seconds;
    j["loop_real_time_factor"] = summary.loop_real_time_factor;
    j["physics_steps"] = summary.physics_steps;
    for (const auto& [stage, seconds] : summary.stage_seconds) j["stage_seconds"][stage] = seconds;
    j["seed"] = scenario.seed;
    j["cameras"] = {
        {"width", scenario.cameras.width}, {"height", scenario.cameras.height}, {"fps", scenario.cameras.fps}};
    j["renderer"] = summary.renderer;
    j["rig"] = rig.file.string();
    j["actuators"] = rig.actuators.type + (rig.actuators.emulated() ? " (emulated)" : "");
    if (!summary.note.empty()) j["note"] = summary.note;
    write_text(partial / "summary.json", j.dump(2) + "\n");
    // The data are complete here; a failed report must not cost them, so it is reported after the rename.
    std::string report_error;
    if (options.report) {
      try {
        build_report(data_dir() / "scripts/report/report.py", {partial});
      } catch (const std::exception& e) {
        report_error = e.what();
      }
    }
    fs::rename(partial, out);
    if (summary.note.rfind("stopped: ", 0) == 0)
      throw std::runtime_error("the run stopped early (" + summary.note.substr(9) + "); what it recorded is in " +
                               out.string());
    if (!report_error.empty())
      throw std::runtime_error("the run folder " + out.string() + " is complete, but " + report_error);
    return summary;
  } catch (...) {
    std::error_code ec;
    fs::remove_all(partial, ec);
    throw;
  }
}

}  // namespace gazelab
