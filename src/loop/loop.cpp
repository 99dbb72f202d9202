#include "gazelab/loop/loop.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <fstream>
#include <stdexcept>
#include <utility>

#include "gazelab/hw/urdf_limits.hpp"
#include "gazelab/report/frame_archive.hpp"
#include "gazelab/report/recorder.hpp"
#include "gazelab/scenario/components.hpp"
#include "gazelab/vision/tracker.hpp"
#include "loop_parts.hpp"

namespace gazelab {

namespace detail {
void LoopParts::deliver(double t) {
  for (auto& commands : delay.pop_due(t)) {
    actuators->write(commands);
    for (const auto& c : commands) commanded[c.joint] = c.value;
  }
}
}  // namespace detail

namespace {

std::vector<std::string> log_prefixes(const HeadSpec& head) {
  std::vector<std::string> out;
  for (const auto& c : head.cameras) out.push_back(c.log_prefix);
  return out;
}

std::unique_ptr<detail::Io> make_io(const Scenario& s, const Rig& rig, const RunOptions& options,
                                    std::chrono::steady_clock::time_point start) {
  if (rig.cameras.simulated()) return detail::make_sim_io(s, rig, options);
  return detail::make_hardware_io(s, rig, start);
}

}  // namespace

struct Loop::Parts {
  Parts(const Scenario& s, const Rig& rig, const std::filesystem::path& dir, const RunOptions& options)
      : wall_start(std::chrono::steady_clock::now()),
        io(make_io(s, rig, options, wall_start)),
        parts(s, rig, dir, options),
        frames(std::lround(std::floor(s.duration * s.cameras.fps + 1e-9))) {
    connect();
    build_control();
    perception = std::make_unique<detail::Perception>(s, s.head.cameras.size(), s.cameras.width, s.cameras.height);
    io->attach(parts, *perception);
    if (s.record_frames)
      for (const auto& c : s.head.cameras) archives.emplace_back(dir / "frames" / c.name);
    add_columns();
    recorder = std::make_unique<Recorder>(dir, parts.joints, log_prefixes(s.head), s.cameras.fps, s.record_video,
                                          columns.names());
    images.resize(s.head.cameras.size());
    last_t = -1.0 / s.cameras.fps;  // one frame period before the first frame
    loop_start = std::chrono::steady_clock::now();
  }

  // Actuate: the simulated drives, or a serial board (emulated on a pty, or real). In simulation the emulated
  // board's decoded positions drive the simulated servos: hardware in the loop, every command as real bytes.
  void connect() {
    const Scenario& s = parts.s;
    const Rig& rig = parts.rig;
    parts.backend = io->simulated_drives();
    parts.tick_period = io->drives_update_period();
    if (!rig.actuators.simulated()) {
      parts.connection = connect_rig(rig, s.head.urdf, s.seed);
      if (parts.connection.faults) parts.connection.faults->set_clock([this] { return io->now(); });
      if (parts.connection.board && io->board_clock()) parts.connection.board->follow_clock(io->board_clock());
      parts.backend = parts.connection.backend.get();
      parts.tick_period = rig.actuators.update_period;
    }
    for (const auto& j : s.head.joints)
      for (const auto& c : parts.backend->capabilities())
        if (c.joint == j.name) parts.joints.push_back(j.name);
    for (const auto& j : parts.joints) parts.assumed[j] = io->initial_position(j);
    parts.commanded = parts.assumed;  // the pose it starts from, until commanded
    for (size_t c = 0; c < s.head.cameras.size(); ++c) parts.intrinsics.push_back(io->initial_intrinsics(c));
  }

  // The controller is built against what the backend can do, and its needs are checked before anything moves.
  void build_control() {
    const Scenario& s = parts.s;
    // The simulated drives take renewals of a frame's commands between frames (on every physics step); a serial
    // board does not (the loop does not know its servos' slots on the line).
    parts.controller = make_controller(s.controller, {.head = s.head,
                                                      .caps = parts.backend->capabilities(),
                                                      .initial = parts.assumed,
                                                      .cameras = parts.intrinsics,
                                                      .tracker = &s.tracker,
                                                      .latency = s.latency,
                                                      .frame_period = 1.0 / s.cameras.fps,
                                                      .between_frames = io->renewals()});
    SafetyOptions safety;
    safety.rest = s.head.rest;
    safety.stale_after = parts.rig.actuators.stale_after_ms / 1000.0;
    const bool serial = parts.connection.backend != nullptr;
    parts.actuators = std::make_unique<SafeActuators>(
        *parts.backend, read_urdf_limits(s.head.urdf), s.head.joint_names(), parts.controller->required_joints(),
        [this] { return io->now(); }, safety, serial ? std::optional(parts.assumed) : std::nullopt);
  }

  // The log's extra columns, each source's names beside its values.
  void add_columns() {
    perception->add_columns(columns);
    io->add_perceived_columns(columns);
    const GazeController& controller = *parts.controller;
    const size_t n = controller.diagnostic_names().size();
    columns.add(controller.diagnostic_names(), [&controller, n](std::vector<double>& out) {
      auto values = controller.diagnostics();
      values.resize(n, std::nan(""));
      out.insert(out.end(), values.begin(), values.end());
    });
    // 1 while the safety layer has stopped the drive (its commands went stale).
    columns.add("safety_stopped", [this] { return parts.actuators->stopped() ? 1.0 : 0.0; });
    io->add_sensed_columns(columns);
  }

  void step();
  void record(double t, const std::vector<JointState>& states, const std::vector<bool>& fresh);
  void show_progress(double t);

  std::chrono::steady_clock::time_point wall_start, loop_start;
  std::unique_ptr<detail::Io> io;  // (declared first, so the world and its clocks outlive the board)
  detail::LoopParts parts;
  std::unique_ptr<detail::Perception> perception;
  std::deque<FrameArchiveWriter> archives;  // (each owns its PNG thread: not movable)
  Columns columns;
  std::unique_ptr<Recorder> recorder;
  detail::StageClock clock;
  const long frames;
  long k = 0;
  std::string note;
  bool head_still = true;
  double last_t = -1.0;
  std::vector<Frame> images;
  std::vector<JointState> last_states;
  LogRow row;
  int printed_decile = -1;
  bool finished = false;
  const bool progress_in_place = isatty(fileno(stderr)) != 0;
};

void Loop::Parts::step() {
  const Scenario& s = parts.s;
  const RunOptions& options = parts.options;
  clock.start();
  if (io->advance(k)) clock.lap("physics");
  // Sense: every camera whose frame is due (all of them at one rate: one render, one readback).
  std::vector<bool> fresh(s.head.cameras.size(), true);
  if (!io->sense(k, images, fresh)) {
    note = "the video ended";
    return;
  }
  parts.guard.cameras(images, fresh, io->now(), io->wanted());  // a frozen or stopped camera is not fresh
  clock.lap("render");
  std::vector<JointState> states = io->joints_before_tracking(images);
  perception->head_still(head_still);
  perception->see(images, fresh, clock);
  parts.guard.targets(perception->targets(), io->now());  // an estimate that is not a number is none
  const auto& targets = std::as_const(*perception).targets();
  const double t = io->frame_time(images, perception->dominant_index());
  const double frame_dt = t - last_t;  // since the previous frame (one frame period on the first)
  for (size_t c = 0; c < images.size() && c < parts.intrinsics.size(); ++c) parts.intrinsics[c] = images[c].K;
  states = io->joints_after_tracking(std::move(states));
  // Still: no joint turning and, with a gyro, the head not turned by anything else (the torso) either.
  constexpr double kStillRate = 0.02;  // rad/s (1.1 deg/s, 0.2 px a frame on the Babybot): slower counts as still
  const auto& gyro = io->gyro();
  head_still = !gyro || gyro->norm() < std::max(kStillRate, 4.0 * std::sqrt(3.0) * io->gyro_noise());
  for (const auto& st : states) head_still = head_still && std::abs(st.velocity) < kStillRate;
  if (parts.guard.hold()) {
    parts.guard.held();  // nothing new to act on: no command, and the safety layer holds the head once stale
  } else if (t >= s.controller_start - 1e-9) {
    auto commands = parts.controller->update({.t = t,
                                              .dt = frame_dt,
                                              .targets = targets,
                                              .cameras = parts.intrinsics,
                                              .joints = states,
                                              .disparity = perception->disparity(),
                                              .point3d = std::nullopt,
                                              .gyro = gyro});
    if (!commands.empty()) parts.delay.push(io->due(t), std::move(commands));
  }
  last_t = t;
  io->after_control();
  clock.lap("control");
  last_states = states;
  record(t, states, fresh);
  if (options.on_frame)
    options.on_frame({row, parts.joints, images, targets, columns.names(), io->world(), &perception->dominant()});
  if (k == frames / 2)  // one frame of the dominant tracker's inner pictures, for the report
    perception->dominant().write_report_pictures(images[perception->dominant_index()], parts.dir);
  if (options.progress) show_progress(t);
  ++k;
}

void Loop::Parts::record(double t, const std::vector<JointState>& states, const std::vector<bool>& fresh) {
  row.t = t;
  row.command.clear();
  row.position.clear();
  for (const auto& j : parts.joints) {
    row.command.push_back(io->logged_command(j));
    row.position.push_back(io->logged_position(j, states));
  }
  row.truth.assign(parts.s.head.cameras.size(), std::nullopt);
  for (size_t c = 0; c < images.size() && c < row.truth.size(); ++c) row.truth[c] = images[c].truth_pixel();
  perception->estimates(row);
  columns.fill(row.extra);
  recorder->write(row);
  for (size_t c = 0; c < archives.size() && c < images.size(); ++c)
    if (fresh[c]) archives[c].add(images[c]);
  clock.lap("log");
  recorder->video_frame(images, perception->targets());
  clock.lap("video");
}

void Loop::Parts::show_progress(double t) {
  // On a terminal the line updates in place every 30 frames; elsewhere (a CI log, a pipe) one line per 10%.
  const double duration = parts.s.duration;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const int percent = static_cast<int>(100 * std::min(1.0, t / duration));
  const bool last = k + 1 == frames;
  if (progress_in_place ? (k % 30 == 0 || last) : (percent / 10 > printed_decile || last)) {
    std::fprintf(stderr, "%s[%3d%%] t = %6.2f / %.2f s, %.1fx real time%s", progress_in_place ? "\r" : "", percent, t,
                 duration, wall > 0 ? t / wall : 0.0, progress_in_place ? " " : "\n");
    printed_decile = percent / 10;
  }
}

Loop::Loop(const Scenario& scenario, const Rig& rig, const std::filesystem::path& dir, const RunOptions& options)
    : p_(std::make_unique<Parts>(scenario, rig, dir, options)) {}

Loop::~Loop() {
  // The observer's end comes before the world's, however the loop ends.
  if (!p_->finished && p_->parts.options.on_end) try {
      p_->parts.options.on_end();
    } catch (...) {  // an observer's clean-up does not hide why the run ended
    }
}

bool Loop::running() const {
  return p_->note.empty() && p_->io->more(p_->k) &&
         !(p_->parts.options.interrupt && p_->parts.options.interrupt->load());
}

void Loop::step() {
  try {
    p_->step();
  } catch (const std::exception& e) {
    // Whatever failed, the head goes to rest at finish() (where the line still carries it), and what ran is kept.
    p_->note = std::string(stopped_prefix) + e.what();
  }
}

void Loop::command(std::vector<JointCommand> commands) {
  if (!commands.empty()) p_->parts.delay.push(p_->io->due(p_->last_t), std::move(commands));
}

long Loop::frames_done() const { return p_->k; }
double Loop::time() const { return p_->last_t; }
const std::vector<Frame>& Loop::frames() const { return p_->images; }
const std::vector<Target>& Loop::targets() const { return p_->perception->targets(); }
const std::vector<JointState>& Loop::joints() const { return p_->last_states; }
const std::optional<Eigen::Vector3d>& Loop::gyro() const { return p_->io->gyro(); }
std::vector<JointCapabilities> Loop::capabilities() const { return p_->parts.backend->capabilities(); }
const std::string& Loop::note() const { return p_->note; }
const LogRow& Loop::row() const { return p_->row; }
const std::vector<std::string>& Loop::column_names() const { return p_->columns.names(); }

RunSummary Loop::finish() {
  Parts& p = *p_;
  if (p.note.empty() && p.parts.options.interrupt && p.parts.options.interrupt->load() && p.io->more(p.k))
    p.note = "interrupted";
  const bool stopped = stopped_early(p.note);
  std::string rest = "sent";
  try {
    p.parts.actuators->rest();
    p.io->follow_line();
  } catch (const std::exception& e) {
    rest = std::string("not sent: ") + e.what();  // the line is gone: what the board last took holds
  }
  const std::optional<double> top_speed_after = p.io->run_on_after_stop(stopped);
  if (p.parts.options.progress && p.progress_in_place) std::fprintf(stderr, "\n");
  // The writers' last jobs (the video's last frames, the last PNGs, the frame indexes): a failure there stops the
  // run as one in the loop does, and what was written is kept.
  auto finish_writer = [&p](auto& writer) {
    try {
      writer.finish();
    } catch (const std::exception& e) {
      if (!stopped_early(p.note)) p.note = std::string(stopped_prefix) + e.what();
    }
  };
  finish_writer(*p.recorder);
  for (auto& a : p.archives) finish_writer(a);
  if (const std::string learned = p.parts.controller->learned_state(); !learned.empty())
    write_text_file(p.parts.dir / "learned.json", learned);

  RunSummary summary;
  const auto end = std::chrono::steady_clock::now();
  summary.sim_seconds = p.io->sim_seconds();
  summary.wall_seconds = std::chrono::duration<double>(end - p.wall_start).count();
  summary.setup_seconds = std::chrono::duration<double>(p.loop_start - p.wall_start).count();
  const double loop_seconds = std::chrono::duration<double>(end - p.loop_start).count();
  summary.loop_real_time_factor = loop_seconds > 0 ? summary.sim_seconds / loop_seconds : 0.0;
  summary.frames = p.k;
  summary.note = p.note;
  summary.physics_steps = p.io->physics_steps();
  summary.rendered_images = p.io->rendered();
  summary.real_time_factor = summary.wall_seconds > 0 ? summary.sim_seconds / summary.wall_seconds : 0.0;
  summary.renderer = p.io->renderer();
  summary.stage_seconds = p.clock.totals();
  summary.stage_p95_seconds = p.clock.p95();
  summary.sensing = p.parts.guard.report().dump();
  const SerialConnection& connection = p.parts.connection;
  if (connection.faults) write_text_file(p.parts.dir / "line_sent.txt", connection.faults->sent_text());
  if (const SerialServoBackend* serial = connection.backend.get()) {
    RunSummary::Line& line = summary.line.emplace();
    line.rest = rest;
    line.top_speed_after_deg_s = top_speed_after;
    line.host = serial->line_errors();
    if (connection.board) line.device = connection.board->line_errors();
    if (connection.faults)
      for (size_t i = 0; i < connection.faults->faults().size(); ++i)
        line.faults.emplace_back(connection.faults->faults()[i], connection.faults->hits()[i]);
  }
  // The observer's end before the world's.
  p.finished = true;
  if (p.parts.options.on_end) try {
      p.parts.options.on_end();
    } catch (...) {
    }
  return summary;
}

}  // namespace gazelab
