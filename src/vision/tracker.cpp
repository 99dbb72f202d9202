#include "gazelab/vision/tracker.hpp"

#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

namespace gazelab {

void write_png(const std::filesystem::path& folder, const std::string& name, const cv::Mat& image) {
  const auto file = folder / (name + ".png");
  if (!cv::imwrite(file.string(), image)) throw std::runtime_error("cannot write " + file.string());
}

void write_text_file(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  if (!out.flush()) throw std::runtime_error("writing " + file.string() + " failed");
}

}  // namespace gazelab
