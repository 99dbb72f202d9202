#include "gazelab/core/error.hpp"

#include <utility>

namespace gazelab {
namespace {
std::string format(const std::string& file, int line, const std::string& key, const std::string& message) {
  std::string out = file;
  if (line > 0) out.append(":").append(std::to_string(line));
  out.append(": ");
  if (!key.empty()) out.append(key).append(": ");
  return out.append(message);
}
}  // namespace

ConfigError::ConfigError(std::string file, int line, std::string key, const std::string& message)
    : std::runtime_error(format(file, line, key, message)), file_(std::move(file)), line_(line), key_(std::move(key)) {}

}  // namespace gazelab
