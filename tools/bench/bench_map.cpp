// vtt_bench_map: maps in Nav2 map_server's format -> obstacle boxes, per map: cells, obstacle
// cells, boxes per merge method, load and merge times (median of N runs) against two baselines
// (one box per obstacle cell, and the naive per-cell build). See BENCHMARKS.md.
#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "config/config_error.hpp"
#include "core/map/grid_boxes.hpp"
#include "map_io/map_file.hpp"

namespace {

constexpr const char* kUsage = R"(usage: vtt_bench_map [options] [MAP.yaml ...]

Loads each map (default: config/maps/depot.yaml and tb3_sandbox.yaml in the source tree) as
vtt::map_io::load_map does (YAML, image, map_server's pixel rules), then turns its grid into
obstacle boxes (vtt::map::map_boxes: occupied and unknown cells merged, edges outward-rounded).
Prints, per map: cells, obstacle cells, the boxes of each merge method (row runs, stacked runs,
greedy, best of four: the one map_boxes uses), and the median wall-clock and thread CPU time over N runs of the
load, of each merge + box build, and of the naive baseline (one box per obstacle cell, built
cell by cell with the same interval edges), with the ratios boxes / obstacle cells and
merge CPU time / naive CPU time. steady_clock and the thread's CPU clock (immune to
preemption on a shared machine), one thread.

glibc's malloc is told (mallopt) to keep freed memory (no mmap for large blocks, no trimming),
so that every repetition reuses warm pages and the figures do not depend on the order of the
maps; --fresh-memory leaves malloc's defaults, and then fresh large buffers (the image, the
grid) cost page faults, as they do in a process that loads its map once.

options:
  --runs N     repetitions per measurement (default 21)
  --fresh-memory  keep malloc's default thresholds (see above)
  --json       one JSON object per map, one per line
  -h, --help   this text
)";

struct Options {
  int runs = 21;
  bool json = false;
  bool fresh_memory = false;
  std::vector<std::string> maps;
};

[[noreturn]] void usage_error(const std::string& what) {
  std::cerr << "vtt_bench_map: " << what << " (try --help)\n";
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      std::cout << kUsage;
      std::exit(0);
    } else if (a == "--json") {
      o.json = true;
    } else if (a == "--fresh-memory") {
      o.fresh_memory = true;
    } else if (a == "--runs") {
      if (i + 1 >= argc) usage_error("missing value after --runs");
      o.runs = std::atoi(argv[++i]);
      if (o.runs < 1) usage_error("--runs must be >= 1");
    } else if (!a.empty() && a[0] == '-') {
      usage_error("unknown option " + a);
    } else {
      o.maps.push_back(a);
    }
  }
  if (o.maps.empty()) {
    for (const char* name : {"depot.yaml", "tb3_sandbox.yaml"}) {
      o.maps.push_back(std::string(VTT_SOURCE_DIR) + "/config/maps/" + name);
    }
  }
  return o;
}

double thread_cpu_us() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) * 1e-3;
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// Median wall-clock and thread CPU microseconds of `runs` calls of f.
struct Timing {
  double wall_us = 0, cpu_us = 0;
};
template <class F>
Timing time_median(int runs, F&& f) {
  std::vector<double> wall, cpu;
  for (int r = 0; r < runs; ++r) {
    const double c0 = thread_cpu_us();
    const auto t0 = std::chrono::steady_clock::now();
    f();
    const auto t1 = std::chrono::steady_clock::now();
    cpu.push_back(thread_cpu_us() - c0);
    wall.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  return {median(wall), median(cpu)};
}

std::ostream& operator<<(std::ostream& out, const Timing& t) {
  return out << t.wall_us << " us (cpu " << t.cpu_us << " us)";
}
std::string json(const Timing& t) {
  return "{\"wall_us\": " + std::to_string(t.wall_us) +
         ", \"cpu_us\": " + std::to_string(t.cpu_us) + "}";
}

// The naive build: one box per obstacle cell, each edge computed as map_boxes computes it.
std::vector<vtt::PlanarBox> per_cell_boxes(const vtt::map::OccupancyGrid& grid) {
  std::vector<vtt::PlanarBox> boxes;
  for (int j = 0; j < grid.height; ++j) {
    for (int i = 0; i < grid.width; ++i) {
      if (vtt::map::is_obstacle(grid.at(i, j))) {
        boxes.push_back(vtt::map::cell_box(grid.geometry, {i, j, i + 1, j + 1}));
      }
    }
  }
  return boxes;
}

struct Method {
  const char* name;
  vtt::map::MergeMethod method;
};
constexpr Method kMethods[] = {{"row_runs", vtt::map::MergeMethod::kRowRuns},
                               {"stacked_runs", vtt::map::MergeMethod::kStackedRuns},
                               {"greedy", vtt::map::MergeMethod::kGreedy},
                               {"best", vtt::map::MergeMethod::kBest}};

void bench(const std::string& path, const Options& o) {
  const vtt::map_io::MapFile m = vtt::map_io::load_map(path);
  const vtt::map::OccupancyGrid& grid = m.grid;
  long long occupied = 0, unknown = 0, other = 0;
  for (const std::int8_t c : grid.cells) {
    occupied += c == vtt::map::kOccupied ? 1 : 0;
    unknown += c == vtt::map::kUnknown ? 1 : 0;
    other += (c != vtt::map::kOccupied && c != vtt::map::kUnknown && c != vtt::map::kFree) ? 1 : 0;
  }
  const long long obstacles = occupied + unknown + other;
  volatile std::size_t sink = 0;
  const Timing load = time_median(o.runs, [&] { sink = vtt::map_io::load_map(path).grid.width; });
  const Timing naive = time_median(o.runs, [&] { sink = per_cell_boxes(grid).size(); });
  std::vector<std::size_t> boxes;
  std::vector<Timing> merge;
  for (const Method& method : kMethods) {
    boxes.push_back(vtt::map::map_boxes(grid, method.method).obstacles.size());
    merge.push_back(
        time_median(o.runs, [&] { sink = vtt::map::map_boxes(grid, method.method).cells.size(); }));
  }
  const Timing best_time = merge.back();
  const std::size_t best = boxes.back();
  const long long cells = static_cast<long long>(grid.cells.size());
  if (o.json) {
    std::cout << "{\"map\": \"" << path << "\", \"width\": " << grid.width
              << ", \"height\": " << grid.height << ", \"cells\": " << cells
              << ", \"obstacle_cells\": " << obstacles << ", \"occupied\": " << occupied
              << ", \"unknown\": " << unknown << ", \"runs\": " << o.runs
              << ", \"fresh_memory\": " << (o.fresh_memory ? "true" : "false")
              << ", \"load\": " << json(load) << ", \"naive_per_cell\": " << json(naive);
    for (std::size_t k = 0; k < boxes.size(); ++k) {
      std::cout << ", \"" << kMethods[k].name << "\": {\"boxes\": " << boxes[k]
                << ", \"merge\": " << json(merge[k]) << "}";
    }
    std::cout << ", \"boxes_per_obstacle_cell\": "
              << static_cast<double>(best) / static_cast<double>(obstacles)
              << ", \"merge_over_naive_cpu\": " << best_time.cpu_us / naive.cpu_us << "}\n";
    return;
  }
  std::cout << std::fixed << std::setprecision(1);
  std::cout << path << ": " << grid.width << " x " << grid.height << " = " << cells
            << " cells, obstacle cells " << obstacles << " (occupied " << occupied << ", unknown "
            << unknown << ", scale " << other << ")\n";
  std::cout << "  load (yaml + image + pixel rules): " << load << ", median of " << o.runs << "\n";
  std::cout << "  baseline one box per obstacle cell: " << obstacles << " boxes, " << naive << "\n";
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    std::cout << "  " << std::left << std::setw(13) << kMethods[k].name << std::right
              << std::setw(7) << boxes[k] << " boxes, " << merge[k] << "\n";
  }
  std::cout << std::setprecision(4) << "  best: boxes / obstacle cells = "
            << static_cast<double>(best) / static_cast<double>(obstacles)
            << ", merge cpu time / naive per-cell cpu time = " << best_time.cpu_us / naive.cpu_us
            << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  if (!o.fresh_memory) {
    mallopt(M_MMAP_THRESHOLD, 256 * 1024 * 1024);
    mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);
  }
  try {
    for (const std::string& path : o.maps) bench(path, o);
  } catch (const vtt::config::ConfigError& e) {
    std::cerr << "vtt_bench_map: " << e.what() << "\n";
    return 1;
  } catch (const std::invalid_argument& e) {
    std::cerr << "vtt_bench_map: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
