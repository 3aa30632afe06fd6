#include "launch/value_reader.hpp"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <set>

#include "launch/launch_error.hpp"

namespace vtt::launch {

ValueReader::ValueReader(std::string file, const Substitutor& subst)
    : file_(std::move(file)), subst_(&subst) {}

std::string ValueReader::where(const YAML::Node& n) const {
  const YAML::Mark m = n.Mark();
  if (m.line < 0) {
    return file_;
  }
  return file_ + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

void ValueReader::fail(const YAML::Node& n, const std::string& what) const {
  throw LaunchError(where(n) + ": " + what);
}

void ValueReader::check_keys(const YAML::Node& n, const std::string& entry,
                             std::initializer_list<const char*> allowed) const {
  if (!n.IsMap()) {
    fail(n, "'" + entry + "' must be a map");
  }
  std::set<std::string> seen;
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    bool ok = false;
    std::string list;
    for (const char* a : allowed) {
      ok = ok || key == a;
      list.append(list.empty() ? "" : ", ").append(a);
    }
    if (!ok) {
      std::string msg = "unknown key '";
      msg.append(key).append("' in '").append(entry).append("' (allowed: ").append(list);
      fail(it->first, msg + ")");
    }
    if (!seen.insert(key).second) {
      std::string msg = "key '";
      msg.append(key).append("' given twice in '").append(entry);
      fail(it->first, msg + "'");
    }
  }
}

YAML::Node ValueReader::child(const YAML::Node& n, const char* key, bool required) const {
  YAML::Node c = n[key];
  if (!c && required) {
    fail(n, std::string("missing required key '") + key + "'");
  }
  return c;
}

std::string ValueReader::scalar(const YAML::Node& n, const std::string& what) const {
  if (!n.IsScalar()) {
    fail(n, what + " must be a single value (a string or number), not a " +
                (n.IsSequence() ? "list"
                 : n.IsMap()    ? "map"
                                : "null"));
  }
  try {
    return subst_->resolve(n.Scalar());
  } catch (const LaunchError& e) {
    fail(n, what + ": " + e.what());
  }
}

bool ValueReader::boolean(const YAML::Node& n, const std::string& what) const {
  const std::string s = scalar(n, what);
  if (s == "true" || s == "True" || s == "TRUE" || s == "1") {
    return true;
  }
  if (s == "false" || s == "False" || s == "FALSE" || s == "0") {
    return false;
  }
  fail(n, what + " must be true or false, not '" + s + "'");
}

double ValueReader::number(const YAML::Node& n, const std::string& what, double min) const {
  const std::string s = scalar(n, what);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v) || v < min) {
    fail(n, what + " must be a finite number >= " + std::to_string(static_cast<int>(min)) +
                ", not '" + s + "'");
  }
  return v;
}

std::vector<std::pair<std::string, std::string>> ValueReader::pair_list(const YAML::Node& n,
                                                                        const std::string& entry,
                                                                        const char* first,
                                                                        const char* second) const {
  if (!n.IsSequence()) {
    fail(n, "'" + entry + "' must be a list of {" + first + ", " + second + "}");
  }
  std::vector<std::pair<std::string, std::string>> out;
  for (const YAML::Node& item : n) {
    check_keys(item, entry, {first, second});
    out.emplace_back(scalar(child(item, first, true), entry + " " + first),
                     scalar(child(item, second, true), entry + " " + second));
  }
  return out;
}

std::vector<std::string> ValueReader::words(const YAML::Node& n, const std::string& what) const {
  std::vector<std::string> out;
  if (n.IsSequence()) {
    for (const YAML::Node& a : n) {
      out.push_back(scalar(a, what + " entry"));
    }
    return out;
  }
  try {
    return split_shell_words(scalar(n, what));
  } catch (const LaunchError& e) {
    fail(n, e.what());
  }
}

bool ValueReader::enabled(const YAML::Node& n) const {
  bool on = true;
  if (const YAML::Node c = child(n, "if", false)) {
    on = on && boolean(c, "if");
  }
  if (const YAML::Node c = child(n, "unless", false)) {
    on = on && !boolean(c, "unless");
  }
  return on;
}

std::vector<std::string> split_shell_words(const std::string& text) {
  std::vector<std::string> words;
  std::string word;
  bool in_word = false;
  char quote = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quote != 0) {
      if (c == quote) {
        quote = 0;
      } else if (c == '\\' && quote == '"' && i + 1 < text.size()) {
        word += text[++i];
      } else {
        word += c;
      }
    } else if (c == '\'' || c == '"') {
      quote = c;
      in_word = true;
    } else if (c == '\\' && i + 1 < text.size()) {
      word += text[++i];
      in_word = true;
    } else if (std::isspace(static_cast<unsigned char>(c)) != 0) {
      if (in_word) {
        words.push_back(word);
        word.clear();
        in_word = false;
      }
    } else {
      word += c;
      in_word = true;
    }
  }
  if (quote != 0) {
    throw LaunchError(std::string("unterminated ") + quote + " quote in '" + text + "'");
  }
  if (in_word) {
    words.push_back(word);
  }
  return words;
}

}  // namespace vtt::launch
