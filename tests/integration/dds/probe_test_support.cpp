#include "probe_test_support.hpp"

#include <memory>

namespace vtt::test {

std::vector<std::string> probe_base_args(const VendorName& vendor, int domain) {
  return {"--dds",        vendor,
          "--domain",     std::to_string(domain),
          "--dds-config", VTT_SOURCE_DIR "/config/dds/loopback.{vendor}.xml",
          "--qos-file",   VTT_SOURCE_DIR "/tests/integration/dds/probe_qos.yaml"};
}

std::unique_ptr<ProbeProcess> start_probe(const VendorName& vendor, int domain,
                                          const std::vector<std::string>& args) {
  std::vector<std::string> all = probe_base_args(vendor, domain);
  all.insert(all.end(), args.begin(), args.end());
  return std::make_unique<ProbeProcess>(VTT_DDS_PROBE, all);
}

std::vector<int> sample_indices(const ProbeProcess& probe, const std::string& type) {
  std::vector<int> out;
  for (const auto& line : probe.lines_with({" sample " + type + " "})) {
    const auto at = line.find("index=");
    out.push_back(at == std::string::npos ? -1 : std::stoi(line.substr(at + 6)));
  }
  return out;
}

std::string pair_name(const VendorPair& pair) { return pair.writer + "_to_" + pair.reader; }

}  // namespace vtt::test
