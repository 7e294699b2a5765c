#include "io/dataset_cache.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <type_traits>

#include "common/atomic_file.h"
#include "common/error.h"
#include "io/load_options.h"

namespace pfslam {
namespace {

constexpr char kMagic[8] = {'P', 'F', 'S', 'L', 'A', 'M', 'D', 'S'};
constexpr std::uint32_t kVersion = 3;  // 2: start time in the header; 3: scan index

// Field-by-field binary output (host layout). Records with many samples go as one block
// of doubles, so reading a cache is a few large reads, not millions of small ones.
class Out {
 public:
  explicit Out(std::ostream& os) : os_(os) {}
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    os_.write(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void str(const std::string& s) {
    put<std::uint64_t>(s.size());
    os_.write(s.data(), static_cast<std::streamsize>(s.size()));
  }
  void block(const std::vector<double>& v) {
    put<std::uint64_t>(v.size());
    os_.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(8 * v.size()));
  }
  void floats(const std::vector<float>& v) {
    put<std::uint64_t>(v.size());
    os_.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(4 * v.size()));
  }
  void iso(const Eigen::Isometry3d& t) {
    for (int i = 0; i < 16; ++i) put(t.matrix().data()[i]);
  }
  void mat(const cv::Mat& m) {
    const cv::Mat c = m.isContinuous() ? m : m.clone();
    put<std::int32_t>(c.rows), put<std::int32_t>(c.cols), put<std::int32_t>(c.type());
    os_.write(reinterpret_cast<const char*>(c.data),
              static_cast<std::streamsize>(c.total() * c.elemSize()));
  }

 private:
  std::ostream& os_;
};

class In {
 public:
  In(std::istream& is, const std::filesystem::path& file) : is_(is), file_(file) {}
  template <class T>
  T get() {
    T v{};
    bytes(&v, sizeof v);
    return v;
  }
  std::uint64_t count(std::uint64_t maxCount) {
    const auto n = get<std::uint64_t>();
    if (n > maxCount) fail("a length of " + std::to_string(n) + " is implausible");
    return n;
  }
  std::string str() {
    std::string s(count(1u << 30), '\0');
    bytes(s.data(), s.size());
    return s;
  }
  std::vector<double> block() {
    std::vector<double> v(count(1ull << 32));
    bytes(v.data(), 8 * v.size());
    return v;
  }
  Eigen::Isometry3d iso() {
    Eigen::Isometry3d t;
    for (int i = 0; i < 16; ++i) t.matrix().data()[i] = get<double>();
    return t;
  }
  cv::Mat mat() {
    const auto rows = get<std::int32_t>(), cols = get<std::int32_t>(), type = get<std::int32_t>();
    if (rows < 0 || cols < 0 || rows > 100000 || cols > 100000) fail("bad image size");
    cv::Mat m;
    if (rows == 0 || cols == 0) return m;
    m.create(rows, cols, type);
    bytes(m.data, m.total() * m.elemSize());
    return m;
  }
  // Skips `n` bytes that must lie inside the file (of `size` bytes).
  void skip(std::uint64_t n, std::uint64_t size) {
    is_.seekg(static_cast<std::streamoff>(n), std::ios::cur);
    if (!is_ || static_cast<std::uint64_t>(is_.tellg()) > size) fail("truncated");
  }
  void bytes(void* out, std::size_t n) {
    is_.read(static_cast<char*>(out), static_cast<std::streamsize>(n));
    if (!is_) fail("truncated");
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw DataError(file_.string() + ": dataset cache: " + why);
  }

 private:
  std::istream& is_;
  std::filesystem::path file_;
};

template <class T>
void putOptional(Out& o, const std::optional<T>& v, void (*each)(Out&, const T&)) {
  o.put<std::uint8_t>(v.has_value());
  if (v) each(o, *v);
}

void putPose(Out& o, const Pose2& p) {
  o.put(p.x), o.put(p.y), o.put(p.theta);
}

Pose2 getPose(In& in) {
  Pose2 p;
  p.x = in.get<double>(), p.y = in.get<double>(), p.theta = in.get<double>();
  return p;
}

void putRobot(Out& o, const RobotModel& r) {
  o.str(r.name);
  o.put<std::int32_t>(static_cast<std::int32_t>(r.motionSource));
  o.put(r.metresPerTickLeft), o.put(r.metresPerTickRight), o.put(r.trackWidth);
  o.iso(r.lidarToBody);
  o.put(r.bodyHeight), o.put(r.headAboveBody), o.put(r.lidarAboveHead);
  putOptional<Eigen::Isometry3d>(o, r.depthCameraToBody,
                                 [](Out& out, const Eigen::Isometry3d& t) { out.iso(t); });
  putOptional<PinholeIntrinsics>(o, r.depthIntrinsics, [](Out& out, const PinholeIntrinsics& k) {
    out.put(k.fx), out.put(k.fy), out.put(k.cx), out.put(k.cy);
    out.put<std::int32_t>(k.width), out.put<std::int32_t>(k.height);
  });
  putOptional<Eigen::Isometry3d>(o, r.stereoToBody,
                                 [](Out& out, const Eigen::Isometry3d& t) { out.iso(t); });
  putOptional<StereoCalibration>(o, r.stereo, [](Out& out, const StereoCalibration& s) {
    for (const cv::Mat* m :
         {&s.leftK, &s.leftD, &s.leftR, &s.leftP, &s.rightK, &s.rightD, &s.rightR, &s.rightP})
      out.mat(*m);
    out.put<std::int32_t>(s.width), out.put<std::int32_t>(s.height), out.put(s.baseline);
  });
}

RobotModel getRobot(In& in) {
  RobotModel r;
  r.name = in.str();
  r.motionSource = static_cast<MotionSource>(in.get<std::int32_t>());
  r.metresPerTickLeft = in.get<double>(), r.metresPerTickRight = in.get<double>();
  r.trackWidth = in.get<double>();
  r.lidarToBody = in.iso();
  r.bodyHeight = in.get<double>(), r.headAboveBody = in.get<double>();
  r.lidarAboveHead = in.get<double>();
  if (in.get<std::uint8_t>()) r.depthCameraToBody = in.iso();
  if (in.get<std::uint8_t>()) {
    PinholeIntrinsics k;
    k.fx = in.get<double>(), k.fy = in.get<double>(), k.cx = in.get<double>();
    k.cy = in.get<double>(), k.width = in.get<std::int32_t>(), k.height = in.get<std::int32_t>();
    r.depthIntrinsics = k;
  }
  if (in.get<std::uint8_t>()) r.stereoToBody = in.iso();
  if (in.get<std::uint8_t>()) {
    StereoCalibration s;
    for (cv::Mat* m :
         {&s.leftK, &s.leftD, &s.leftR, &s.leftP, &s.rightK, &s.rightD, &s.rightR, &s.rightP})
      *m = in.mat();
    s.width = in.get<std::int32_t>(), s.height = in.get<std::int32_t>();
    s.baseline = in.get<double>();
    r.stereo = std::move(s);
  }
  return r;
}

// Bytes of one scan record as putScans writes it.
std::uint64_t scanBytes(const Scan& s) {
  return 8 + 4 * 4 + 8 + 4 * s.ranges.size() + 1 + (s.odometry ? 24 : 0) + 1 + (s.head ? 16 : 0);
}

// The scans' times and record sizes first (a reader with a time window seeks past the
// scans it drops in one step per gap), then the records.
void putScans(Out& o, const std::vector<Scan>& scans) {
  std::vector<double> times, sizes;
  for (const Scan& s : scans) times.push_back(s.t), sizes.push_back(double(scanBytes(s)));
  o.block(times);
  o.block(sizes);  // exact: record sizes are far below 2^53
  for (const Scan& s : scans) {
    o.put(s.t), o.put(s.angleMin), o.put(s.angleIncrement), o.put(s.rangeMin), o.put(s.rangeMax);
    o.floats(s.ranges);
    putOptional<Pose2>(o, s.odometry, putPose);
    putOptional<HeadAngles>(
        o, s.head, [](Out& out, const HeadAngles& h) { out.put(h.neckYaw), out.put(h.headPitch); });
  }
}

Scan getScan(In& in) {
  Scan s;
  s.t = in.get<double>(), s.angleMin = in.get<float>(), s.angleIncrement = in.get<float>();
  s.rangeMin = in.get<float>(), s.rangeMax = in.get<float>();
  s.ranges.resize(in.count(1u << 24));
  in.bytes(s.ranges.data(), sizeof(float) * s.ranges.size());
  if (in.get<std::uint8_t>()) s.odometry = getPose(in);
  if (in.get<std::uint8_t>()) {
    HeadAngles h;
    h.neckYaw = in.get<double>(), h.headPitch = in.get<double>();
    s.head = h;
  }
  return s;
}

// The scans with t0 <= t <= t1; the others are skipped, not read.
std::vector<Scan> getScans(In& in, double t0, double t1, std::uint64_t fileSize) {
  const std::vector<double> times = in.block(), sizes = in.block();
  if (sizes.size() != times.size()) in.fail("scan index of the wrong size");
  std::vector<Scan> scans;
  std::uint64_t skip = 0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (times[i] < t0 || times[i] > t1) {
      skip += static_cast<std::uint64_t>(sizes[i]);
      continue;
    }
    if (skip) in.skip(skip, fileSize), skip = 0;
    scans.push_back(getScan(in));
  }
  if (skip) in.skip(skip, fileSize);
  return scans;
}

// Records of `width` doubles each (time first) as one block.
template <class R>
void putRecords(Out& o, const std::vector<R>& records, std::size_t width,
                void (*pack)(const R&, double*)) {
  std::vector<double> v(records.size() * width);
  for (std::size_t i = 0; i < records.size(); ++i) pack(records[i], &v[i * width]);
  o.block(v);
}

template <class R>
std::vector<R> getRecords(In& in, std::size_t width, void (*unpack)(const double*, R&)) {
  const std::vector<double> v = in.block();
  if (v.size() % width != 0) in.fail("a record block of the wrong size");
  std::vector<R> records(v.size() / width);
  for (std::size_t i = 0; i < records.size(); ++i) unpack(&v[i * width], records[i]);
  return records;
}

void putStreams(Out& o, const Dataset& d) {
  putRecords<WheelTicks>(o, d.wheelTicks, 3, [](const WheelTicks& r, double* v) {
    v[0] = r.t, v[1] = r.left, v[2] = r.right;
  });
  putRecords<ImuSample>(o, d.imu, 7, [](const ImuSample& r, double* v) {
    v[0] = r.t;
    for (int k = 0; k < 3; ++k) v[1 + k] = r.angularVelocity[k], v[4 + k] = r.linearAcceleration[k];
  });
  putRecords<FogSample>(o, d.fog, 4, [](const FogSample& r, double* v) {
    v[0] = r.t, v[1] = r.delta[0], v[2] = r.delta[1], v[3] = r.delta[2];
  });
  putRecords<OdometryPose>(o, d.odometry, 6, [](const OdometryPose& r, double* v) {
    v[0] = r.t, v[1] = r.pose.x, v[2] = r.pose.y, v[3] = r.pose.theta, v[4] = r.tv, v[5] = r.rv;
  });
  putRecords<JointSample>(o, d.joints, 3, [](const JointSample& r, double* v) {
    v[0] = r.t, v[1] = r.angles.neckYaw, v[2] = r.angles.headPitch;
  });
}

void getStreams(In& in, Dataset& d) {
  d.wheelTicks = getRecords<WheelTicks>(
      in, 3, [](const double* v, WheelTicks& r) { r.t = v[0], r.left = v[1], r.right = v[2]; });
  d.imu = getRecords<ImuSample>(in, 7, [](const double* v, ImuSample& r) {
    r.t = v[0];
    for (int k = 0; k < 3; ++k) r.angularVelocity[k] = v[1 + k], r.linearAcceleration[k] = v[4 + k];
  });
  d.fog = getRecords<FogSample>(in, 4, [](const double* v, FogSample& r) {
    r.t = v[0], r.delta = Eigen::Vector3d(v[1], v[2], v[3]);
  });
  d.odometry = getRecords<OdometryPose>(in, 6, [](const double* v, OdometryPose& r) {
    r.t = v[0], r.pose = {v[1], v[2], v[3]}, r.tv = v[4], r.rv = v[5];
  });
  d.joints = getRecords<JointSample>(in, 3, [](const double* v, JointSample& r) {
    r.t = v[0], r.angles = {v[1], v[2]};
  });
}

void putGroundTruth(Out& o, const GroundTruth& g) {
  putRecords<TimedPose>(o, g.poses, 4, [](const TimedPose& p, double* v) {
    v[0] = p.t, v[1] = p.pose.x, v[2] = p.pose.y, v[3] = p.pose.theta;
  });
  o.mat(g.occupancy), o.mat(g.floorColour);
  o.put(g.originX), o.put(g.originY), o.put(g.resolution);
}

GroundTruth getGroundTruth(In& in) {
  GroundTruth g;
  g.poses = getRecords<TimedPose>(in, 4, [](const double* v, TimedPose& p) {
    p.t = v[0], p.pose = {v[1], v[2], v[3]};
  });
  g.occupancy = in.mat(), g.floorColour = in.mat();
  g.originX = in.get<double>(), g.originY = in.get<double>(), g.resolution = in.get<double>();
  return g;
}

// Stereo frames (paths and in-memory images) and RGB-D frame headers; the RGB-D images
// follow at the end of the file.
void putFrames(Out& o, const Dataset& d) {
  o.put<std::uint64_t>(d.stereo.size());
  for (const StereoFrame& f : d.stereo) {
    o.put(f.t), o.str(f.leftPath), o.str(f.rightPath), o.mat(f.left), o.mat(f.right);
  }
  o.put<std::uint64_t>(d.rgbd.size());
  for (const RgbdFrame& f : d.rgbd)
    o.put(f.t), o.put(f.rgbTime), o.str(f.disparityPath), o.str(f.rgbPath);
}

void getFrames(In& in, Dataset& d) {
  d.stereo.resize(in.count(1ull << 28));
  for (StereoFrame& f : d.stereo) {
    f.t = in.get<double>(), f.leftPath = in.str(), f.rightPath = in.str();
    f.left = in.mat(), f.right = in.mat();
  }
  d.rgbd.resize(in.count(1ull << 28));
  for (RgbdFrame& f : d.rgbd) {
    f.t = in.get<double>(), f.rgbTime = in.get<double>();
    f.disparityPath = in.str(), f.rgbPath = in.str();
  }
}

std::uint64_t matBytes(const cv::Mat& m) {
  return 12 + (m.rows > 0 && m.cols > 0 ? m.total() * m.elemSize() : 0);
}

void writeCache(std::ostream& os, const Dataset& d) {
  Out o(os);
  os.write(kMagic, sizeof kMagic);
  o.put(kVersion);
  o.put(d.startTime());  // a reader's time window is relative to it (load_options.h)
  o.str(d.name), o.str(d.format), o.str(d.sourcePath);
  putRobot(o, d.robot);
  putScans(o, d.scans);
  putStreams(o, d);
  o.put<std::uint8_t>(d.groundTruth.has_value());
  if (d.groundTruth) putGroundTruth(o, *d.groundTruth);
  o.put<std::uint64_t>(d.metadata.size());
  for (const auto& [key, value] : d.metadata) o.str(key), o.str(value);
  putFrames(o, d);
  for (const RgbdFrame& f : d.rgbd) {
    o.put<std::uint64_t>(matBytes(f.disparity) + matBytes(f.rgb));
    o.mat(f.disparity), o.mat(f.rgb);
  }
}

}  // namespace

void writeDatasetCache(const Dataset& dataset, const std::filesystem::path& file) {
  writeFileAtomically(file, [&](std::ostream& os) { writeCache(os, dataset); });
}

Dataset readDatasetCache(const std::filesystem::path& file, const LoadOptions& options) {
  validateLoadOptions(options);
  std::ifstream is(file, std::ios::binary);
  if (!is) throw DataError(file.string() + ": cannot open the dataset cache");
  In in(is, file);
  std::error_code ec;
  const std::uint64_t fileSize = std::filesystem::file_size(file, ec);
  char magic[sizeof kMagic] = {};
  in.bytes(magic, sizeof magic);
  if (std::memcmp(magic, kMagic, sizeof kMagic) != 0) in.fail("not a dataset cache (bad magic)");
  if (const auto v = in.get<std::uint32_t>(); v != kVersion)
    in.fail("format version " + std::to_string(v) + ", expected " + std::to_string(kVersion));
  // The window applyLoadOptions would keep on the whole dataset, from its start time:
  // records outside it (scan ranges, RGB-D images) are skipped instead of read.
  const double start = in.get<double>();
  const bool windowed = options.timeBegin > 0.0 || std::isfinite(options.timeEnd);
  const double t0 = windowed ? start + options.timeBegin : -INFINITY;
  const double t1 = windowed ? start + options.timeEnd : INFINITY;
  Dataset d;
  d.name = in.str(), d.format = in.str(), d.sourcePath = in.str();
  d.robot = getRobot(in);
  d.scans = getScans(in, t0, t1, fileSize);
  getStreams(in, d);
  if (in.get<std::uint8_t>()) d.groundTruth = getGroundTruth(in);
  for (auto n = in.count(1u << 20); n > 0; --n) {
    std::string key = in.str();
    d.metadata[key] = in.str();
  }
  getFrames(in, d);
  for (RgbdFrame& f : d.rgbd) {
    const auto size = in.get<std::uint64_t>();
    if (f.t < t0 || f.t > t1) {
      in.skip(size, fileSize);
      continue;
    }
    f.disparity = in.mat(), f.rgb = in.mat();
  }
  if (windowed) keepTimeWindow(d, t0, t1);
  LoadOptions rest = options;  // beam decimation and max range; the window is applied
  rest.timeBegin = 0.0;
  rest.timeEnd = INFINITY;
  applyLoadOptions(d, rest);
  return d;
}

namespace {

// The magic and version of `path`; version 0 when it is not a readable cache.
std::uint32_t cacheVersion(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return 0;
  std::ifstream is(path, std::ios::binary);
  char magic[sizeof kMagic] = {};
  std::uint32_t version = 0;
  if (!is.read(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof kMagic) != 0) return 0;
  return is.read(reinterpret_cast<char*>(&version), sizeof version) ? std::max(version, 1u) : 1u;
}

}  // namespace

bool isDatasetCache(const std::filesystem::path& path) {
  return cacheVersion(path) != 0;
}

bool isCurrentDatasetCache(const std::filesystem::path& path) {
  return cacheVersion(path) == kVersion;
}

int DatasetCacheLoader::canRead(const std::string& path) const {
  return isDatasetCache(path) ? 100 : 0;
}

Dataset DatasetCacheLoader::load(const std::string& path, const LoadOptions& options,
                                 const ProgressFn& progress, std::stop_token stop) const {
  if (!reportProgress(progress, stop, 0, 1)) throw Cancelled();
  Dataset d = readDatasetCache(path, options);
  reportProgress(progress, stop, 1, 1);
  return d;
}

}  // namespace pfslam
