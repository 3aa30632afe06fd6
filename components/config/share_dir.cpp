#include "config/share_dir.hpp"

#include <filesystem>
#include <system_error>

namespace vtt::config {

std::optional<std::string> install_prefix() {
  namespace fs = std::filesystem;
  std::error_code ec;
  // The kernel's path of the executable, symlinks (e.g. <build>/bin/<program>) resolved.
  const fs::path bin = fs::read_symlink("/proc/self/exe", ec).parent_path();
  if (ec) return std::nullopt;
  const fs::path prefix = bin.parent_path();
  if (!fs::is_directory(prefix / "share" / "vtt" / "config", ec)) return std::nullopt;
  return prefix.lexically_normal().string();
}

std::string share_dir() {
  const std::optional<std::string> prefix = install_prefix();
  return prefix ? *prefix + "/share/vtt" : std::string(VTT_SOURCE_DIR);
}

std::string shipped_parameter_file(const std::string& node) {
  return share_dir() + "/config/" + node + ".yaml";
}

}  // namespace vtt::config
