#pragma once
// Finds node executables: the folders of --exec-path and $VTT_EXEC_PATH, the folder of
// vtt_launch itself (an install's bin/), the CMake build tree vtt_launch was built in (if
// any; executables sit in per-component folders there), then $PATH.

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace vtt::launch {

/// Resolves `exec` names of the launch file to absolute paths.
class ExecResolver {
 public:
  /// `first_dirs`: searched first, in order. `self_exe`: absolute path of the running launcher
  /// (empty: no self folder, no build tree). `path_env`: the value of $PATH.
  ExecResolver(const std::vector<std::string>& first_dirs, const std::string& self_exe,
               const std::string& path_env);

  /// Absolute path of an executable file. A name containing '/' is taken as a path (relative
  /// to the working directory). Throws LaunchError naming every place searched.
  [[nodiscard]] std::string resolve(const std::string& exec) const;

  /// The search order, for --help and error messages.
  [[nodiscard]] std::string describe() const;

 private:
  [[nodiscard]] std::optional<std::string> in_build_tree(const std::string& name) const;

  std::vector<std::string> dirs_before_tree_;  ///< --exec-path dirs, then vtt_launch's folder
  std::string build_root_;                     ///< empty when not run from a build tree
  std::vector<std::string> path_dirs_;
  mutable std::optional<std::map<std::string, std::string>> tree_index_;  ///< built lazily
};

/// The absolute path of the running executable (/proc/self/exe), empty if unknown.
[[nodiscard]] std::string self_executable_path();

}  // namespace vtt::launch
