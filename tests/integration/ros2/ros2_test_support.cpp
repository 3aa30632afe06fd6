#include "ros2_test_support.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>

namespace vtt::test {
namespace {

std::optional<double> as_number(const std::string& text) {
  if (text == "inf" || text == ".inf") return INFINITY;
  if (text == "-inf" || text == "-.inf") return -INFINITY;
  if (text == "nan" || text == ".nan") return NAN;
  // strtod, not stod: stod throws for subnormal values (ERANGE), which the samples contain.
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (!text.empty() && end == text.c_str() + text.size()) return v;
  return std::nullopt;
}

std::string compare(const YAML::Node& echo, const YAML::Node& want, const std::string& path) {
  if (want.IsMap()) {
    if (!echo.IsMap() || echo.size() != want.size()) {
      return path + ": expected a message of " + std::to_string(want.size()) + " fields";
    }
    auto e = echo.begin();
    for (auto w = want.begin(); w != want.end(); ++w, ++e) {
      const auto key = w->first.as<std::string>();
      if (e->first.as<std::string>() != key) {
        std::string d = path;
        return d.append(": field ")
            .append(e->first.as<std::string>())
            .append(" where ")
            .append(key)
            .append(" was expected");
      }
      std::string child = path;
      child.append(".").append(key);
      if (auto d = compare(e->second, w->second, child); !d.empty()) return d;
    }
    return {};
  }
  if (want.IsSequence()) {
    if (!echo.IsSequence() || echo.size() != want.size()) {
      return path + ": expected a sequence of " + std::to_string(want.size());
    }
    for (std::size_t i = 0; i < want.size(); ++i) {
      if (auto d = compare(echo[i], want[i], path + "[" + std::to_string(i) + "]"); !d.empty()) {
        return d;
      }
    }
    return {};
  }
  if (!echo.IsScalar()) return path + ": expected a scalar";
  const auto w = want.as<std::string>();
  const auto e = echo.as<std::string>();
  // JSON keeps strings quoted; a string in the expected values is compared as text, except the
  // "inf"/"nan" stand-ins for numbers JSON cannot carry.
  const bool want_string = want.Tag() == "!" && w != "inf" && w != "-inf" && w != "nan";
  if (!want_string) {
    const auto wn = as_number(w);
    const auto en = as_number(e);
    if (wn && en) {
      const bool same = (std::isnan(*wn) && std::isnan(*en)) ||
                        (*wn == *en && std::signbit(*wn) == std::signbit(*en));
      return same ? std::string{} : path + ": " + e + " != " + w;
    }
  }
  return e == w ? std::string{} : path + ": '" + e + "' != '" + w + "'";
}

}  // namespace

std::vector<std::string> dds_args(const std::string& vendor, int domain) {
  return {"--dds",        vendor,
          "--domain",     std::to_string(domain),
          "--dds-config", std::string(VTT_SOURCE_DIR) + "/config/dds/loopback.{vendor}.xml"};
}

std::vector<std::string> run(const std::string& program, const std::vector<std::string>& args,
                             int& status, std::chrono::seconds timeout) {
  ProbeProcess p(program, args);
  const auto until = std::chrono::steady_clock::now() + timeout;
  // The exit can be seen before the reader thread has drained the pipe (a loaded machine):
  // wait for the end of the output first. No text line holds a NUL, so this returns at EOF.
  p.wait_for_line(std::string(1, '\0'), timeout);
  const auto s = p.wait_exit(std::chrono::duration_cast<std::chrono::milliseconds>(
      std::max(until - std::chrono::steady_clock::now(), std::chrono::steady_clock::duration{})));
  status = s.value_or(-1);
  return p.lines();
}

std::vector<std::string> echoed_messages(const std::vector<std::string>& lines) {
  std::vector<std::string> out;
  std::string current;
  for (const auto& l : lines) {
    if (l == "---") {
      out.push_back(current);
      current.clear();
    } else {
      current += l + "\n";
    }
  }
  return out;
}

std::string compare_yaml_to_json(const std::string& echo, const std::string& expected) {
  try {
    return compare(YAML::Load(echo), YAML::Load(expected), "");
  } catch (const YAML::Exception& e) {
    return std::string("unparsable: ") + e.what();
  }
}

}  // namespace vtt::test
