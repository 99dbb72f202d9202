#include "gazelab/scenario/runner.hpp"

#include <unistd.h>

#include <Eigen/Dense>
#include <algorithm>
#include <atomic>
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
#include <string_view>
#include <thread>
#include <utility>

#include "gazelab/core/delay_line.hpp"
#include "gazelab/core/error.hpp"
#include "gazelab/core/rng.hpp"
#include "gazelab/core/units.hpp"
#include "gazelab/core/version.hpp"
#include "gazelab/hw/safe_actuators.hpp"
#include "gazelab/hw/urdf_limits.hpp"
#include "gazelab/hw/video_cameras.hpp"
#include "gazelab/report/frame_archive.hpp"
#include "gazelab/report/recorder.hpp"
#include "gazelab/report/report_builder.hpp"
#include "gazelab/scenario/hardware_tools.hpp"
#include "gazelab/scenario/head_file.hpp"
#include "gazelab/sim/kinematics.hpp"
#include "gazelab/sim/sim_actuators.hpp"
#include "gazelab/sim/sim_cameras.hpp"
#include "gazelab/sim/stimuli.hpp"
#include "gazelab/sim/world.hpp"
#include "gazelab/vision/colour_tracker.hpp"
#include "gazelab/vision/democratic_tracker.hpp"
#include "gazelab/vision/gabor_vergence.hpp"
#include "gazelab/vision/nose_tracker.hpp"
#include "sensing_guard.hpp"

namespace gazelab {
namespace {

// A run that something stopped early says so in its note: "stopped: " and what stopped it.
constexpr std::string_view stopped_prefix = "stopped: ";
std::string stopped_note(const std::exception& e) { return std::string(stopped_prefix) + e.what(); }
bool stopped_early(const std::string& note) { return note.starts_with(stopped_prefix); }

namespace fs = std::filesystem;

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
  for (const auto& [name, m8] : di.maps()) write(name, m8);  // the four cues' and the result (1.0 = 255)
  for (int c = 0; c < 4; ++c)
    info["reliability"][DemocraticTracker::kCueNames[c]] = di.reliability(static_cast<DemocraticTracker::Cue>(c));
  info["result_max"] = di.result_max();
  write_text(folder / "info.json", info.dump(2) + "\n");
}

// One frame of the colour tracker, for the report's Fig. 2 and Fig. 4 pictures: the image, its log-polar
// (cortical) counterpart and that mapped back, the segmented region, and the object and background histograms.
void save_colour(const ColourTracker& ct, const Frame& frame, const fs::path& folder) {
  fs::create_directories(folder);
  auto write = [&](const std::string& name, const cv::Mat& m) {
    if (!cv::imwrite((folder / (name + ".png")).string(), m)) throw std::runtime_error("cannot write " + name + ".png");
  };
  write("frame", frame.image);
  cv::Mat mask;
  ct.segmented().convertTo(mask, CV_8U, 255.0);
  if (const LogPolarSampler* lp = ct.sampler()) {
    const cv::Mat cortical = ct.last_cortical();
    write("cortical", cortical);
    write("retina", lp->to_cartesian(cortical));
    write("segmented", lp->to_cartesian(mask));
  } else {
    write("segmented", mask);
  }
  auto rows = [](const cv::Mat& h) {
    nlohmann::json out = nlohmann::json::array();
    for (int r = 0; r < h.rows; ++r) {
      nlohmann::json row = nlohmann::json::array();
      for (int c = 0; c < h.cols; ++c) row.push_back(h.at<float>(r, c));
      out.push_back(row);
    }
    return out;
  };
  nlohmann::ordered_json info;
  info["t"] = frame.t;
  info["state"] = ct.state() == ColourTracker::tracking ? "tracking" : "bootstrapping";
  info["distance"] = ct.distance();
  info["object"] = rows(ct.object_histogram());
  info["background"] = rows(ct.background_histogram());
  write_text(folder / "info.json", info.dump(1) + "\n");
}

// One frame of the nose tracker's stages, for the report's Figs. 1-3 (search window, segmentation, k-means and tip).
void save_nose(const NoseTracker& nt, const Frame& frame, const fs::path& folder) {
  fs::create_directories(folder);
  nlohmann::ordered_json info;
  info["t"] = frame.t;
  info["stages"] = nlohmann::json::array();
  for (const auto& [name, image] : nt.maps()) {
    if (!cv::imwrite((folder / (name + ".png")).string(), image))
      throw std::runtime_error("cannot write " + name + ".png");
    info["stages"].push_back(name);
  }
  write_text(folder / "info.json", info.dump(1) + "\n");
}

// Wall time per stage of the loop, so a slow run says where its time went: each stage's total, and its 95th
// percentile over the frames (a real rig keeps its frame rate only if its slow frames fit too).
class StageClock {
 public:
  void start() { last_ = std::chrono::steady_clock::now(); }
  void lap(const char* stage) {
    const auto now = std::chrono::steady_clock::now();
    auto it = std::find_if(totals_.begin(), totals_.end(), [&](const auto& e) { return e.first == stage; });
    if (it == totals_.end()) {
      it = totals_.insert(totals_.end(), {stage, 0.0});
      laps_.emplace_back();
    }
    const double seconds = std::chrono::duration<double>(now - last_).count();
    it->second += seconds;
    laps_[it - totals_.begin()].push_back(static_cast<float>(seconds));
    last_ = now;
  }
  const std::vector<std::pair<std::string, double>>& totals() const { return totals_; }
  std::vector<std::pair<std::string, double>> p95() const {
    std::vector<std::pair<std::string, double>> out;
    for (size_t i = 0; i < totals_.size(); ++i) {
      std::vector<float> v = laps_[i];
      const auto k = v.begin() + static_cast<long>(0.95 * double(v.size() - 1));
      std::nth_element(v.begin(), k, v.end());
      out.emplace_back(totals_[i].first, *k);
    }
    return out;
  }

 private:
  std::chrono::steady_clock::time_point last_;
  std::vector<std::pair<std::string, double>> totals_;
  std::vector<std::vector<float>> laps_;  // each stage's laps, in totals_' order
};

// What the loop sees in one frame: a tracker for the dominant camera, one for every other camera in the
// two-tracker scheme of Sec. 4.2 (sharing the dominant one's models), and the binocular disparity.
class Perception {
 public:
  Perception(const Scenario& s, size_t cameras, int width, int height) : dominant_(s.head.dominant_index()) {
    trackers_.resize(cameras);
    for (size_t c = 0; c < cameras; ++c)
      if (c == dominant_ || tracks_every_camera(s.tracker))
        trackers_[c] = make_tracker(
            s.tracker, {.camera = c, .width = width, .height = height, .seed = s.seed, .spec = &s.head.cameras[c]});
    for (size_t c = 0; c < cameras && !second_; ++c)
      if (c != dominant_) second_ = c;
    if (controller_wants_disparity(s.controller) && second_) vergence_.emplace();
    columns_ = trackers_[dominant_]->diagnostic_names();
    diagnostics_ = columns_.size();
    columns_.insert(columns_.end(), {"vergence_disp_x", "vergence_disp_y"});
  }

  // The log columns it fills, in order.
  const std::vector<std::string>& columns() const { return columns_; }
  const Tracker& dominant() const { return *trackers_[dominant_]; }
  // Whether anything here looks at camera c's images: its tracker, or the disparity.
  bool reads_image(size_t c) const {
    if (c < trackers_.size() && trackers_[c] && trackers_[c]->reads_images()) return true;
    return vergence_ && (c == dominant_ || c == second_);
  }
  size_t dominant_index() const { return dominant_; }

  // fresh: which cameras delivered a new image this frame; the others keep their last target.
  void see(const std::vector<Frame>& images, const std::vector<bool>& fresh, StageClock& clock) {
    targets_.resize(trackers_.size());
    auto* lead = dynamic_cast<DemocraticTracker*>(trackers_[dominant_].get());
    const auto* colour_lead = dynamic_cast<const ColourTracker*>(trackers_[dominant_].get());
    if (fresh[dominant_]) targets_[dominant_] = trackers_[dominant_]->track(images[dominant_]);
    for (size_t c = 0; c < trackers_.size() && c < images.size(); ++c) {
      if (c == dominant_ || !trackers_[c] || !fresh[c]) continue;  // (cameras without a source: c >= images)
      if (auto* di = dynamic_cast<DemocraticTracker*>(trackers_[c].get()); di && lead) di->share_models_from(*lead);
      if (auto* ct = dynamic_cast<ColourTracker*>(trackers_[c].get()); ct && colour_lead)
        ct->share_model_from(*colour_lead);
      targets_[c] = trackers_[c]->track(images[c]);
    }
    clock.lap("track");
    disparity_.reset();
    // Disparity compares two images of one instant.
    if (vergence_ && *second_ < images.size() && fresh[dominant_] && fresh[*second_])
      disparity_ = vergence_->disparity(images[dominant_].image, images[*second_].image);
    clock.lap("vergence");
  }
  // Whether the head is still, for trackers whose motion cues assume it.
  void head_still(bool still) {
    for (auto& t : trackers_)
      if (t) t->set_head_still(still);
  }
  const std::vector<Target>& targets() const { return targets_; }
  std::vector<Target>& targets() { return targets_; }
  const std::optional<Eigen::Vector2d>& disparity() const { return disparity_; }

  // Estimates and this object's columns into a log row (its extra values start here).
  void log(LogRow& row) const {
    row.estimate.clear();
    for (const auto& t : targets_) row.estimate.push_back(t.valid ? std::optional(t.pixel) : std::nullopt);
    row.extra = trackers_[dominant_]->diagnostics();
    row.extra.resize(diagnostics_, std::nan(""));
    row.extra.push_back(disparity_ ? disparity_->x() : std::nan(""));
    row.extra.push_back(disparity_ ? disparity_->y() : std::nan(""));
  }

 private:
  size_t dominant_;
  std::optional<size_t> second_;
  std::vector<std::unique_ptr<Tracker>> trackers_;
  std::optional<GaborVergence> vergence_;
  std::vector<std::string> columns_;
  size_t diagnostics_ = 0;
  std::vector<Target> targets_;
  std::optional<Eigen::Vector2d> disparity_;
};

std::vector<std::string> camera_names(const HeadSpec& head) {
  std::vector<std::string> out;
  for (const auto& c : head.cameras) out.push_back(c.name);
  return out;
}

std::vector<std::string> log_prefixes(const HeadSpec& head) {
  std::vector<std::string> out;
  for (const auto& c : head.cameras) out.push_back(c.log_prefix);
  return out;
}

// The scenes and textures of the working tree that holds the head (installed data's when none does).
std::filesystem::path models_folder(const Scenario& s) {
  const auto tree = working_tree(s.head.mjcf);
  // A folder that only holds heads (models/heads/NAME beside a scenario) has no scenes: the installed ones then.
  std::error_code ec;
  return (tree.empty() || !fs::is_directory(tree / "models/scenes", ec) ? data_dir() : tree) / "models";
}

// The simulated side of a run: the world, its stimuli, rendered cameras and drives.
struct Simulation {
  explicit Simulation(const Scenario& s)
      : world({.models_dir = models_folder(s),
               .head_file = s.head.mjcf,
               .joints = s.head.joint_names(),
               .stimulus_mjcf = Stimuli::mjcf(s.stimulus_spec()),
               .timestep = s.timestep,
               .lighting = s.lighting}),
        stimuli(s.stimulus_spec(), s.seed) {
    for (const auto& [joint, q] : s.initial_pose) world.set_joint_position(joint, q);
    world.forward();
    cameras = std::make_unique<SimCameras>(
        world, camera_names(s.head), s.cameras.width, s.cameras.height,
        [this]() -> std::optional<Eigen::Vector3d> {
          if (!stimuli.has_target()) return std::nullopt;
          return stimuli.target_position(world);
        },
        stimuli.target_radius());
    const size_t dom = s.head.dominant_index();
    stimuli.place(world, world.camera_pose(world.camera_id(s.head.cameras[dom].name)), cameras->intrinsics(dom));
    drives = std::make_unique<SimActuators>(world, make_drives(s.head, world));
    for (const auto& c : s.head.cameras) {
      camera_ids.push_back(world.camera_id(c.name));
      zoom_joints.push_back(c.zooms() ? s.head.find({Part::camera, Axis::zoom, JointNeed::Which::named, c.name, false})
                                      : std::nullopt);
    }
    apply_zoom(s);
  }
  // Each zoom lens's field of view from where its joint stands now (renders and intrinsics follow).
  void apply_zoom(const Scenario& s) {
    for (size_t c = 0; c < zoom_joints.size(); ++c)
      if (zoom_joints[c])
        world.set_camera_fovy(camera_ids[c], s.head.cameras[c].fovy_at_zoom(world.joint_position(*zoom_joints[c]),
                                                                            s.cameras.width, s.cameras.height));
  }
  std::vector<int> camera_ids;                        // the head's cameras' MuJoCo ids, in its order
  std::vector<std::optional<JointName>> zoom_joints;  // per camera, its zoom joint
  World world;
  Stimuli stimuli;
  std::unique_ptr<SimCameras> cameras;
  std::unique_ptr<SimActuators> drives;
};

// The target's angular speed in a camera (deg/s), from its direction now and at the previous frame.
double retinal_slip(const Simulation& sim, size_t camera, std::optional<Eigen::Vector3d>& last, double dt) {
  if (!sim.stimuli.has_target()) return std::nan("");
  const int id = sim.camera_ids[camera];
  const CameraPose pose = sim.world.camera_pose(id);
  const Eigen::Vector3d d =
      (pose.rotation.transpose() * (sim.stimuli.target_position(sim.world) - pose.position)).normalized();
  const std::optional<Eigen::Vector3d> before = last;
  last = d;
  if (!before || dt <= 0) return std::nan("");
  return rad2deg(std::acos(std::clamp(d.dot(*before), -1.0, 1.0)) / dt);
}

// How far a learned inverse image Jacobian is from the true one at this pose, for the target where it is now:
// ||C - J^+||_F / ||J^+||_F; nan where there is no target.
double jacobian_error(const Simulation& sim, const LearnedJacobian& learned, const std::vector<Intrinsics>& K) {
  if (!sim.stimuli.has_target() || learned.camera >= K.size()) return std::nan("");
  const Eigen::MatrixXd J = sim.world.image_jacobian(sim.camera_ids[learned.camera], K[learned.camera],
                                                     sim.stimuli.target_position(sim.world), learned.joints);
  const Eigen::MatrixXd truth = J.completeOrthogonalDecomposition().pseudoInverse();
  if (truth.rows() != learned.C.rows() || truth.cols() != learned.C.cols() || truth.norm() == 0) return std::nan("");
  return (learned.C - truth).norm() / truth.norm();
}

RunSummary run_in(const Scenario& s, const Rig& rig, const fs::path& dir, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const bool lockstep = rig.cameras.simulated();
  const HeadSpec& head = s.head;

  // Sense: the simulator's cameras (and its world, in lockstep), or real or recorded ones on the wall clock.
  std::unique_ptr<Simulation> sim;
  std::unique_ptr<VideoCameras> video;
  Cameras* cameras = nullptr;
  if (lockstep) {
    sim = std::make_unique<Simulation>(s);
    cameras = sim->cameras.get();
  } else {
    video = std::make_unique<VideoCameras>(rig.cameras.sources, camera_names(head), rig.cameras.devices(),
                                           s.cameras.width, s.cameras.height, s.cameras.fps, head.dominant().fovy);
    cameras = video.get();
  }
  const auto wall = [wall_start] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  };
  const auto now = [&] { return lockstep ? sim->world.time() : wall(); };

  // Actuate: the simulated drives, or a serial board (emulated on a pty, or real). In simulation the emulated
  // board's decoded positions drive the simulated servos: hardware in the loop, every command as real bytes.
  std::atomic<double> sim_clock{0.0};  // the simulated time, for an emulated board's own clock (it outlives it)
  SerialConnection connection;
  Actuators* backend = sim ? static_cast<Actuators*>(sim->drives.get()) : nullptr;
  double tick_period = sim ? sim->drives->update_period() : 0.0;
  if (!rig.actuators.simulated()) {
    connection = connect_rig(rig, head.urdf, s.seed);
    if (connection.faults) connection.faults->set_clock(now);  // faults at times on the run's clock
    if (connection.board && sim) connection.board->follow_clock(&sim_clock);
    backend = connection.backend.get();
    tick_period = rig.actuators.update_period;
  }
  SerialServoBackend* serial = connection.backend.get();
  std::unique_ptr<EmulatorThread>& board = connection.board;

  std::vector<JointName> joints;  // the head's joints the backend drives, in the head's order
  for (const auto& j : head.joints)
    for (const auto& c : backend->capabilities())
      if (c.joint == j.name) joints.push_back(j.name);
  // A one-way board cannot be asked where its servos are: the safety layer assumes the scenario's initial pose.
  std::map<JointName, double> assumed;
  for (const auto& j : joints) {
    const auto it = s.initial_pose.find(j);
    assumed[j] = sim ? sim->world.joint_position(j) : (it == s.initial_pose.end() ? 0.0 : it->second);
  }
  std::vector<Intrinsics> intrinsics;
  for (size_t c = 0; c < head.cameras.size(); ++c)
    intrinsics.push_back(sim ? sim->cameras->intrinsics(c)
                             : Intrinsics::from_fovy(s.cameras.width, s.cameras.height, head.cameras[c].fovy));
  // The simulated drives take renewals of a frame's commands between frames (on every physics step); a serial board
  // does not (the loop does not know its servos' slots on the line).
  const bool renewals = sim && rig.actuators.simulated();
  // The controller is built against what the backend can do, and its needs are checked before anything moves.
  auto controller = make_controller(s.controller, {.head = head,
                                                   .caps = backend->capabilities(),
                                                   .initial = assumed,
                                                   .cameras = intrinsics,
                                                   .tracker = &s.tracker,
                                                   .latency = s.latency,
                                                   .frame_period = 1.0 / s.cameras.fps,
                                                   .between_frames = renewals});
  SafetyOptions safety;
  safety.rest = head.rest;
  safety.stale_after = rig.actuators.stale_after_ms / 1000.0;
  SafeActuators actuators(*backend, read_urdf_limits(head.urdf), head.joint_names(), controller->required_joints(), now,
                          safety, serial ? std::optional(assumed) : std::nullopt);

  long bytes_seen = 0;
  auto push_decoded = [&] {             // what the board was last told drives the simulated head
    std::vector<JointCommand> decoded;  // positions or rates, as the board's protocol carries them
    for (const auto& c : rig.actuators.joints)
      if (auto command = board->decoded_command(c)) decoded.push_back(*command);
    sim->drives->write(decoded);
  };
  auto follow_board = [&] {
    if (!board || !sim) return;
    // The simulated head's encoders, for a board that reports them (what its next read answers).
    for (const auto& st : sim->drives->read())
      for (const auto& c : rig.actuators.joints)
        if (c.joint == st.joint) board->report_state(c, st.position, st.velocity);
    // Every byte on the line decoded before the head moves on (counted in bytes: a fault may drop or garble
    // packets).
    const long sent = connection.line->bytes_written();
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (board->bytes_taken() < sent) {
      if (std::chrono::steady_clock::now() > deadline)
        throw TransportError(serial->transport().describe() + ": the board stopped reading");
      std::this_thread::sleep_for(std::chrono::microseconds(50));
    }
    if (sent == bytes_seen) return;
    bytes_seen = sent;
    push_decoded();
  };

  // Commands reach the actuators one processing latency after the frame that caused them.
  DelayLine<std::vector<JointCommand>> delay;
  Perception perception(s, head.cameras.size(), s.cameras.width, s.cameras.height);
  std::unique_ptr<HeadKinematics> kinematics;
  if (sim) kinematics = std::make_unique<HeadKinematics>(s.head);
  std::deque<FrameArchiveWriter> archives;  // (each owns its PNG thread: not movable)
  if (s.record_frames)
    for (const auto& c : head.cameras) archives.emplace_back(dir / "frames" / c.name);
  std::vector<std::string> extra = perception.columns();
  if (sim)
    for (const auto& prefix : log_prefixes(head)) extra.push_back(prefix + "_gaze_err_deg");
  // Log-polar cameras: where the truth falls on the sensor, (ring, sector).
  std::vector<std::pair<size_t, LogPolarSampler>> retinas;
  if (sim)
    for (size_t c = 0; c < head.cameras.size(); ++c)
      if (const CameraSpec& cam = head.cameras[c]; cam.projection == "logpolar") {
        retinas.emplace_back(c, LogPolarSampler(s.cameras.width, s.cameras.height, layout_of(cam)));
        extra.insert(extra.end(), {cam.log_prefix + "_truth_ring", cam.log_prefix + "_truth_sector"});
      }
  const std::vector<std::string> controller_columns = controller->diagnostic_names();
  extra.insert(extra.end(), controller_columns.begin(), controller_columns.end());
  extra.push_back("safety_stopped");  // 1 while the safety layer has stopped the drive (its commands went stale)
  // The gyro, read in simulation at its own rate, faults and all; its samples go to the controller between frames.
  const SensorSpec* gyro_spec = sim ? head.sensor("gyro") : nullptr;
  if (gyro_spec) extra.insert(extra.end(), {"gyro_x", "gyro_y", "gyro_z"});
  if (sim) extra.insert(extra.end(), {"retinal_slip_deg_s", "jacobian_error"});
  // Each further learned Jacobian (a second eye's): <prefix>_jacobian_error.
  const size_t learned_count = controller->learned_jacobians().size();
  if (sim)
    for (const auto& l : controller->learned_jacobians())
      if (l.camera != controller->learned_jacobians().front().camera && l.camera < head.cameras.size())
        extra.push_back(head.cameras[l.camera].log_prefix + "_jacobian_error");
  // Zoom lenses: each one's field of view. A person: the nose in the rig frame, and how far the face is turned
  // from each camera (0 frontal).
  if (sim)
    for (size_t c = 0; c < head.cameras.size(); ++c)
      if (sim->zoom_joints[c]) extra.push_back(head.cameras[c].log_prefix + "_zoom_fovy_deg");
  const bool person = sim && s.stimulus_spec().type == StimulusType::person;
  if (person) {
    extra.insert(extra.end(), {"nose_truth_x", "nose_truth_y", "nose_truth_z"});
    for (const auto& prefix : log_prefixes(head)) extra.push_back(prefix + "_face_angle_deg");
  }
  const double gyro_noise =
      gyro_spec ? deg2rad(s.gyro.noise_deg_s >= 0 ? s.gyro.noise_deg_s : gyro_spec->noise_deg_s) : 0.0;
  Rng gyro_rng(s.seed, "gyro noise");
  detail::SensingGuard guard(s);
  std::optional<Eigen::Vector3d> gyro_sample, gyro_reading;  // what the loop uses, and what the sensor said
  double next_gyro = 0.0;
  auto sample_gyro = [&](double t) {
    if (!gyro_spec || t < next_gyro - 1e-9) return;
    next_gyro += 1.0 / gyro_spec->rate;
    const bool stalled = s.gyro.stall_at >= 0 && t >= s.gyro.stall_at;
    if (stalled && s.gyro.stall == GyroSettings::Stall::drop) return guard.gyro_missing();  // silent: no sample
    if (!stalled || !gyro_reading) {  // (stalled, it repeats its last reading)
      Eigen::Vector3d w = sim->world.gyro(gyro_spec->site).value_or(Eigen::Vector3d::Zero());
      if (gyro_noise > 0)
        for (int i = 0; i < 3; ++i) w[i] += gyro_rng.normal(0.0, gyro_noise);
      gyro_reading = w;
    }
    gyro_sample = guard.gyro(*gyro_reading, t, gyro_spec->rate, gyro_noise);
    auto commands = controller->on_gyro(t, *gyro_sample, sim->drives->read());
    if (!commands.empty()) delay.push(t, std::move(commands));
  };
  // The target's direction in the dominant camera at the previous frame, for the retinal slip.
  std::optional<Eigen::Vector3d> last_direction;
  Recorder recorder(dir, joints, log_prefixes(head), s.cameras.fps, s.record_video, extra);

  std::map<JointName, double> commanded = assumed;  // the pose it starts from, until commanded
  auto deliver = [&](double t) {
    for (auto& commands : delay.pop_due(t)) {
      actuators.write(commands);
      for (const auto& c : commands) commanded[c.joint] = c.value;
    }
  };

  // The observer's end comes before the world's, however run_in leaves (it is declared after the world).
  struct EndObserver {
    const std::function<void()>& on_end;
    ~EndObserver() {
      if (!on_end) return;
      try {
        on_end();
      } catch (...) {  // an observer's clean-up does not hide why the run ended
      }
    }
  } end_observer{options.on_end};

  const long frames = std::lround(std::floor(s.duration * s.cameras.fps + 1e-9));
  std::string note;
  long steps = 0;
  LogRow row;
  StageClock clock;
  const auto loop_start = std::chrono::steady_clock::now();
  double next_tick = now();
  double last_t = -1.0 / s.cameras.fps;
  bool head_still = true;
  constexpr double kStillRate = 0.02;  // rad/s (1.1 deg/s, 0.2 px a frame on the Babybot): slower counts as still
  std::vector<Frame> images(head.cameras.size());
  // The cameras whose images anything reads: a tracker, the disparity, the video, the frame archive, a camera fault
  // (it repeats an image), an observer that looks at them. Simulation renders only those; the others' frames carry
  // time, intrinsics and truth alone, and the log is the same either way (nothing rendered feeds back).
  std::vector<bool> wanted(head.cameras.size(), true);
  if (sim && !s.record_video && !s.record_frames && s.faults.empty() &&
      !(options.on_frame && options.observer_reads_images))
    for (size_t c = 0; c < wanted.size(); ++c) wanted[c] = perception.reads_image(c);
  const bool render_all = std::all_of(wanted.begin(), wanted.end(), [](bool w) { return w; });
  long rendered = 0;
  std::vector<double> next_frame(head.cameras.size(), 0.0);  // s, when each camera's next frame is due
  long k = 0;
  const bool progress_in_place = isatty(fileno(stderr)) != 0;
  int printed_decile = -1;
  try {
    for (; lockstep ? k < frames : wall() < s.duration; ++k) {
      if (options.interrupt && options.interrupt->load()) {
        note = "interrupted";
        break;
      }
      clock.start();
      const double t_frame = static_cast<double>(k) / s.cameras.fps;  // this frame's nominal time (lockstep)
      if (sim) {
        // Lockstep: physics up to this frame, commands delivered and sent on the line's cadence on the way.
        const double dt = sim->world.timestep();
        while (sim->world.time() < t_frame - 0.5 * dt) {
          if (board && sim->world.time() >= options.unplug_at) board.reset();  // the board's cable is pulled
          if (delay.has_due(sim->world.time())) deliver(sim->world.time());
          // Renewals of the frame's commands, if the controller makes any: each servo takes the latest on its own
          // slot of the line. (Sent once a round to a serial board, they reached its servos staler than a frame's.)
          if (renewals && sim->world.time() >= s.controller_start - 1e-9 && !guard.hold())
            if (auto renewed = controller->between_frames(sim->world.time()); !renewed.empty()) {
              delay.push(sim->world.time(), std::move(renewed));
              deliver(sim->world.time());
            }
          if (sim->world.time() >= next_tick - 1e-9) {  // one round of commands per update period
            actuators.tick();
            next_tick += tick_period;
          }
          follow_board();
          sim->stimuli.update(sim->world, sim->world.time());
          if (s.disturbance.enabled())
            sim->world.drive_kinematic(s.disturbance.joint, s.disturbance.angle(sim->world.time()),
                                       s.disturbance.rate(sim->world.time()));
          sim->drives->advance();
          sim->world.step();
          sim_clock = sim->world.time();
          ++steps;
          sample_gyro(sim->world.time());
        }
        sim->world.forward();  // camera poses and sites at this instant
        sim->apply_zoom(s);
        clock.lap("physics");
      }
      // Sense: every camera whose frame is due (all of them at one rate: one render, one readback).
      std::vector<bool> fresh(head.cameras.size(), true);
      if (sim) {
        // Due by nominal frame times: the physics clock lands within half a step of them.
        for (size_t c = 0; c < fresh.size(); ++c) fresh[c] = t_frame >= next_frame[c] - 1e-6;
        if (render_all && std::all_of(fresh.begin(), fresh.end(), [](bool f) { return f; })) {
          images = cameras->grab(now());
        } else {
          for (size_t c = 0; c < fresh.size(); ++c)
            if (fresh[c]) images[c] = wanted[c] ? sim->cameras->render(c, now()) : sim->cameras->unrendered(c, now());
        }
        for (size_t c = 0; c < fresh.size(); ++c)
          if (fresh[c]) {
            next_frame[c] += 1.0 / s.cameras.rate_of(head.cameras[c].name);
            rendered += wanted[c];
          }
      } else {
        images = cameras->grab(now());
        if (images.empty()) {
          note = "the video ended";
          break;
        }
      }
      guard.cameras(images, fresh, now(), wanted);  // a frozen or stopped camera is not fresh
      clock.lap("render");
      // What the joints measure: the simulated head's sensors in simulation, read at the frame (nothing moves until
      // the physics steps again) and placing each camera for the trackers (Frame::pose); on hardware they are read
      // once the frame is processed, below (an emulated one-way board only echoes).
      std::vector<JointState> states;
      if (sim) {
        states = sim->drives->read();
        const auto poses = kinematics->camera_poses(states);
        for (size_t c = 0; c < images.size() && c < poses.size(); ++c) images[c].pose = poses[c];
      }
      perception.head_still(head_still);
      perception.see(images, fresh, clock);
      guard.targets(perception.targets(), now());  // an estimate that is not a number is none
      const auto& targets = std::as_const(perception).targets();
      const double t = sim ? sim->world.time() : images[perception.dominant_index()].t;
      const double frame_dt = t - last_t;  // since the previous frame (one frame period on the first)
      for (size_t c = 0; c < images.size() && c < intrinsics.size(); ++c) intrinsics[c] = images[c].K;
      if (!sim) states = backend->read();
      // Still: no joint turning and, with a gyro, the head not turned by anything else (the torso) either.
      head_still = !gyro_sample || gyro_sample->norm() < std::max(kStillRate, 4.0 * std::sqrt(3.0) * gyro_noise);
      for (const auto& st : states) head_still = head_still && std::abs(st.velocity) < kStillRate;
      if (guard.hold()) {
        guard.held();  // nothing new to act on: no command, and the safety layer holds the head once they are stale
      } else if (t >= s.controller_start - 1e-9) {
        auto commands = controller->update({.t = t,
                                            .dt = frame_dt,
                                            .targets = targets,
                                            .cameras = intrinsics,
                                            .joints = states,
                                            .disparity = perception.disparity(),
                                            .point3d = std::nullopt,
                                            .gyro = gyro_sample});
        // In simulation the scenario's processing latency delays them; on hardware the processing itself is the
        // latency, so they are due at once (on the wall clock: a recorded video's frame times run at its own pace).
        if (!commands.empty()) delay.push(sim ? t + s.latency : now(), std::move(commands));
      }
      last_t = t;
      if (!sim) {
        deliver(now());
        actuators.tick();
      }
      clock.lap("control");

      row.t = t;
      row.command.clear();
      row.position.clear();
      for (const auto& j : joints) {
        // Hardware logs what the safety layer sent (clamped, ramped), simulation what the controller commanded.
        row.command.push_back(sim ? commanded[j] : actuators.sent(j));
        double q = std::nan("");
        if (sim) {
          q = sim->world.joint_position(j);
        } else {
          for (const auto& st : states)
            if (st.joint == j) q = st.position;
        }
        row.position.push_back(q);
      }
      row.truth.assign(head.cameras.size(), std::nullopt);
      for (size_t c = 0; c < images.size() && c < row.truth.size(); ++c) row.truth[c] = in_view_pixel(images[c]);
      perception.log(row);
      if (sim)
        for (const Frame& f : images)
          row.extra.push_back(f.truth && sim->stimuli.has_target() ? rad2deg(f.truth->angle) : std::nan(""));
      for (const auto& [c, retina] : retinas) {
        std::optional<LogPolarCell> cell;
        if (c < images.size())
          if (const auto px = in_view_pixel(images[c])) cell = retina.cell_of(*px);
        row.extra.push_back(cell ? cell->ring : std::nan(""));
        row.extra.push_back(cell ? cell->sector : std::nan(""));
      }
      const auto diagnostics = controller->diagnostics();
      for (size_t i = 0; i < controller_columns.size(); ++i)
        row.extra.push_back(i < diagnostics.size() ? diagnostics[i] : std::nan(""));
      row.extra.push_back(actuators.stopped() ? 1.0 : 0.0);
      if (gyro_spec)
        for (int i = 0; i < 3; ++i) row.extra.push_back(gyro_sample ? (*gyro_sample)[i] : std::nan(""));
      if (sim) {
        row.extra.push_back(retinal_slip(*sim, perception.dominant_index(), last_direction, frame_dt));
        const auto learned = controller->learned_jacobians();
        row.extra.push_back(learned.empty() ? std::nan("") : jacobian_error(*sim, learned.front(), intrinsics));
        for (size_t i = 1; i < learned.size() && i < learned_count; ++i)
          if (learned[i].camera != learned.front().camera && learned[i].camera < head.cameras.size())
            row.extra.push_back(jacobian_error(*sim, learned[i], intrinsics));
        for (size_t c = 0; c < head.cameras.size(); ++c)
          if (sim->zoom_joints[c]) row.extra.push_back(rad2deg(sim->world.camera_fovy(sim->camera_ids[c])));
      }
      if (person) {
        const Eigen::Vector3d nose = sim->stimuli.in_reference(sim->stimuli.target_position(sim->world));
        row.extra.insert(row.extra.end(), {nose.x(), nose.y(), nose.z()});
        for (size_t c = 0; c < head.cameras.size(); ++c)
          row.extra.push_back(
              rad2deg(sim->stimuli.facing_angle(sim->world, sim->world.camera_pose(sim->camera_ids[c]).position)));
      }
      recorder.write(row);
      for (size_t c = 0; c < archives.size() && c < images.size(); ++c)
        if (fresh[c]) archives[c].add(images[c]);
      clock.lap("log");
      recorder.video_frame(images, targets);
      clock.lap("video");
      if (options.on_frame)
        options.on_frame({row, joints, images, targets, extra, sim ? &sim->world : nullptr, &perception.dominant()});
      if (k == frames / 2) {  // one frame of the dominant tracker's inner pictures, for the report
        const Frame& frame = images[perception.dominant_index()];
        if (auto* di = dynamic_cast<const DemocraticTracker*>(&perception.dominant()))
          save_saliency(*di, frame, dir / "saliency");
        if (auto* ct = dynamic_cast<const ColourTracker*>(&perception.dominant()))
          save_colour(*ct, frame, dir / "colour");
        if (auto* nt = dynamic_cast<const NoseTracker*>(&perception.dominant())) save_nose(*nt, frame, dir / "nose");
      }

      if (options.progress) {
        // On a terminal the line updates in place every 30 frames; elsewhere (a CI log, a pipe) one line per 10%.
        const int percent = static_cast<int>(100 * std::min(1.0, t / s.duration));
        const bool last = k + 1 == frames;
        if (progress_in_place ? (k % 30 == 0 || last) : (percent / 10 > printed_decile || last)) {
          std::fprintf(stderr, "%s[%3d%%] t = %6.2f / %.2f s, %.1fx real time%s", progress_in_place ? "\r" : "",
                       percent, t, s.duration, wall() > 0 ? t / wall() : 0.0, progress_in_place ? " " : "\n");
          printed_decile = percent / 10;
        }
      }
    }
  } catch (const std::exception& e) {
    // Whatever failed, the head goes to rest (where the line still carries it), and what ran is kept.
    note = stopped_note(e);
  }
  std::string rest = "sent";
  try {
    actuators.rest();
    follow_board();
  } catch (const std::exception& e) {
    rest = std::string("not sent: ") + e.what();  // the line is gone: what the board last took holds
  }
  // A run the line stopped: the simulated head runs on half a second with what the emulated board makes of it (a
  // servo board holds its last positions, a Dynamixel bus stops once its watchdog bites, or turns on without one;
  // a board whose cable was pulled keeps what it last decoded), to say whether the head came to rest.
  std::optional<double> top_speed_after;
  if (sim && rig.actuators.drives_simulation() && stopped_early(note)) {
    const double until = sim->world.time() + 0.5;
    while (sim->world.time() < until) {
      if (board) push_decoded();
      sim->drives->advance();
      sim->world.step();
      sim_clock = sim->world.time();
      std::this_thread::sleep_for(std::chrono::microseconds(100));  // the board's thread runs on this clock
    }
    double top = 0.0;
    for (const auto& st : sim->drives->read()) top = std::max(top, std::abs(st.velocity));
    top_speed_after = rad2deg(top);
  }
  if (options.progress && progress_in_place) std::fprintf(stderr, "\n");
  // The writers' last jobs (the video's last frames, the last PNGs, the frame indexes): a failure there stops the run
  // as one in the loop does, and what was written is kept.
  auto finish = [&note](auto& writer) {
    try {
      writer.finish();
    } catch (const std::exception& e) {
      if (!stopped_early(note)) note = stopped_note(e);
    }
  };
  finish(recorder);
  for (auto& a : archives) finish(a);
  if (const std::string learned = controller->learned_state(); !learned.empty())
    write_text(dir / "learned.json", learned);

  RunSummary summary;
  const auto end = std::chrono::steady_clock::now();
  summary.sim_seconds = sim ? sim->world.time() : 0.0;
  summary.wall_seconds = std::chrono::duration<double>(end - wall_start).count();
  summary.setup_seconds = std::chrono::duration<double>(loop_start - wall_start).count();
  const double loop_seconds = std::chrono::duration<double>(end - loop_start).count();
  summary.loop_real_time_factor = loop_seconds > 0 ? summary.sim_seconds / loop_seconds : 0.0;
  summary.frames = k;
  summary.note = note;
  summary.physics_steps = steps;
  summary.rendered_images = sim ? rendered : 0;
  summary.real_time_factor = summary.wall_seconds > 0 ? summary.sim_seconds / summary.wall_seconds : 0.0;
  summary.renderer = sim ? sim->cameras->context_description() : rig.cameras.type + ": " + rig.cameras.sources[0];
  summary.stage_seconds = clock.totals();
  summary.stage_p95_seconds = clock.p95();
  summary.sensing = guard.report().dump();
  if (connection.faults) write_text(dir / "line_sent.txt", connection.faults->sent_text());
  if (serial) {
    RunSummary::Line& line = summary.line.emplace();
    line.rest = rest;
    line.top_speed_after_deg_s = top_speed_after;
    line.host = serial->line_errors();
    if (board) line.device = board->line_errors();
    if (connection.faults)
      for (size_t i = 0; i < connection.faults->faults().size(); ++i)
        line.faults.emplace_back(connection.faults->faults()[i], connection.faults->hits()[i]);
  }
  return summary;
}

// The line of a serial board: the faults injected and what each did, what the backend and the device noticed, and
// how the run came out.
nlohmann::ordered_json line_json(const RunSummary::Line& line, const std::string& note) {
  nlohmann::ordered_json j;
  j["faults"] = nlohmann::ordered_json::array();
  for (const auto& [f, hits] : line.faults) {
    nlohmann::ordered_json e;
    e["fault"] = fault_name(f.kind);
    if (!f.both_ways()) e["on"] = direction_name(f.on);
    e["at"] = f.at;
    if (!f.both_ways()) e["times"] = f.times;
    if (f.kind == LineFault::Kind::delay || f.kind == LineFault::Kind::stall) e["seconds"] = f.seconds;
    e["what"] = describe(f);
    e["transfers_hit"] = hits.transfers;
    e["bytes_hit"] = hits.bytes;
    j["faults"].push_back(e);
  }
  j["host_detected"] = nlohmann::ordered_json::object();
  for (const auto& [what, n] : line.host) j["host_detected"][what] = n;
  j["device_detected"] = nlohmann::ordered_json::object();
  for (const auto& [what, n] : line.device) j["device_detected"][what] = n;
  j["outcome"] = stopped_early(note) ? "stopped" : "ran to the end";
  j["rest"] = line.rest;
  if (line.top_speed_after_deg_s)
    j["after_stop"] = {{"seconds", 0.5}, {"top_joint_speed_deg_s", *line.top_speed_after_deg_s}};
  return j;
}

}  // namespace

void check_rig(const Scenario& s, const Rig& rig) {
  const std::string file = rig.file.string();
  if (rig.cameras.simulated() && !rig.actuators.simulated() && !rig.actuators.emulated())
    throw ConfigError(file, rig.cameras.line, "cameras",
                      "a real board moves a real head: its cameras must be real too (v4l2, or video to replay)");
  if (!rig.cameras.simulated() && rig.actuators.simulated())
    throw ConfigError(file, rig.actuators.line, "actuators",
                      "real cameras drive a real (or emulated) board, not the simulator");
  if (rig.cameras.simulated() && !rig.actuators.simulated() && !rig.actuators.drives_simulation())
    throw ConfigError(file, rig.actuators.line, "actuators.type",
                      "a scenario run drives the simulated head: the " + rig.actuators.type +
                          " emulator cannot stand in for its drives");
  if (!rig.cameras.simulated() && tracker_needs_truth(s.tracker))
    throw ConfigError(s.file.string(), s.tracker.line, "tracker",
                      "real cameras have no ground truth: use a tracker that looks at the images");
  if (!rig.cameras.simulated() &&
      (rig.cameras.sources.size() > s.head.cameras.size() || rig.cameras.sources.size() <= s.head.dominant_index()))
    throw ConfigError(file, rig.cameras.line, "cameras",
                      "head " + s.head.name + " has " + std::to_string(s.head.cameras.size()) +
                          " camera(s), listed in its order; the dominant one, " + s.head.dominant().name +
                          ", needs a source");
  if (rig.actuators.simulated()) return;
  for (const auto& c : rig.actuators.joints)
    if (!s.head.joint(c.joint))
      throw ConfigError(file, c.line, "actuators.joints." + c.joint,
                        "head " + s.head.name + " has no such joint (" + s.head.joint_choices() + ")");
  // What the controller will command must have a channel.
  const std::vector<JointName> needed = controller_joints(s.controller, s.head);
  for (const auto& j : needed) {
    bool mapped = false;
    for (const auto& c : rig.actuators.joints) mapped = mapped || c.joint == j;
    if (!mapped)
      throw ConfigError(file, rig.actuators.joints_line, "actuators.joints",
                        "the " + s.controller.type + " controller needs joint " + j + ", which the rig does not map");
  }
}

RunSummary run_scenario(const Scenario& scenario, const Rig& rig, const RunOptions& options) {
  check_rig(scenario, rig);
  const fs::path out = options.out_dir;
  // It must be new, or an empty folder reserved for it (gazelab run's default name); the complete OUT.partial is
  // renamed over it.
  if (fs::exists(out) && !(fs::is_directory(out) && fs::is_empty(out)))
    throw std::invalid_argument("run folder already exists: " + out.string());
  const fs::path partial = out.string() + ".partial";
  std::error_code ec;
  fs::remove_all(partial, ec);
  create_output_dir(partial, "--out", out);
  try {
    // The run folder holds what ran: the scenario, and beside it the rig it ran on (both reload as they are).
    // When the run folder lies in the working tree its files came from, the scenario names them relative to that
    // tree, the rig included (so it reruns in any clone); elsewhere it names the head absolutely and the rig as the
    // copy beside it (a rig portable_path cannot make relative).
    Scenario as_run = scenario;
    const PortablePaths portable(out);
    if (fs::path(portable_path(scenario.rig)).is_absolute()) as_run.rig = "rig.yaml";
    write_text(partial / "scenario.yaml", to_yaml(as_run));
    write_text(partial / "rig.yaml", to_yaml(rig));
    write_text(partial / "head.json",
               head_json(scenario.head, scenario.cameras.width, scenario.cameras.height, scenario.cameras.fps));
    RunSummary summary = run_in(scenario, rig, partial, options);
    nlohmann::ordered_json j;
    j["scenario"] = scenario.name;
    j["head"] = scenario.head.name;
    j["gazelab_version"] = version();
    j["git_commit"] = git_commit();
    j["sim_seconds"] = summary.sim_seconds;
    j["wall_seconds"] = summary.wall_seconds;
    j["frames"] = summary.frames;
    j["real_time_factor"] = summary.real_time_factor;
    j["setup_seconds"] = summary.setup_seconds;
    j["loop_real_time_factor"] = summary.loop_real_time_factor;
    j["physics_steps"] = summary.physics_steps;
    j["rendered_images"] = summary.rendered_images;
    for (const auto& [stage, seconds] : summary.stage_seconds) j["stage_seconds"][stage] = seconds;
    for (const auto& [stage, seconds] : summary.stage_p95_seconds) j["stage_p95_seconds"][stage] = seconds;
    j["seed"] = scenario.seed;
    j["cameras"] = {
        {"width", scenario.cameras.width}, {"height", scenario.cameras.height}, {"fps", scenario.cameras.fps}};
    j["renderer"] = summary.renderer;
    j["rig"] = rig.file.string();
    j["actuators"] = rig.actuators.type + (rig.actuators.emulated() ? " (emulated)" : "");
    if (!summary.note.empty()) j["note"] = summary.note;
    if (!summary.sensing.empty()) j["sensing"] = nlohmann::ordered_json::parse(summary.sensing);
    if (summary.line) j["line"] = line_json(*summary.line, summary.note);
    write_text(partial / "summary.json", j.dump(2) + "\n");
    // The data are complete here; a failed report must not cost them, so it is reported after the rename.
    std::string report_error;
    if (options.report) {
      if (options.progress)
        std::fprintf(stderr, "report: %s in %s ...\n",
                     options.metrics_only ? "metrics.json" : "metrics.json, the pictures and report.html", out.c_str());
      try {
        build_report(data_dir() / "scripts/report/report.py", {partial}, std::nullopt, options.metrics_only);
      } catch (const std::exception& e) {
        report_error = e.what();
      }
    }
    fs::rename(partial, out);
    if (stopped_early(summary.note))
      throw std::runtime_error("the run stopped early (" + summary.note.substr(stopped_prefix.size()) +
                               "); what it recorded is in " + out.string());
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
