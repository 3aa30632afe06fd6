// vtt_map_server: a map file as /map, as nav2_map_server serves it (see --help).
#include "map_server/map_server_node.hpp"
#include "node/node_main.hpp"

namespace {

constexpr const char* kUsage =
    R"(vtt_map_server: reads a map in Nav2 map_server's format (YAML: image, resolution, origin,
negate, occupied_thresh, free_thresh, mode; PGM or PNG image) and publishes it once as
nav_msgs/OccupancyGrid on /map (DDS topic rt/map; reliable, transient local, depth 1, as
nav2_map_server does, so late joiners get it). Stays alive until SIGINT/SIGTERM.

Usage: vtt_map_server [--map FILE] [--dds fastdds|cyclonedds] [--domain ID] [--dds-config FILE]
                      [--ros-args --params-file config/map_server.yaml -p name:=value ...]

Options:
  --map FILE          the map's YAML (overrides the yaml_filename parameter)
{node options}
Exit status: 0 after SIGINT/SIGTERM, 2 bad arguments, configuration or map (file:line: problem).
)";

}  // namespace

int main(int argc, char** argv) {
  return vtt::node::run_node(
      argc, argv,
      {"vtt_map_server",
       "map_server",
       kUsage,
       vtt::map_server_node::map_server_parameters_help,
       {{"--map", "yaml_filename"}}},
      [](const vtt::node::NodeCommandLine& command_line) {
        const auto settings =
            vtt::map_server_node::map_server_settings_from(command_line.parameters);
        const std::atomic<bool>& stop = vtt::node::stop_flag_on_signals();
        vtt::config::NodeLog log(command_line.identity, command_line.ros,
                                 vtt::config::LogSeverity::kError);
        return vtt::map_server_node::run_map_server(command_line.participant, command_line.identity,
                                                    settings, stop, log.out());
      });
}
