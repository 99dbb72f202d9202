// Speed of the testbed core: render + readback per camera, physics steps, and the default scenario's real-time
// factor beside the floor (a bare loop of mj_step, render and readback for the same cameras at the same rate).

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <filesystem>

#include "gazelab/loop/runner.hpp"
#include "gazelab/scenario/components.hpp"
#include "gazelab/scenario/head_file.hpp"
#include "gazelab/sim/sim_actuators.hpp"
#include "gazelab/sim/sim_cameras.hpp"
#include "gazelab/sim/stimuli.hpp"
#include "gazelab/vision/democratic_tracker.hpp"
#include "gazelab/vision/gabor_vergence.hpp"
#include "gazelab/vision/opencv_tracker.hpp"

namespace gazelab {
namespace {

namespace fs = std::filesystem;

const HeadSpec& uc9() {
  static const HeadSpec head = load_head("uc9");
  return head;
}

StimulusSpec pendulum() {
  StimulusSpec s;
  s.type = StimulusType::pendulum;
  return s;
}

std::unique_ptr<World> pendulum_world() {
  return std::make_unique<World>(SceneSpec{.models_dir = data_dir() / "models",
                                           .head_file = uc9().mjcf,
                                           .joints = uc9().joint_names(),
                                           .stimulus_mjcf = Stimuli::mjcf(pendulum()),
                                           .timestep = 0.001,
                                           .lighting = {}});
}

void BM_RenderReadback(benchmark::State& state) {
  auto world = pendulum_world();
  SimCameras cameras(*world, {"left_eye"}, static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state) {
    Frame f = cameras.render(0, 0.0);
    benchmark::DoNotOptimize(f.image.data);
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
// Real time: llvmpipe renders on worker threads, so the calling thread's CPU time undercounts.
BENCHMARK(BM_RenderReadback)
    ->Args({160, 120})
    ->Args({320, 240})
    ->Args({640, 480})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

void BM_PhysicsStep(benchmark::State& state) {
  auto world = pendulum_world();
  SimActuators servos(*world, make_drives(uc9(), *world));
  for (auto _ : state) {
    servos.advance();
    world->step();
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PhysicsStep);

// A head's floor: what any loop with its cameras must pay. The scenario's scene as the run sets it up (head at its
// initial pose, stimulus placed and moving, the same step), its cameras at their resolution and rates, and nothing
// else: mj_step up to each frame, then every due camera rendered side by side in one off-screen buffer and read
// back once (as the stack does; one readback per camera when they do not fit). A software renderer's cost follows
// what is in view, so the stimulus is where the run puts it.
double floor_real_time_factor(const Scenario& s) {
  World world({.models_dir = data_dir() / "models",
               .head_file = s.head.mjcf,
               .joints = s.head.joint_names(),
               .stimulus_mjcf = Stimuli::mjcf(s.stimulus_spec()),
               .timestep = s.timestep,
               .lighting = s.lighting});
  for (const auto& [joint, q] : s.initial_pose) world.set_joint_position(joint, q);
  world.forward();
  std::vector<std::string> names;
  for (const auto& c : s.head.cameras) names.push_back(c.name);
  const int width = s.cameras.width, height = s.cameras.height;
  SimCameras cameras(world, names, width, height);  // owns the GL context and scene
  Stimuli stimuli(s.stimulus_spec(), s.seed);
  const size_t dom = s.head.dominant_index();
  stimuli.place(world, world.camera_pose(world.camera_id(names[dom])), cameras.intrinsics(dom));
  mjModel* m = world.model();
  mjData* d = world.data();
  mjvScene scene;
  mjvCamera cam;
  mjvOption opt;
  mjrContext con;
  mjv_defaultScene(&scene);
  mjv_defaultCamera(&cam);
  mjv_defaultOption(&opt);
  mjr_defaultContext(&con);
  mjv_makeScene(m, &scene, 2000);
  mjr_makeContext(m, &con, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &con);
  scene.flags[mjRND_SHADOW] = scene.flags[mjRND_REFLECTION] = scene.flags[mjRND_SKYBOX] = 0;
  cam.type = mjCAMERA_FIXED;
  const int n = static_cast<int>(names.size());
  const bool side_by_side = n * width <= m->vis.global.offwidth;
  std::vector<unsigned char> rgb(static_cast<size_t>(n) * width * height * 3);
  std::vector<double> next(names.size(), 0.0);
  std::vector<int> ids;
  for (const auto& name : names) ids.push_back(world.camera_id(name));
  const double period = 1.0 / s.cameras.fps;
  const long frames = std::lround(std::floor(s.duration * s.cameras.fps + 1e-9));
  const auto start = std::chrono::steady_clock::now();
  for (long k = 0; k < frames; ++k) {
    const double t = k * period;
    while (d->time < t - 0.5 * m->opt.timestep) {
      stimuli.update(world, d->time);
      mj_step(m, d);
    }
    int drawn = 0;
    for (int i = 0; i < n; ++i) {
      if (t < next[i] - 1e-6) continue;
      next[i] += 1.0 / s.cameras.rate_of(names[i]);
      cam.fixedcamid = ids[i];
      if (drawn == 0)
        mjv_updateScene(m, d, &opt, nullptr, &cam, mjCAT_ALL, &scene);
      else
        mjv_updateCamera(m, d, &cam, &scene);
      const mjrRect viewport{side_by_side ? drawn * width : 0, 0, width, height};
      mjr_render(viewport, &scene, &con);
      ++drawn;
      if (!side_by_side) mjr_readPixels(rgb.data(), nullptr, viewport, &con);
    }
    if (side_by_side && drawn > 0) mjr_readPixels(rgb.data(), nullptr, mjrRect{0, 0, drawn * width, height}, &con);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  mjr_freeContext(&con);
  mjv_freeScene(&scene);
  return d->time / wall;
}

Scenario shipped(const char* name, const std::vector<std::string>& overrides = {}) {
  return load_scenario(data_dir() / "scenarios" / name, overrides);
}

RunSummary stack_run(const Scenario& s) {
  const fs::path out = fs::temp_directory_path() / ("gazelab-bench-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const RunSummary summary = run_scenario(s, load_rig(s.rig), {.out_dir = out});
  fs::remove_all(out);
  return summary;
}

// A head's main scenario through the whole stack, as shipped (its trackers, controller, video and log; the report is
// left out), against that head's floor. Each iteration runs both, and each figure is the best of the iterations:
// other load on a 2-core machine only ever slows a run. rtf_stack counts the whole run, set-up included; the
// overhead compares the loop with the floor's loop. ms_<stage>: the loop's wall time per frame in each stage;
// p95_ms_<stage>: its 95th percentile over the frames.
// scripts/bench_table.py runs these and writes the README's table.
void BM_HeadVsFloor(benchmark::State& state, const char* name, std::vector<std::string> overrides) {
  const Scenario s = shipped(name, overrides);
  RunSummary stack;
  double floor = 0;
  for (auto _ : state) {
    const RunSummary run = stack_run(s);
    if (run.loop_real_time_factor > stack.loop_real_time_factor) stack = run;
    floor = std::max(floor, floor_real_time_factor(s));
  }
  state.counters["rtf_stack"] = stack.real_time_factor;
  state.counters["rtf_stack_loop"] = stack.loop_real_time_factor;
  state.counters["setup_s"] = stack.setup_seconds;
  state.counters["rtf_floor"] = floor;
  state.counters["overhead_pct"] = 100.0 * (floor / stack.loop_real_time_factor - 1.0);
  for (const auto& [stage, seconds] : stack.stage_seconds)
    state.counters["ms_" + stage] = 1000.0 * seconds / std::max<long>(1, stack.frames);
  for (const auto& [stage, seconds] : stack.stage_p95_seconds) state.counters["p95_ms_" + stage] = 1000.0 * seconds;
}
// uc9: the README's default (DI, partitioned control, vergence, video), and the truth tracker's watch run.
BENCHMARK_CAPTURE(BM_HeadVsFloor, uc9_pendulum, "uc9_pendulum.yaml", {})
    ->Iterations(5)
    ->UseRealTime()
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(BM_HeadVsFloor, uc9_pendulum_watch, "uc9_pendulum_watch.yaml", {})
    ->Iterations(5)
    ->UseRealTime()
    ->Unit(benchmark::kSecond);
// The Babybot with everything on: two 256x256 log-polar colour-tracked eyes at 25 Hz, a 200 Hz gyro, five DC drives;
// 10 of its 30 s.
BENCHMARK_CAPTURE(BM_HeadVsFloor, babybot_track_best, "babybot_track_best.yaml", {"duration=10"})
    ->Iterations(3)
    ->UseRealTime()
    ->Unit(benchmark::kSecond);
// The PTZ rig: two 640x480 cameras at 25 Hz, Haar face and nose detection per camera, triangulation, VISCA-like
// drives, the costliest renders here; 8 of its 40 s.
BENCHMARK_CAPTURE(BM_HeadVsFloor, ptz_person_50, "ptz_person_50.yaml", {"duration=8"})
    ->Iterations(2)
    ->UseRealTime()
    ->Unit(benchmark::kSecond);
// The same with the best presets: a miss searches the last head's window, the whole image only every third frame.
BENCHMARK_CAPTURE(BM_HeadVsFloor, ptz_person_50_best, "ptz_person_50_best.yaml", {"duration=8"})
    ->Iterations(2)
    ->UseRealTime()
    ->Unit(benchmark::kSecond);
// The two-joint pan-tilt head (the stack's smallest head) on its step.
BENCHMARK_CAPTURE(BM_HeadVsFloor, pantilt_step, "pantilt_step.yaml", {})
    ->Iterations(5)
    ->UseRealTime()
    ->Unit(benchmark::kSecond);

// Rendered frames of the swinging pendulum seen by the still left eye, at one resolution.
std::vector<Frame> pendulum_frames(int width, int height, int count) {
  StimulusSpec spec = pendulum();
  auto world = pendulum_world();
  Stimuli stimuli(spec, 1);
  SimCameras cameras(
      *world, {"left_eye"}, width, height,
      [&]() -> std::optional<Eigen::Vector3d> { return stimuli.target_position(*world); }, 0.0335);
  stimuli.place(*world, world->camera_pose(world->camera_id("left_eye")), cameras.intrinsics(0));
  std::vector<Frame> frames;
  for (int k = 0; k < count; ++k) {
    while (world->time() < k / 30.0) world->step();
    world->forward();
    frames.push_back(cameras.render(0, world->time()));
  }
  return frames;
}

// Democratic Integration per frame, tracking at the frame's own resolution (the paper tracks at 160x120); the
// third argument switches on the best preset's sub-pixel refinement.
void BM_DemocraticTracker(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  const auto frames = pendulum_frames(w, h, 90);
  DemocraticOptions options;
  options.width = w;
  options.height = h;
  options.subpixel = state.range(2) != 0;
  DemocraticTracker tracker(options);
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tracker.track(frames[k]));
    k = (k + 1) % frames.size();
  }
}
BENCHMARK(BM_DemocraticTracker)
    ->Args({160, 120, 0})
    ->Args({160, 120, 1})
    ->Args({320, 240, 0})
    ->Args({640, 480, 0})
    ->ArgNames({"w", "h", "subpixel"})
    ->Unit(benchmark::kMillisecond);

// The peers on the same 160x120 frames, each started on the first ground-truth box.
void BM_OpenCvTracker(benchmark::State& state, const char* kind) {
  const auto frames = pendulum_frames(160, 120, 90);
  OpenCvTracker tracker(kind);
  tracker.track(frames[0]);
  size_t k = 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tracker.track(frames[k]));
    k = k + 1 < frames.size() ? k + 1 : 1;
  }
}
BENCHMARK_CAPTURE(BM_OpenCvTracker, csrt, "csrt")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OpenCvTracker, kcf, "kcf")->Unit(benchmark::kMillisecond);

void BM_GaborVergence(benchmark::State& state) {
  const auto frames = pendulum_frames(160, 120, 2);
  GaborVergence vergence;
  for (auto _ : state) benchmark::DoNotOptimize(vergence.disparity(frames[0].image, frames[1].image));
}
BENCHMARK(BM_GaborVergence)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace gazelab

BENCHMARK_MAIN();
