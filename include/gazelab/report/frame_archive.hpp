#pragma once
// Lossless recordings of one eye's frames (PNG) with their ground truth, so trackers can be replayed and scored
// on exactly the images a run saw.

#include <filesystem>
#include <vector>

#include "gazelab/core/camera.hpp"

namespace gazelab {

class FrameArchiveWriter {
 public:
  explicit FrameArchiveWriter(std::filesystem::path dir);  // creates dir
  void add(const Frame& frame);
  void finish();  // writes index.json; throws on a failed write

 private:
  std::filesystem::path dir_;
  std::vector<Frame> index_;  // image-less copies: time, intrinsics, truth
};

// Reads what FrameArchiveWriter wrote; throws ConfigError naming the file on a missing or damaged archive.
std::vector<Frame> read_frame_archive(const std::filesystem::path& dir);

}  // namespace gazelab
