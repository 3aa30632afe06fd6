#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace vtt::config {

/// A bad command-line argument: `argument 7 "-p": expected NAME:=VALUE, got "gain"`.
class ArgumentError : public std::runtime_error {
 public:
  /// `index` is the argument's position in argv (argv[0] is 0).
  ArgumentError(std::size_t index, std::string argument, const std::string& problem)
      : std::runtime_error("argument " + std::to_string(index) + " \"" + argument +
                           "\": " + problem),
        index_(index),
        argument_(std::move(argument)) {}

  std::size_t index() const noexcept { return index_; }
  const std::string& argument() const noexcept { return argument_; }

 private:
  std::size_t index_;
  std::string argument_;
};

}  // namespace vtt::config
