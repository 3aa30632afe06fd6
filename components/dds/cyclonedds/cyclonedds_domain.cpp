#include "dds/cyclonedds/cyclonedds_domain.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <stdexcept>

namespace vtt::dds::cyclonedds {

namespace {

struct DomainUse {
  std::string config;
  dds_entity_t handle = 0;  // 0: Cyclone creates the domain implicitly with its participant
  int users = 0;
};

std::mutex& registry_mutex() {
  static std::mutex mutex;
  return mutex;
}
std::map<int, DomainUse>& registry() {
  static std::map<int, DomainUse> domains;
  return domains;
}

dds_entity_t create_domain(int id, const std::string& config_file) {
  if (!std::ifstream(config_file)) {
    throw std::runtime_error("cyclonedds: cannot read configuration file '" + config_file + "'");
  }
  const std::string uri = "file://" + std::filesystem::absolute(config_file).string();
  const dds_entity_t domain = dds_create_domain(static_cast<dds_domainid_t>(id), uri.c_str());
  if (domain < 0) {
    throw std::runtime_error("cyclonedds: cannot create domain " + std::to_string(id) + " from '" +
                             config_file + "': " + dds_strretcode(domain));
  }
  return domain;
}

}  // namespace

CycloneDdsDomain::CycloneDdsDomain(int id, const std::string& config_file) : id_(id) {
  const std::lock_guard<std::mutex> lock(registry_mutex());
  auto it = registry().find(id);
  if (it != registry().end()) {
    if (it->second.config != config_file) {
      throw std::runtime_error("cyclonedds: domain " + std::to_string(id) +
                               " is already used in this process with configuration '" +
                               it->second.config + "', not '" + config_file + "'");
    }
    ++it->second.users;
    return;
  }
  DomainUse use{config_file, 0, 1};
  if (!config_file.empty()) use.handle = create_domain(id, config_file);
  registry().emplace(id, std::move(use));
}

CycloneDdsDomain::~CycloneDdsDomain() {
  const std::lock_guard<std::mutex> lock(registry_mutex());
  auto it = registry().find(id_);
  if (it == registry().end() || --it->second.users > 0) return;
  if (it->second.handle > 0) dds_delete(it->second.handle);
  registry().erase(it);
}

}  // namespace vtt::dds::cyclonedds
