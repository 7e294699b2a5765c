#include "slam/memory_estimate.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "common/error.h"

namespace pfslam {
namespace {

constexpr double kMatchingGridBytesPerCell = 9.0;  // pf: log-odds + rasters
constexpr double kMapGridBytesPerCell = 4.0;       // dr: log-odds alone
constexpr double kParticleBytes = 160.0;
constexpr double kTileSide = 32.0;
constexpr double kTileBytes = 5.0 * 1024.0;  // float log-odds + uint8 distance per cell
constexpr double kChunkTiles = 64.0;         // 8 × 8 tiles per chunk (TiledGrid::Chunk)
constexpr double kChunkBytes = 1280.0;       // 64 tile pointers + 64 stamps
constexpr double kTablePointerBytes = 16.0;  // std::shared_ptr<Chunk>
constexpr double kHistoryBytesPerScan = 200.0;

double sideCells(double sideMetres, double resolution) {
  return std::ceil(sideMetres / resolution - 1e-6);  // 80 / 0.002 is 40000.000…1
}

std::string cellsText(double side) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.0f x %.0f cells", side, side);
  return buf;
}

double datasetMaxRange(const Dataset& d, double optionMax) {
  float r = 0.0F;
  for (const Scan& s : d.scans) {
    if (std::isfinite(s.rangeMax)) r = std::max(r, s.rangeMax);
  }
  return r > 0.0F ? std::min<double>(r, optionMax) : optionMax;
}

void addGrid(MemoryEstimate& e, const std::string& engine, const SlamOptions& o) {
  const double side = sideCells(o.mapping.initialSize, o.mapping.resolution);
  e.items.push_back(
      {engine + " grid (" + cellsText(side) + ")", "mapping.resolution",
       side * side * (engine == "dr" ? kMapGridBytesPerCell : kMatchingGridBytesPerCell)});
}

void addRbpf(MemoryEstimate& e, const SlamOptions& o, double range) {
  const RbpfOptions& r = o.rbpf;
  const double reach = std::min(range, r.maxUrange);
  const double side = sideCells(std::max(o.mapping.initialSize, 2.0 * reach), r.mapping.resolution);
  const double tiles = std::ceil(side / kTileSide) * std::ceil(side / kTileSide);
  // One scan writes about the tiles of a half disc of radius maxUrange.
  const double scanCells =
      std::numbers::pi * reach * reach / 2.0 / (r.mapping.resolution * r.mapping.resolution);
  const double scanTiles = std::min(tiles, std::ceil(scanCells / (kTileSide * kTileSide)) + 1.0);
  const double n = static_cast<double>(r.filter.particles);
  e.items.push_back(
      {"rbpf shared map (" + cellsText(side) + ")", "rbpf.mapping.resolution", tiles * kTileBytes});
  e.items.push_back(
      {"rbpf per-particle maps (" + std::to_string(r.filter.particles) + " particles)",
       "rbpf.filter.particles",
       n * (std::ceil(tiles / kChunkTiles) * kTablePointerBytes + scanTiles * kTileBytes +
            std::ceil(scanTiles / kChunkTiles + 1.0) * kChunkBytes)});
}

}  // namespace

double MemoryEstimate::totalBytes() const {
  double sum = 0.0;
  for (const MemoryItem& i : items) sum += i.bytes;
  return sum;
}

const MemoryItem& MemoryEstimate::driving() const {
  return *std::max_element(
      items.begin(), items.end(),
      [](const MemoryItem& a, const MemoryItem& b) { return a.bytes < b.bytes; });
}

MemoryEstimate estimateRunMemory(const SlamOptions& o, const std::vector<std::string>& engines,
                                 const Dataset& d) {
  MemoryEstimate e;
  double beams = 0.0;
  for (const Scan& s : d.scans) beams += static_cast<double>(s.ranges.size());
  e.items.push_back(
      {"dataset ranges (" + std::to_string(d.scans.size()) + " scans)", "", beams * sizeof(float)});
  const double range = datasetMaxRange(d, o.scan.maxRange);
  const double scans = static_cast<double>(d.scans.size());
  for (const std::string& name : engines) {
    if (name == "rbpf") {
      addRbpf(e, o, range);
    } else {
      addGrid(e, name, o);
    }
    if (name == "pf") {
      e.items.push_back({"pf particles (" + std::to_string(o.filter.particles) + ")",
                         "filter.particles",
                         static_cast<double>(o.filter.particles) * kParticleBytes});
    }
    e.items.push_back({name + " history", "", scans * kHistoryBytesPerScan});
  }
  return e;
}

std::string formatBytes(double bytes) {
  static const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  int u = 0;
  while (bytes >= 1000.0 && u < 6) {
    bytes /= 1000.0;
    ++u;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, u == 0 ? "%.0f %s" : "%.1f %s", bytes, units[u]);
  return buf;
}

double defaultMemoryLimit() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page <= 0) return 0.0;
  return static_cast<double>(pages) * static_cast<double>(page) / 2.0;
}

double parseByteSize(const std::string& text, const std::string& what) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  std::string unit = text.substr(used);
  if (!unit.empty() && (unit.back() == 'B' || unit.back() == 'b')) unit.pop_back();
  static const std::pair<const char*, double> units[] = {{"", 1.0},
                                                         {"k", 1e3},
                                                         {"K", 1e3},
                                                         {"M", 1e6},
                                                         {"G", 1e9},
                                                         {"T", 1e12},
                                                         {"Ki", 1024.0},
                                                         {"Mi", 1048576.0},
                                                         {"Gi", 1073741824.0},
                                                         {"Ti", 1099511627776.0}};
  for (const auto& [name, scale] : units) {
    if (used > 0 && unit == name && value > 0.0 && std::isfinite(value)) return value * scale;
  }
  throw ConfigError(what + " " + text + ": expected a positive size such as 4G, 512M or 2GiB");
}

}  // namespace pfslam
