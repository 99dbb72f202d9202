// The hardware side of the loop: real or recorded cameras on the wall clock, the rig's backend read once a frame is
// processed, and commands due as soon as they are made (the processing itself is the latency).

#include "gazelab/hw/video_cameras.hpp"
#include "loop_parts.hpp"

namespace gazelab::detail {
namespace {

class HardwareIo final : public Io {
 public:
  HardwareIo(const Scenario& s, const Rig& rig, std::chrono::steady_clock::time_point wall_start)
      : s_(s), rig_(rig), wall_start_(wall_start) {
    std::vector<std::string> names;
    for (const auto& c : s.head.cameras) names.push_back(c.name);
    cameras_ = std::make_unique<VideoCameras>(rig.cameras.sources, names, rig.cameras.devices(), s.cameras.width,
                                              s.cameras.height, s.cameras.fps, s.head.dominant().fovy);
    wanted_.assign(s.head.cameras.size(), true);
  }

  double now() const override {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  }
  // A one-way board cannot be asked where its servos are: the safety layer assumes the scenario's initial pose.
  double initial_position(const JointName& joint) const override {
    const auto it = s_.initial_pose.find(joint);
    return it == s_.initial_pose.end() ? 0.0 : it->second;
  }
  Intrinsics initial_intrinsics(size_t camera) const override {
    return Intrinsics::from_fovy(s_.cameras.width, s_.cameras.height, s_.head.cameras[camera].fovy);
  }
  Actuators* simulated_drives() override { return nullptr; }
  double drives_update_period() const override { return 0.0; }
  std::atomic<double>* board_clock() override { return nullptr; }
  bool renewals() const override { return false; }
  void attach(LoopParts& parts, const Perception&) override { p_ = &parts; }
  void add_perceived_columns(Columns&) override {}
  void add_sensed_columns(Columns&) override {}
  bool more(long) const override { return now() < s_.duration; }
  bool advance(long) override { return false; }
  bool sense(long, std::vector<Frame>& images, std::vector<bool>&) override {
    images = cameras_->grab(now());
    return !images.empty();
  }
  const std::vector<bool>& wanted() const override { return wanted_; }
  // Read once the frame is processed (an emulated one-way board only echoes).
  std::vector<JointState> joints_before_tracking(std::vector<Frame>&) override { return {}; }
  std::vector<JointState> joints_after_tracking(std::vector<JointState>) override { return p_->backend->read(); }
  // A recorded video's frame times run at its own pace.
  double frame_time(const std::vector<Frame>& images, size_t dominant) const override { return images[dominant].t; }
  double due(double) const override { return now(); }
  void after_control() override {
    p_->deliver(now());
    p_->actuators->tick();
  }
  const std::optional<Eigen::Vector3d>& gyro() const override { return gyro_; }
  double gyro_noise() const override { return 0.0; }
  // Hardware logs what the safety layer sent (clamped, ramped).
  double logged_command(const JointName& joint) const override { return p_->actuators->sent(joint); }
  double logged_position(const JointName& joint, const std::vector<JointState>& states) const override {
    for (const auto& st : states)
      if (st.joint == joint) return st.position;
    return std::nan("");
  }
  World* world() override { return nullptr; }
  void follow_line() override {}
  std::optional<double> run_on_after_stop(bool) override { return std::nullopt; }
  double sim_seconds() const override { return 0.0; }
  long physics_steps() const override { return 0; }
  long rendered() const override { return 0; }
  std::string renderer() const override { return rig_.cameras.type + ": " + rig_.cameras.sources[0]; }

 private:
  const Scenario& s_;
  const Rig& rig_;
  std::chrono::steady_clock::time_point wall_start_;
  std::unique_ptr<VideoCameras> cameras_;
  LoopParts* p_ = nullptr;
  std::vector<bool> wanted_;
  std::optional<Eigen::Vector3d> gyro_;  // no gyro on hardware yet
};

}  // namespace

std::unique_ptr<Io> make_hardware_io(const Scenario& s, const Rig& rig,
                                     std::chrono::steady_clock::time_point wall_start) {
  return std::make_unique<HardwareIo>(s, rig, wall_start);
}

}  // namespace gazelab::detail
