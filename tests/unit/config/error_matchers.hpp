#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "config/config_error.hpp"

namespace vtt::config::testing {

/// Runs `action`, which must throw ConfigError at exactly `file`:`line`:`column` with `key_path`,
/// and a problem containing `problem_part`. Returns the error for further checks.
inline ConfigError expect_config_error(const std::function<void()>& action, const std::string& file,
                                       int line, int column, const std::string& key_path,
                                       const std::string& problem_part) {
  try {
    action();
  } catch (const ConfigError& error) {
    EXPECT_EQ(error.file(), file) << error.what();
    EXPECT_EQ(error.line(), line) << error.what();
    EXPECT_EQ(error.column(), column) << error.what();
    EXPECT_EQ(error.key_path(), key_path) << error.what();
    EXPECT_NE(error.problem().find(problem_part), std::string::npos)
        << "problem \"" << error.problem() << "\" lacks \"" << problem_part << '"';
    return error;
  }
  ADD_FAILURE() << "no ConfigError thrown (expected " << file << ':' << line << ':' << column
                << ": " << key_path << ": ..." << problem_part << ')';
  return ConfigError(SourceLocation{}, "", "");
}

}  // namespace vtt::config::testing
