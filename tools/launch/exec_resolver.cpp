#include "launch/exec_resolver.hpp"

#include <unistd.h>

#include <filesystem>
#include <system_error>

#include "launch/launch_error.hpp"

namespace vtt::launch {

namespace fs = std::filesystem;

namespace {

bool is_executable_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

std::vector<std::string> split_colon_list(const std::string& list) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= list.size()) {
    const size_t end = std::min(list.find(':', start), list.size());
    if (end > start) {
      out.push_back(list.substr(start, end - start));
    }
    start = end + 1;
  }
  return out;
}

// A CMake build tree has CMakeCache.txt at its root; look a few levels up from vtt_launch.
std::string find_build_root(const fs::path& exe_dir) {
  constexpr int kMaxLevels = 6;
  fs::path p = exe_dir;
  for (int i = 0; i < kMaxLevels && !p.empty(); ++i) {
    std::error_code ec;
    if (fs::exists(p / "CMakeCache.txt", ec)) {
      return p.string();
    }
    if (p == p.root_path()) {
      break;
    }
    p = p.parent_path();
  }
  return {};
}

}  // namespace

ExecResolver::ExecResolver(const std::vector<std::string>& first_dirs, const std::string& self_exe,
                           const std::string& path_env) {
  for (const std::string& d : first_dirs) {
    for (const std::string& part : split_colon_list(d)) {
      dirs_before_tree_.push_back(part);
    }
  }
  if (!self_exe.empty()) {
    const fs::path exe_dir = fs::path(self_exe).parent_path();
    dirs_before_tree_.push_back(exe_dir.string());
    build_root_ = find_build_root(exe_dir);
  }
  path_dirs_ = split_colon_list(path_env);
}

std::string ExecResolver::resolve(const std::string& exec) const {
  if (exec.find('/') != std::string::npos) {
    const fs::path p = fs::absolute(exec).lexically_normal();
    if (!is_executable_file(p)) {
      throw LaunchError("executable '" + exec + "' (" + p.string() +
                        ") does not exist or is not executable");
    }
    return p.string();
  }
  for (const std::string& d : dirs_before_tree_) {
    const fs::path p = fs::path(d) / exec;
    if (is_executable_file(p)) {
      return fs::absolute(p).lexically_normal().string();
    }
  }
  if (auto p = in_build_tree(exec)) {
    return *p;
  }
  for (const std::string& d : path_dirs_) {
    const fs::path p = fs::path(d) / exec;
    if (is_executable_file(p)) {
      return fs::absolute(p).lexically_normal().string();
    }
  }
  throw LaunchError("executable '" + exec + "' not found; searched " + describe());
}

std::string ExecResolver::describe() const {
  std::string out;
  for (const std::string& d : dirs_before_tree_) {
    out += d + ", ";
  }
  if (!build_root_.empty()) {
    out += "the build tree " + build_root_ + " (recursively), ";
  }
  out += "then $PATH";
  return out;
}

// Target names are unique within a CMake project, so a name identifies one executable; the
// first in sorted path order wins should a file have been copied.
std::optional<std::string> ExecResolver::in_build_tree(const std::string& name) const {
  if (build_root_.empty()) {
    return std::nullopt;
  }
  if (!tree_index_) {
    tree_index_.emplace();
    std::error_code ec;
    auto it = fs::recursive_directory_iterator(build_root_, ec);
    for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
      const fs::path& p = it->path();
      const std::string file = p.filename().string();
      if (it->is_directory(ec) && (file == "CMakeFiles" || file.front() == '.')) {
        it.disable_recursion_pending();
        continue;
      }
      if (is_executable_file(p)) {
        auto [slot, fresh] = tree_index_->emplace(file, p.string());
        if (!fresh && p.string() < slot->second) {
          slot->second = p.string();
        }
      }
    }
  }
  const auto found = tree_index_->find(name);
  if (found == tree_index_->end()) {
    return std::nullopt;
  }
  return found->second;
}

std::string self_executable_path() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : p.string();
}

}  // namespace vtt::launch
