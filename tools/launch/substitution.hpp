#pragma once
// ROS 2 launch substitutions, the subset vtt uses: $(var N), $(env N [default]),
// $(optenv N [default]), $(find-pkg-share vtt), $(dirname). Nesting works:
// "$(env VTT_DDS $(var dds))".

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace vtt::launch {

/// Resolves substitutions in launch-file strings. Throws LaunchError (message without a
/// location; the parser adds file:line) on unknown variables, unset environment variables
/// without default, unknown packages, unknown substitution kinds and unbalanced "$(".
class Substitutor {
 public:
  using EnvLookup = std::function<std::optional<std::string>(const std::string&)>;

  /// `launch_dir` answers $(dirname); `packages` maps package names to share folders for
  /// $(find-pkg-share); `env` defaults to getenv (injectable for tests).
  Substitutor(std::string launch_dir, std::map<std::string, std::string> packages,
              EnvLookup env = {});

  /// Defines or redefines $(var name) (from `arg` and `let`).
  void set_var(const std::string& name, std::string value);
  /// True when $(var name) is defined.
  [[nodiscard]] bool has_var(const std::string& name) const;
  [[nodiscard]] const std::map<std::string, std::string>& vars() const { return vars_; }
  /// Replaces every variable at once (a launch `group` restores its parent's on the way out).
  void replace_vars(std::map<std::string, std::string> vars) { vars_ = std::move(vars); }

  /// The folder $(dirname) answers: the file being read (an `include` switches it).
  [[nodiscard]] const std::string& launch_dir() const { return launch_dir_; }
  void set_launch_dir(std::string dir) { launch_dir_ = std::move(dir); }

  /// Returns `text` with every substitution replaced.
  [[nodiscard]] std::string resolve(std::string_view text) const;

 private:
  /// Resolves from `pos` until the end of text or (when `nested`) the closing ')'.
  std::string resolve_until(std::string_view text, size_t& pos, bool nested) const;
  std::string evaluate(const std::string& expression) const;

  std::string launch_dir_;
  std::map<std::string, std::string> packages_;
  EnvLookup env_;
  std::map<std::string, std::string> vars_;
};

}  // namespace vtt::launch
