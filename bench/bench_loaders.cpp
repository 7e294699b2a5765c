// Loader benchmarks: wall time to load the CARMEN logs (bzip2 + parse), and npz reader
// throughput (MB/s of decompressed array bytes) on a large synthetic archive, stored
// and deflated. Data from PFSLAM_DATA (data/README.md); absent logs are skipped.
#include <benchmark/benchmark.h>

#include <zip.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "common/data_locator.h"
#include "io/loader_registry.h"
#include "io/npz_reader.h"

namespace {

using namespace pfslam;

void loadLog(benchmark::State& state, const char* relative) {
  const auto path = findDataFile(relative);
  if (!path) {
    state.SkipWithError("dataset file not found (set PFSLAM_DATA)");
    return;
  }
  std::size_t scans = 0;
  for (auto _ : state) {
    const Dataset d = openDataset(path->string());
    scans = d.scans.size();
    benchmark::DoNotOptimize(scans);
  }
  state.counters["scans"] = static_cast<double>(scans);
}

void BM_LoadIntel(benchmark::State& s) {
  loadLog(s, "carmen/intel.clf.bz2");
}
void BM_LoadAces(benchmark::State& s) {
  loadLog(s, "carmen/aces.clf.bz2");
}
void BM_LoadMitCsail(benchmark::State& s) {
  loadLog(s, "carmen/mit-csail.clf.bz2");
}
BENCHMARK(BM_LoadIntel)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
BENCHMARK(BM_LoadAces)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
BENCHMARK(BM_LoadMitCsail)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

// An npz with one (1081, N) float32 "ranges" array like a Hokuyo log: smooth ranges
// with noise in the low mantissa bits, so that deflate compresses it realistically.
std::filesystem::path syntheticNpz(bool store, std::size_t& arrayBytes) {
  const std::size_t beams = 1081, scans = 12000;
  std::vector<float> r(beams * scans);
  unsigned x = 12345;
  for (std::size_t i = 0; i < r.size(); ++i) {
    x = x * 1664525u + 1013904223u;
    r[i] = 2.0F + std::sin(0.001F * static_cast<float>(i % 7919)) +
           1e-3F * static_cast<float>(x >> 24);
  }
  std::string dict = "{'descr': '<f4', 'fortran_order': False, 'shape': (1081, 12000), }";
  while ((10 + dict.size() + 1) % 64 != 0) dict += ' ';
  dict += '\n';
  std::string npy("\x93NUMPY\x01\x00", 8);
  npy += static_cast<char>(dict.size() & 0xff);
  npy += static_cast<char>(dict.size() >> 8);
  npy += dict;
  const std::size_t header = npy.size();
  npy.resize(header + r.size() * sizeof(float));
  std::memcpy(npy.data() + header, r.data(), r.size() * sizeof(float));
  arrayBytes = npy.size();
  const auto path = std::filesystem::temp_directory_path() /
                    (std::string("pfslam-bench-") + (store ? "stored" : "deflated") + ".npz");
  int err = 0;
  zip_t* z = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &err);
  zip_source_t* src = zip_source_buffer(z, npy.data(), npy.size(), 0);
  const zip_int64_t idx = zip_file_add(z, "ranges.npy", src, ZIP_FL_OVERWRITE);
  zip_set_file_compression(z, static_cast<zip_uint64_t>(idx), store ? ZIP_CM_STORE : ZIP_CM_DEFLATE,
                           1);
  zip_close(z);
  return path;
}

void npzThroughput(benchmark::State& state, bool store) {
  std::size_t bytes = 0;
  const auto path = syntheticNpz(store, bytes);
  for (auto _ : state) {
    const NpzReader npz(path);
    const NpyArray a = npz.read("ranges");
    benchmark::DoNotOptimize(a.size());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
  state.counters["compressed_MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
  std::filesystem::remove(path);
}

void BM_NpzReadStored(benchmark::State& s) {
  npzThroughput(s, true);
}
void BM_NpzReadDeflated(benchmark::State& s) {
  npzThroughput(s, false);
}
BENCHMARK(BM_NpzReadStored)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_NpzReadDeflated)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
