// Loader benchmarks: wall time to load the CARMEN logs (bzip2 + parse), and npz reader
// throughput in bytes_per_second of decompressed array data:
//   BM_NpzRead/<scans>/<deflate>        NpzReader::read of a (1081, scans) float32
//                                       "ranges" member, as a Hokuyo log holds it
//   BM_NpzRangesToFloat/<scans>/<deflate>  the same plus toFloat(), the ECE276A
//                                       loader's path to a typed buffer
//   BM_NpzUcsdPr2                        every array of the real Encoders20/Imu20/
//                                       Kinect20.npz, read and converted to double
//   BM_LoadHokuyo                        the ECE276A loader on a (1081, 5000) Hokuyo file
//   BM_LoadUcsdPr2                       the ECE276A loader on the real folder
// deflate: 0 = stored, 1 = deflate level 1 (NpzWriter), 6 = level 6 (numpy's
// savez_compressed default). Data from PFSLAM_DATA (data/README.md); absent files skip.
#include <benchmark/benchmark.h>

#include <unistd.h>
#include <zip.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "common/data_locator.h"
#include "datasets/open_dataset.h"
#include "io/npz_reader.h"
#include "io/npz_writer.h"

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

constexpr std::size_t kBeams = 1081;

// An npz with one (1081, scans) float32 "ranges" array like a Hokuyo log: smooth ranges
// with noise in the low mantissa bits, so that deflate compresses it realistically.
// Returns the path; `dataBytes` is the array's data size.
std::filesystem::path syntheticNpz(std::size_t scans, int level, std::size_t& dataBytes) {
  std::vector<float> r(kBeams * scans);
  unsigned x = 12345;
  for (std::size_t i = 0; i < r.size(); ++i) {
    x = x * 1664525u + 1013904223u;
    r[i] = 2.0F + std::sin(0.001F * static_cast<float>(i % 7919)) +
           1e-3F * static_cast<float>(x >> 24);
  }
  std::string dict =
      "{'descr': '<f4', 'fortran_order': False, 'shape': (1081, " + std::to_string(scans) + "), }";
  while ((10 + dict.size() + 1) % 64 != 0) dict += ' ';
  dict += '\n';
  std::string npy("\x93NUMPY\x01\x00", 8);
  npy += static_cast<char>(dict.size() & 0xff);
  npy += static_cast<char>(dict.size() >> 8);
  npy += dict;
  const std::size_t header = npy.size();
  dataBytes = r.size() * sizeof(float);
  npy.resize(header + dataBytes);
  std::memcpy(npy.data() + header, r.data(), dataBytes);
  const auto path = std::filesystem::temp_directory_path() /
                    ("pfslam-bench-" + std::to_string(getpid()) + "-" + std::to_string(scans) +
                     "-" + std::to_string(level) + ".npz");
  int err = 0;
  zip_t* z = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &err);
  zip_source_t* src = zip_source_buffer(z, npy.data(), npy.size(), 0);
  const zip_int64_t idx = zip_file_add(z, "ranges.npy", src, ZIP_FL_OVERWRITE);
  zip_set_file_compression(z, static_cast<zip_uint64_t>(idx),
                           level == 0 ? ZIP_CM_STORE : ZIP_CM_DEFLATE,
                           static_cast<zip_uint32_t>(level));
  zip_close(z);
  return path;
}

template <typename Fn>
void npzThroughput(benchmark::State& state, Fn&& readOnce) {
  const auto scans = static_cast<std::size_t>(state.range(0));
  const int level = static_cast<int>(state.range(1));
  std::size_t bytes = 0;
  const auto path = syntheticNpz(scans, level, bytes);
  for (auto _ : state) readOnce(path);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
  state.counters["compressed_MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
  std::filesystem::remove(path);
}

void BM_NpzRead(benchmark::State& state) {
  npzThroughput(state, [](const std::filesystem::path& path) {
    const NpzReader npz(path);
    const NpyArray a = npz.read("ranges");
    benchmark::DoNotOptimize(a.size());
  });
}
void BM_NpzRangesToFloat(benchmark::State& state) {
  npzThroughput(state, [](const std::filesystem::path& path) {
    const NpzReader npz(path);
    const std::vector<float> v = npz.read("ranges").toFloat();
    benchmark::DoNotOptimize(v.data());
  });
}
void npzArgs(benchmark::internal::Benchmark* b) {
  b->ArgNames({"scans", "deflate"});
  for (long level : {0, 1, 6}) b->Args({5000, level});
  b->Args({12000, 0})->Args({12000, 1});
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}
BENCHMARK(BM_NpzRead)->Apply(npzArgs);
BENCHMARK(BM_NpzRangesToFloat)->Apply(npzArgs);

// Every array of the real ECE276A files, read and converted as the loader does.
void BM_NpzUcsdPr2(benchmark::State& state) {
  std::vector<std::filesystem::path> files;
  for (const char* f : {"ucsd_pr2/Encoders20.npz", "ucsd_pr2/Imu20.npz", "ucsd_pr2/Kinect20.npz"}) {
    if (const auto p = findDataFile(f)) files.push_back(*p);
  }
  if (files.empty()) {
    state.SkipWithError("ucsd_pr2 npz files not found (set PFSLAM_DATA)");
    return;
  }
  std::size_t bytes = 0;
  for (auto _ : state) {
    bytes = 0;
    for (const auto& file : files) {
      const NpzReader npz(file);
      for (const std::string& name : npz.names()) {
        const NpyArray a = npz.read(name);
        const std::vector<double> v = a.toDouble();
        benchmark::DoNotOptimize(v.data());
        bytes += a.size() * a.header().itemSize;
      }
    }
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
  state.counters["array_MB"] = static_cast<double>(bytes) / 1e6;
}
BENCHMARK(BM_NpzUcsdPr2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The ECE276A loader on a folder holding only a (1081, 5000) float32 Hokuyo20.npz written
// by NpzWriter (deflate level 1, as `pfslam sim --out` writes it): npz read plus 5000
// Scan records; bytes = the ranges array.
void BM_LoadHokuyo(benchmark::State& state) {
  const std::size_t scans = 5000;
  const auto folder =
      std::filesystem::temp_directory_path() / ("pfslam-bench-hokuyo-" + std::to_string(getpid()));
  std::vector<float> r(kBeams * scans);
  for (std::size_t i = 0; i < r.size(); ++i) {
    r[i] = 2.0F + std::sin(0.001F * static_cast<float>(i % 7919)) +
           1e-3F * static_cast<float>((i * 2654435761u) >> 24 & 255u);
  }
  std::vector<double> t(scans);
  for (std::size_t k = 0; k < scans; ++k) t[k] = 1000.0 + 0.025 * static_cast<double>(k);
  NpzWriter npz;
  npz.addScalar("angle_min", -2.356194490192345);
  npz.addScalar("angle_max", 2.356194490192345);
  npz.addScalar("angle_increment", 4.71238898038469 / 1080.0);
  npz.addScalar("range_min", 0.1);
  npz.addScalar("range_max", 30.0);
  npz.addFloat32("ranges", r, {kBeams, scans});
  npz.addFloat64("time_stamps", t, {scans});
  npz.write(folder / "Hokuyo20.npz");
  for (auto _ : state) {
    const Dataset d = openDataset(folder.string());
    benchmark::DoNotOptimize(d.scans.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * r.size() * sizeof(float)));
  std::filesystem::remove_all(folder);
}
BENCHMARK(BM_LoadHokuyo)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_LoadUcsdPr2(benchmark::State& state) {
  const auto folder = findDataFile("ucsd_pr2");
  if (!folder) {
    state.SkipWithError("ucsd_pr2 not found (set PFSLAM_DATA)");
    return;
  }
  for (auto _ : state) {
    const Dataset d = openDataset(folder->string());
    benchmark::DoNotOptimize(d.imu.data());
  }
}
BENCHMARK(BM_LoadUcsdPr2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
