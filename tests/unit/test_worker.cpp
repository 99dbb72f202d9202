// The loop's writers off its path: an ordered worker thread with a bounded queue, and the frame archive on it (PNGs
// written there, read back lossless, a failed write reported on the caller's thread).

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <future>
#include <opencv2/core.hpp>
#include <thread>

#include "gazelab/core/units.hpp"
#include "gazelab/core/worker.hpp"
#include "gazelab/report/frame_archive.hpp"
#include "test_support.hpp"

namespace gazelab {
namespace {

TEST(OrderedWorker, RunsJobsInTheOrderPostedOffTheCallersThread) {
  std::vector<int> done;  // touched by the worker only, until finish returns
  std::thread::id where;
  OrderedWorker worker(4);
  for (int k = 0; k < 100; ++k)
    worker.post([&done, &where, k] {
      done.push_back(k);
      where = std::this_thread::get_id();
    });
  worker.finish();
  ASSERT_EQ(done.size(), 100u);
  for (int k = 0; k < 100; ++k) EXPECT_EQ(done[k], k);
  EXPECT_NE(where, std::this_thread::get_id());
}

TEST(OrderedWorker, AFullQueueHoldsTheCallerUntilAJobIsDone) {
  std::promise<void> gate;
  std::shared_future<void> open = gate.get_future().share();
  OrderedWorker worker(2);
  worker.post([open] { open.wait(); });  // running, held at the gate
  worker.post([] {});
  worker.post([] {});  // the queue is full
  std::atomic<bool> posted{false};
  std::thread caller([&] {
    worker.post([] {});
    posted = true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_FALSE(posted);  // held: nothing has left the queue
  gate.set_value();
  caller.join();
  EXPECT_TRUE(posted);
  worker.finish();
}

TEST(OrderedWorker, AFailureReachesTheCallerAndTheJobsAfterItAreSkipped) {
  std::promise<void> gate;
  std::shared_future<void> open = gate.get_future().share();
  std::atomic<bool> after{false};
  OrderedWorker worker;
  worker.post([open] {
    open.wait();  // both jobs are queued before this one fails
    throw std::runtime_error("disk full");
  });
  worker.post([&] { after = true; });
  gate.set_value();
  try {
    worker.finish();
    FAIL() << "finish did not throw";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "disk full");
  }
  EXPECT_FALSE(after);
  EXPECT_THROW(worker.post([] {}), std::runtime_error);  // every later post says so
  EXPECT_NO_THROW(worker.finish());                      // and once told, finish does not say it again
}

Frame noise_frame(int k) {
  Frame f;
  f.camera = "left_eye";
  f.t = k / 30.0;
  f.K = {32, 24, 30.0, 30.0, 15.5, 11.5};
  f.image = cv::Mat(24, 32, CV_8UC3);
  cv::RNG rng(static_cast<uint64_t>(k) + 1);
  rng.fill(f.image, cv::RNG::UNIFORM, 0, 256);
  f.truth = GroundTruth{};
  f.truth->pixel = Eigen::Vector2d(k, 2.0 * k);
  f.truth->in_view = true;
  if (k % 2 == 0) {  // every other frame with the camera's pose (Frame::pose): turned k deg about its y axis
    f.pose = CameraPose{};
    f.pose->position = Eigen::Vector3d(0.1 * k, -0.2, 1.5);
    f.pose->rotation = Eigen::AngleAxisd(deg2rad(k), Eigen::Vector3d::UnitY()).toRotationMatrix();
  }
  return f;
}

TEST(FrameArchive, EveryFrameIsWrittenAndReadsBackLossless) {
  const auto dir = test::scratch_dir("archive") / "left_eye";
  {
    FrameArchiveWriter writer(dir);
    for (int k = 0; k < 40; ++k) writer.add(noise_frame(k));
    writer.finish();
  }
  const std::vector<Frame> back = read_frame_archive(dir);
  ASSERT_EQ(back.size(), 40u);
  for (int k = 0; k < 40; ++k) {
    const Frame want = noise_frame(k);
    EXPECT_DOUBLE_EQ(back[k].t, want.t);
    ASSERT_TRUE(back[k].truth.has_value());
    EXPECT_EQ(back[k].truth->pixel, want.truth->pixel);
    ASSERT_EQ(back[k].pose.has_value(), want.pose.has_value()) << "frame " << k;
    if (want.pose) {
      EXPECT_EQ(back[k].pose->position, want.pose->position) << "frame " << k;
      EXPECT_EQ(back[k].pose->rotation, want.pose->rotation) << "frame " << k;
    }
    EXPECT_EQ(cv::norm(back[k].image, want.image, cv::NORM_INF), 0.0) << "frame " << k;
  }
  std::filesystem::remove_all(dir.parent_path());
}

TEST(FrameArchive, AFailedWriteIsReportedWithItsFile) {
  // The twin: the folder goes away under the writer. The first image's failure reaches the caller once, by a later
  // add or else by finish, naming the file; the rest are not attempted.
  const auto dir = test::scratch_dir("archive-gone") / "left_eye";
  FrameArchiveWriter writer(dir);
  std::filesystem::remove_all(dir);
  std::string first;
  for (int k = 0; k < 40 && first.empty(); ++k) {
    try {
      writer.add(noise_frame(k));
    } catch (const std::runtime_error& e) {
      first = e.what();
    }
  }
  try {
    writer.finish();
  } catch (const std::runtime_error& e) {
    if (first.empty()) first = e.what();
  }
  EXPECT_NE(first.find("000000.png"), std::string::npos) << first;
  std::filesystem::remove_all(dir.parent_path());
}

}  // namespace
}  // namespace gazelab
