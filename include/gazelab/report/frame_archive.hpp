#pragma once
// Lossless recordings of one eye's frames (PNG) with their ground truth, so trackers can be replayed and scored
// on exactly the images a run saw.

#include <filesystem>
#include <vector>

#include "gazelab/core/camera.hpp"
#include "gazelab/core/worker.hpp"

namespace gazelab {

class FrameArchiveWriter {
 public:
  explicit FrameArchiveWriter(std::filesystem::path dir);  // creates dir
  // Queues the frame's PNG for a worker thread (off the loop's path); throws when an earlier write failed. The image
  // is shared, not copied: it must not be written after (cameras deliver a new one every frame).
  void add(const Frame& frame);
  void finish();  // waits for the PNGs, writes index.json; throws on a failed write

 private:
  std::filesystem::path dir_;
  std::vector<Frame> index_;  // image-less copies: time, intrinsics, truth
  OrderedWorker png_;
};

// Reads what FrameArchiveWriter wrote; throws ConfigError naming the file on a missing or damaged archive.
std::vector<Frame> read_frame_archive(const std::filesystem::path& dir);

}  // namespace gazelab
