#include "launch/substitution.hpp"

#include <cstdlib>
#include <sstream>
#include <utility>
#include <vector>

#include "launch/launch_error.hpp"

namespace vtt::launch {

namespace {

std::vector<std::string> split_words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> words;
  std::string w;
  while (in >> w) {
    words.push_back(w);
  }
  return words;
}

std::string join_from(const std::vector<std::string>& words, size_t first) {
  std::string out;
  for (size_t i = first; i < words.size(); ++i) {
    if (i > first) {
      out += ' ';
    }
    out += words[i];
  }
  return out;
}

}  // namespace

Substitutor::Substitutor(std::string launch_dir, std::map<std::string, std::string> packages,
                         EnvLookup env)
    : launch_dir_(std::move(launch_dir)), packages_(std::move(packages)), env_(std::move(env)) {
  if (!env_) {
    env_ = [](const std::string& name) -> std::optional<std::string> {
      const char* v = std::getenv(name.c_str());  // NOLINT(concurrency-mt-unsafe): single thread
      if (v == nullptr) {
        return std::nullopt;
      }
      return std::string(v);
    };
  }
}

void Substitutor::set_var(const std::string& name, std::string value) {
  vars_[name] = std::move(value);
}

bool Substitutor::has_var(const std::string& name) const { return vars_.count(name) != 0; }

std::string Substitutor::resolve(std::string_view text) const {
  size_t pos = 0;
  return resolve_until(text, pos, false);
}

std::string Substitutor::resolve_until(std::string_view text, size_t& pos, bool nested) const {
  std::string out;
  while (pos < text.size()) {
    if (text.compare(pos, 2, "$(") == 0) {
      pos += 2;
      const std::string inner = resolve_until(text, pos, true);
      out += evaluate(inner);
      continue;
    }
    if (nested && text[pos] == ')') {
      ++pos;
      return out;
    }
    out += text[pos++];
  }
  if (nested) {
    throw LaunchError("unbalanced substitution: '$(' without ')' in '" + std::string(text) + "'");
  }
  return out;
}

std::string Substitutor::evaluate(const std::string& expression) const {
  const std::vector<std::string> words = split_words(expression);
  if (words.empty()) {
    throw LaunchError("empty substitution '$()'");
  }
  const std::string& kind = words[0];
  if (kind == "var" && words.size() == 2) {
    const auto it = vars_.find(words[1]);
    if (it == vars_.end()) {
      throw LaunchError("$(var " + words[1] + "): no launch argument or 'let' of that name");
    }
    return it->second;
  }
  if ((kind == "env" || kind == "optenv") && words.size() >= 2) {
    if (auto v = env_(words[1])) {
      return *v;
    }
    if (words.size() > 2 || kind == "optenv") {
      return join_from(words, 2);
    }
    throw LaunchError("$(env " + words[1] + "): environment variable not set and no default");
  }
  if (kind == "find-pkg-share" && words.size() == 2) {
    const auto it = packages_.find(words[1]);
    if (it == packages_.end()) {
      std::string known;
      for (const auto& [name, dir] : packages_) {
        known.append(known.empty() ? "" : ", ").append(name).append(" -> ").append(dir);
      }
      throw LaunchError("$(find-pkg-share " + words[1] + "): unknown package (known: " + known +
                        ")");
    }
    return it->second;
  }
  if (kind == "dirname" && words.size() == 1) {
    return launch_dir_;
  }
  throw LaunchError("unsupported substitution '$(" + expression +
                    ")' (supported: $(var NAME), $(env NAME [DEFAULT]), $(optenv NAME "
                    "[DEFAULT]), $(find-pkg-share PKG), $(dirname))");
}

}  // namespace vtt::launch
