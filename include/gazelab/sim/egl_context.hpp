#pragma once
// A headless desktop-GL context for MuJoCo's renderer: EGL device enumeration first, the surfaceless platform after.

#include <string>

namespace gazelab {

class EglContext {
 public:
  // Throws std::runtime_error naming each way tried when none gives a context. GAZELAB_EGL=surfaceless in the
  // environment skips device enumeration.
  EglContext();
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  void make_current();
  // How the display was found and who renders, e.g. "device 0 (Mesa Project)".
  const std::string& description() const { return description_; }

 private:
  void* display_ = nullptr;
  void* context_ = nullptr;
  std::string description_;
};

}  // namespace gazelab
