// The simulated side of the loop: the world, its stimuli, rendered cameras and drives, stepped in lockstep with
// the frames, and the columns only simulation can fill (the truth's).

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "gazelab/core/error.hpp"
#include "gazelab/core/rng.hpp"
#include "gazelab/core/units.hpp"
#include "gazelab/scenario/components.hpp"
#include "gazelab/scenario/head_file.hpp"
#include "gazelab/sim/kinematics.hpp"
#include "gazelab/sim/sim_actuators.hpp"
#include "gazelab/sim/sim_cameras.hpp"
#include "gazelab/sim/stimuli.hpp"
#include "gazelab/sim/world.hpp"
#include "gazelab/vision/logpolar.hpp"
#include "loop_parts.hpp"

namespace gazelab::detail {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> camera_names(const HeadSpec& head) {
  std::vector<std::string> out;
  for (const auto& c : head.cameras) out.push_back(c.name);
  return out;
}

// The scenes and textures of the working tree that holds the head (installed data's when none does).
fs::path models_folder(const Scenario& s) {
  const auto tree = working_tree(s.head.mjcf);
  // A folder that only holds heads (models/heads/NAME beside a scenario) has no scenes: the installed ones then.
  std::error_code ec;
  return (tree.empty() || !fs::is_directory(tree / "models/scenes", ec) ? data_dir() : tree) / "models";
}

// The world, its stimuli, rendered cameras and drives.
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

class SimIo final : public Io {
 public:
  SimIo(const Scenario& s, const Rig& rig, const RunOptions& options)
      : s_(s),
        rig_(rig),
        options_(options),
        sim_(s),
        kinematics_(s.head),
        gyro_spec_(s.head.sensor("gyro")),
        gyro_rng_(s.seed, "gyro noise"),
        frames_(std::lround(std::floor(s.duration * s.cameras.fps + 1e-9))),
        next_frame_(s.head.cameras.size(), 0.0) {
    if (gyro_spec_) gyro_noise_ = deg2rad(s.gyro.noise_deg_s >= 0 ? s.gyro.noise_deg_s : gyro_spec_->noise_deg_s);
  }

  double now() const override { return sim_.world.time(); }
  double initial_position(const JointName& joint) const override { return sim_.world.joint_position(joint); }
  Intrinsics initial_intrinsics(size_t camera) const override { return sim_.cameras->intrinsics(camera); }
  Actuators* simulated_drives() override { return sim_.drives.get(); }
  double drives_update_period() const override { return sim_.drives->update_period(); }
  std::atomic<double>* board_clock() override { return &sim_clock_; }
  bool renewals() const override { return rig_.actuators.simulated(); }

  void attach(LoopParts& parts, const Perception& perception) override {
    p_ = &parts;
    next_tick_ = now();
    // The cameras whose images anything reads: a tracker, the disparity, the video, the frame archive, a camera
    // fault (it repeats an image), an observer that looks at them. Only those are rendered; the others' frames carry
    // time, intrinsics and truth alone, and the log is the same either way (nothing rendered feeds back).
    wanted_.assign(s_.head.cameras.size(), true);
    if (!s_.record_video && !s_.record_frames && s_.faults.empty() &&
        !(options_.on_frame && options_.observer_reads_images))
      for (size_t c = 0; c < wanted_.size(); ++c) wanted_[c] = perception.reads_image(c);
    render_all_ = std::all_of(wanted_.begin(), wanted_.end(), [](bool w) { return w; });
    dominant_ = perception.dominant_index();
  }

  void add_perceived_columns(Columns& columns) override {
    std::vector<std::string> gaze;
    for (const auto& c : s_.head.cameras) gaze.push_back(c.log_prefix + "_gaze_err_deg");
    columns.add(gaze, [this](std::vector<double>& out) {
      for (size_t c = 0; c < s_.head.cameras.size(); ++c) {
        const Frame* f = c < images_->size() ? &(*images_)[c] : nullptr;
        out.push_back(f && f->truth && sim_.stimuli.has_target() ? rad2deg(f->truth->angle) : std::nan(""));
      }
    });
    // Log-polar cameras: where the truth falls on the sensor, (ring, sector).
    for (size_t c = 0; c < s_.head.cameras.size(); ++c)
      if (const CameraSpec& cam = s_.head.cameras[c]; cam.projection == "logpolar") {
        auto retina = std::make_shared<LogPolarSampler>(s_.cameras.width, s_.cameras.height, layout_of(cam));
        columns.add({cam.log_prefix + "_truth_ring", cam.log_prefix + "_truth_sector"},
                    [this, c, retina](std::vector<double>& out) {
                      std::optional<LogPolarCell> cell;
                      if (c < images_->size())
                        if (const auto px = (*images_)[c].truth_pixel()) cell = retina->cell_of(*px);
                      out.push_back(cell ? cell->ring : std::nan(""));
                      out.push_back(cell ? cell->sector : std::nan(""));
                    });
      }
  }

  void add_sensed_columns(Columns& columns) override {
    // The gyro, read at its own rate, faults and all.
    if (gyro_spec_)
      columns.add({"gyro_x", "gyro_y", "gyro_z"}, [this](std::vector<double>& out) {
        for (int i = 0; i < 3; ++i) out.push_back(gyro_sample_ ? (*gyro_sample_)[i] : std::nan(""));
      });
    columns.add({"retinal_slip_deg_s", "jacobian_error"}, [this](std::vector<double>& out) {
      out.push_back(retinal_slip());
      const auto learned = p_->controller->learned_jacobians();
      out.push_back(learned.empty() ? std::nan("") : jacobian_error(learned.front()));
    });
    // Each further learned Jacobian (a second eye's): <prefix>_jacobian_error.
    const auto learned = p_->controller->learned_jacobians();
    for (size_t i = 1; i < learned.size(); ++i)
      if (learned[i].camera != learned.front().camera && learned[i].camera < s_.head.cameras.size())
        columns.add(s_.head.cameras[learned[i].camera].log_prefix + "_jacobian_error", [this, i] {
          const auto now = p_->controller->learned_jacobians();
          return i < now.size() ? jacobian_error(now[i]) : std::nan("");
        });
    // Zoom lenses: each one's field of view.
    for (size_t c = 0; c < s_.head.cameras.size(); ++c)
      if (sim_.zoom_joints[c])
        columns.add(s_.head.cameras[c].log_prefix + "_zoom_fovy_deg",
                    [this, c] { return rad2deg(sim_.world.camera_fovy(sim_.camera_ids[c])); });
    // A person: the nose in the rig frame, and how far the face is turned from each camera (0 frontal).
    if (s_.stimulus_spec().type == StimulusType::person) {
      columns.add({"nose_truth_x", "nose_truth_y", "nose_truth_z"}, [this](std::vector<double>& out) {
        const Eigen::Vector3d nose = sim_.stimuli.in_reference(sim_.stimuli.target_position(sim_.world));
        out.insert(out.end(), {nose.x(), nose.y(), nose.z()});
      });
      std::vector<std::string> angles;
      for (const auto& c : s_.head.cameras) angles.push_back(c.log_prefix + "_face_angle_deg");
      columns.add(angles, [this](std::vector<double>& out) {
        for (size_t c = 0; c < s_.head.cameras.size(); ++c)
          out.push_back(
              rad2deg(sim_.stimuli.facing_angle(sim_.world, sim_.world.camera_pose(sim_.camera_ids[c]).position)));
      });
    }
  }

  bool more(long k) const override { return k < frames_; }

  bool advance(long k) override {
    // Lockstep: physics up to this frame, commands delivered and sent on the line's cadence on the way.
    const double t_frame = static_cast<double>(k) / s_.cameras.fps;
    World& world = sim_.world;
    const double dt = world.timestep();
    auto& board = p_->connection.board;
    while (world.time() < t_frame - 0.5 * dt) {
      if (board && world.time() >= options_.unplug_at) board.reset();  // the board's cable is pulled
      if (p_->delay.has_due(world.time())) p_->deliver(world.time());
      // Renewals of the frame's commands, if the controller makes any: each servo takes the latest on its own slot
      // of the line. (Sent once a round to a serial board, they reached its servos staler than a frame's.)
      if (renewals() && world.time() >= s_.controller_start - 1e-9 && !p_->guard.hold())
        if (auto renewed = p_->controller->between_frames(world.time()); !renewed.empty()) {
          p_->delay.push(world.time(), std::move(renewed));
          p_->deliver(world.time());
        }
      if (world.time() >= next_tick_ - 1e-9) {  // one round of commands per update period
        p_->actuators->tick();
        next_tick_ += p_->tick_period;
      }
      follow_line();
      sim_.stimuli.update(world, world.time());
      if (s_.disturbance.enabled())
        world.drive_kinematic(s_.disturbance.joint, s_.disturbance.angle(world.time()),
                              s_.disturbance.rate(world.time()));
      sim_.drives->advance();
      world.step();
      sim_clock_ = world.time();
      ++steps_;
      sample_gyro(world.time());
    }
    world.forward();  // camera poses and sites at this instant
    sim_.apply_zoom(s_);
    return true;
  }

  bool sense(long k, std::vector<Frame>& images, std::vector<bool>& fresh) override {
    images_ = &images;
    const double t_frame = static_cast<double>(k) / s_.cameras.fps;
    // Due by nominal frame times: the physics clock lands within half a step of them.
    for (size_t c = 0; c < fresh.size(); ++c) fresh[c] = t_frame >= next_frame_[c] - 1e-6;
    if (render_all_ && std::all_of(fresh.begin(), fresh.end(), [](bool f) { return f; })) {
      images = sim_.cameras->grab(now());
    } else {
      for (size_t c = 0; c < fresh.size(); ++c)
        if (fresh[c]) images[c] = wanted_[c] ? sim_.cameras->render(c, now()) : sim_.cameras->unrendered(c, now());
    }
    for (size_t c = 0; c < fresh.size(); ++c)
      if (fresh[c]) {
        next_frame_[c] += 1.0 / s_.cameras.rate_of(s_.head.cameras[c].name);
        rendered_ += wanted_[c];
      }
    return true;
  }
  const std::vector<bool>& wanted() const override { return wanted_; }

  // The simulated head's sensors, read at the frame (nothing moves until the physics steps again), placing each
  // camera for the trackers.
  std::vector<JointState> joints_before_tracking(std::vector<Frame>& images) override {
    auto states = sim_.drives->read();
    const auto poses = kinematics_.camera_poses(states);
    for (size_t c = 0; c < images.size() && c < poses.size(); ++c) images[c].pose = poses[c];
    return states;
  }
  std::vector<JointState> joints_after_tracking(std::vector<JointState> states) override { return states; }
  double frame_time(const std::vector<Frame>&, size_t) const override { return now(); }
  // The scenario's processing latency delays the commands.
  double due(double t) const override { return t + s_.latency; }
  void after_control() override {}
  const std::optional<Eigen::Vector3d>& gyro() const override { return gyro_sample_; }
  double gyro_noise() const override { return gyro_noise_; }
  // Simulation logs what the controller commanded.
  double logged_command(const JointName& joint) const override {
    const auto it = p_->commanded.find(joint);
    return it == p_->commanded.end() ? 0.0 : it->second;
  }
  double logged_position(const JointName& joint, const std::vector<JointState>&) const override {
    return sim_.world.joint_position(joint);
  }
  World* world() override { return &sim_.world; }

  // What the board was last told drives the simulated head.
  void push_decoded() {
    std::vector<JointCommand> decoded;  // positions or rates, as the board's protocol carries them
    for (const auto& c : rig_.actuators.joints)
      if (auto command = p_->connection.board->decoded_command(c)) decoded.push_back(*command);
    sim_.drives->write(decoded);
  }

  void follow_line() override {
    auto& board = p_->connection.board;
    if (!board) return;
    // The simulated head's encoders, for a board that reports them (what its next read answers).
    for (const auto& st : sim_.drives->read())
      for (const auto& c : rig_.actuators.joints)
        if (c.joint == st.joint) board->report_state(c, st.position, st.velocity);
    // Every byte on the line decoded before the head moves on (counted in bytes: a fault may drop or garble
    // packets).
    const long sent = p_->connection.line->bytes_written();
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (board->bytes_taken() < sent) {
      if (std::chrono::steady_clock::now() > deadline)
        throw TransportError(p_->connection.backend->transport().describe() + ": the board stopped reading");
      std::this_thread::sleep_for(std::chrono::microseconds(50));
    }
    if (sent == bytes_seen_) return;
    bytes_seen_ = sent;
    push_decoded();
  }

  // A run the line stopped: the simulated head runs on half a second with what the emulated board makes of it (a
  // servo board holds its last positions, a Dynamixel bus stops once its watchdog bites, or turns on without one;
  // a board whose cable was pulled keeps what it last decoded), to say whether the head came to rest.
  std::optional<double> run_on_after_stop(bool stopped) override {
    if (!rig_.actuators.drives_simulation() || !stopped) return std::nullopt;
    const double until = sim_.world.time() + 0.5;
    while (sim_.world.time() < until) {
      if (p_->connection.board) push_decoded();
      sim_.drives->advance();
      sim_.world.step();
      sim_clock_ = sim_.world.time();
      std::this_thread::sleep_for(std::chrono::microseconds(100));  // the board's thread runs on this clock
    }
    double top = 0.0;
    for (const auto& st : sim_.drives->read()) top = std::max(top, std::abs(st.velocity));
    return rad2deg(top);
  }

  double sim_seconds() const override { return sim_.world.time(); }
  long physics_steps() const override { return steps_; }
  long rendered() const override { return rendered_; }
  std::string renderer() const override { return sim_.cameras->context_description(); }

 private:
  void sample_gyro(double t) {
    if (!gyro_spec_ || t < next_gyro_ - 1e-9) return;
    next_gyro_ += 1.0 / gyro_spec_->rate;
    const bool stalled = s_.gyro.stall_at >= 0 && t >= s_.gyro.stall_at;
    if (stalled && s_.gyro.stall == GyroSettings::Stall::drop) return p_->guard.gyro_missing();  // silent: none
    if (!stalled || !gyro_reading_) {  // (stalled, it repeats its last reading)
      Eigen::Vector3d w = sim_.world.gyro(gyro_spec_->site).value_or(Eigen::Vector3d::Zero());
      if (gyro_noise_ > 0)
        for (int i = 0; i < 3; ++i) w[i] += gyro_rng_.normal(0.0, gyro_noise_);
      gyro_reading_ = w;
    }
    gyro_sample_ = p_->guard.gyro(*gyro_reading_, t, gyro_spec_->rate, gyro_noise_);
    auto commands = p_->controller->on_gyro(t, *gyro_sample_, sim_.drives->read());
    if (!commands.empty()) p_->delay.push(t, std::move(commands));
  }

  // The target's angular speed in the dominant camera (deg/s), from its direction now and at the previous frame.
  double retinal_slip() {
    const double t = now(), dt = t - last_slip_t_;
    last_slip_t_ = t;
    if (!sim_.stimuli.has_target()) return std::nan("");
    const CameraPose pose = sim_.world.camera_pose(sim_.camera_ids[dominant_]);
    const Eigen::Vector3d d =
        (pose.rotation.transpose() * (sim_.stimuli.target_position(sim_.world) - pose.position)).normalized();
    const std::optional<Eigen::Vector3d> before = last_direction_;
    last_direction_ = d;
    if (!before || dt <= 0) return std::nan("");
    return rad2deg(std::acos(std::clamp(d.dot(*before), -1.0, 1.0)) / dt);
  }

  // How far a learned inverse image Jacobian is from the true one at this pose, for the target where it is now:
  // ||C - J^+||_F / ||J^+||_F; nan where there is no target.
  double jacobian_error(const LearnedJacobian& learned) const {
    const auto& K = p_->intrinsics;
    if (!sim_.stimuli.has_target() || learned.camera >= K.size()) return std::nan("");
    const Eigen::MatrixXd J = sim_.world.image_jacobian(sim_.camera_ids[learned.camera], K[learned.camera],
                                                        sim_.stimuli.target_position(sim_.world), learned.joints);
    const Eigen::MatrixXd truth = J.completeOrthogonalDecomposition().pseudoInverse();
    if (truth.rows() != learned.C.rows() || truth.cols() != learned.C.cols() || truth.norm() == 0) return std::nan("");
    return (learned.C - truth).norm() / truth.norm();
  }

  const Scenario& s_;
  const Rig& rig_;
  const RunOptions& options_;
  std::atomic<double> sim_clock_{0.0};  // the simulated time, for an emulated board's own clock
  Simulation sim_;
  HeadKinematics kinematics_;
  LoopParts* p_ = nullptr;
  const SensorSpec* gyro_spec_;
  double gyro_noise_ = 0.0;
  Rng gyro_rng_;
  std::optional<Eigen::Vector3d> gyro_sample_, gyro_reading_;  // what the loop uses, and what the sensor said
  double next_gyro_ = 0.0;
  long frames_;
  double next_tick_ = 0.0;
  long steps_ = 0;
  std::vector<bool> wanted_;
  bool render_all_ = true;
  size_t dominant_ = 0;
  long rendered_ = 0;
  std::vector<double> next_frame_;  // s, when each camera's next frame is due
  const std::vector<Frame>* images_ = nullptr;
  std::optional<Eigen::Vector3d> last_direction_;  // the target's direction at the previous frame, for the slip
  double last_slip_t_ = 0.0;
  long bytes_seen_ = 0;
};

}  // namespace

std::unique_ptr<Io> make_sim_io(const Scenario& s, const Rig& rig, const RunOptions& options) {
  return std::make_unique<SimIo>(s, rig, options);
}

}  // namespace gazelab::detail
