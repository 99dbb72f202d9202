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

void create_output_dir(const std::filesystem::path& dir, const std::string& option,
                       const std::filesystem::path& shown) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw ConfigError((shown.empty() ? dir : shown).string(), 0, option,
                      "cannot create the folder (" + (ec ? ec.message() : "a file of that name is in the way") + ")");
}

}  // namespace gazelab
