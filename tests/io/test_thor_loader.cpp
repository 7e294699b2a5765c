// THOR loader: the real joint file, written lidar/joint .mat files (matio) with exact
// values, the head-angle join and odometry integration, and bad input.
#include <QtTest>

#include <matio.h>
#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <functional>
#include <numbers>

#include "datasets/open_dataset.h"
#include "io/mat_reader.h"
#include "io/thor_loader.h"
#include "io_test_util.h"
#include "support/temp_dir.h"
#include "support/test_data.h"

using namespace pfslam;
using namespace pfslam::test;

namespace {

matvar_t* doubles(const char* name, std::size_t rows, std::size_t cols, std::vector<double> v) {
  std::size_t dims[2] = {rows, cols};
  return Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, v.data(), 0);  // copies
}

struct LidarElement {
  double t;
  std::vector<double> scan;
  std::vector<double> deltaPose;
};

std::vector<double> rampScan(double base) {
  std::vector<double> s(ThorLoader::kBeams);
  for (std::size_t b = 0; b < s.size(); ++b) s[b] = base + 0.01 * b;
  return s;
}

// Writes `lidar` as a 1×N struct array with fields t, scan, delta_pose.
void writeLidar(const std::filesystem::path& p, const std::vector<LidarElement>& elements) {
  mat_t* mat = Mat_CreateVer(p.c_str(), nullptr, MAT_FT_MAT5);
  const char* fields[] = {"t", "scan", "delta_pose"};
  std::size_t dims[2] = {1, elements.size()};
  matvar_t* s = Mat_VarCreateStruct("lidar", 2, dims, fields, 3);
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const LidarElement& e = elements[i];
    Mat_VarSetStructFieldByName(s, "t", i, doubles("t", 1, 1, {e.t}));
    Mat_VarSetStructFieldByName(s, "scan", i, doubles("scan", 1, e.scan.size(), e.scan));
    Mat_VarSetStructFieldByName(s, "delta_pose", i,
                                doubles("delta_pose", 1, e.deltaPose.size(), e.deltaPose));
  }
  Mat_VarWrite(mat, s, MAT_COMPRESSION_ZLIB);
  Mat_VarFree(s);
  Mat_Close(mat);
}

void writeJoint(const std::filesystem::path& p, const std::vector<double>& ts,
                const std::vector<double>& yaw, const std::vector<double>& pitch,
                matio_compression compression = MAT_COMPRESSION_ZLIB) {
  mat_t* mat = Mat_CreateVer(p.c_str(), nullptr, MAT_FT_MAT5);
  std::vector<double> angles;  // 2×N column-major
  for (std::size_t k = 0; k < ts.size(); ++k) {
    angles.push_back(yaw[k]);
    angles.push_back(pitch[k]);
  }
  matvar_t* a = doubles("head_angles", 2, ts.size(), angles);
  matvar_t* t = doubles("ts", 1, ts.size(), ts);
  Mat_VarWrite(mat, a, compression);
  Mat_VarWrite(mat, t, compression);
  Mat_VarFree(a);
  Mat_VarFree(t);
  Mat_Close(mat);
}

std::vector<LidarElement> threeScans() {
  return {{10.0, rampScan(1.0), {0.0, 0.0, 0.0}},
          {10.1, rampScan(2.0), {0.5, 0.0, 0.1}},
          {10.2, rampScan(3.0), {0.25, -0.5, -0.3}}};
}

// The dimensions sub-element of a rows × cols array as MAT v5 stores it (little-endian
// miINT32 tag, 8 bytes, then the two int32).
std::string dimsElement(std::uint32_t rows, std::uint32_t cols) {
  const std::uint32_t words[4] = {5, 8, rows, cols};
  return {reinterpret_cast<const char*>(words), sizeof(words)};
}

// Applies `edit` to the data elements of the MAT v5 file `bytes` (after its 128-byte
// header), also inside its compressed (miCOMPRESSED, type 15) elements, which are
// inflated, edited and deflated again; returns the sum of what `edit` returned.
int editMat(std::string& bytes, const std::function<int(std::string&)>& edit) {
  int n = 0;
  std::string out = bytes.substr(0, 128);
  for (std::size_t offset = 128; offset + 8 <= bytes.size();) {
    std::uint32_t tag[2];
    std::memcpy(tag, bytes.data() + offset, 8);
    std::string body = bytes.substr(offset + 8, tag[0] == 15 ? tag[1] : (tag[1] + 7) / 8 * 8);
    offset += 8 + body.size();
    if (tag[0] == 15) {
      std::string plain(1 << 16, '\0');
      uLongf plainSize = plain.size();
      uncompress(reinterpret_cast<Bytef*>(plain.data()), &plainSize,
                 reinterpret_cast<const Bytef*>(body.data()), body.size());
      plain.resize(plainSize);
      n += edit(plain);
      std::string packed(compressBound(plain.size()), '\0');
      uLongf packedSize = packed.size();
      compress(reinterpret_cast<Bytef*>(packed.data()), &packedSize,
               reinterpret_cast<const Bytef*>(plain.data()), plain.size());
      body = packed.substr(0, packedSize);
      tag[1] = static_cast<std::uint32_t>(body.size());
    } else {
      n += edit(body);
    }
    out.append(reinterpret_cast<const char*>(tag), 8).append(body);
  }
  bytes = out;
  return n;
}

// Replaces every `from` by `to` (same length) in the MAT v5 file `bytes`; returns how
// many were replaced.
int patchMat(std::string& bytes, const std::string& from, const std::string& to) {
  return editMat(bytes, [&](std::string& s) {
    int n = 0;
    for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + 1), ++n)
      s.replace(at, to.size(), to);
    return n;
  });
}

// The little-endian bytes of `words` (tags and values as MAT v5 stores them).
std::string wordBytes(std::initializer_list<std::uint32_t> words) {
  std::string s;
  for (const std::uint32_t w : words) s.append(reinterpret_cast<const char*>(&w), sizeof(w));
  return s;
}

// Writes a valid 3-sample joint file to `file` with `from` replaced by `to` in its data
// elements (see patchMat); returns how many were replaced.
int writePatchedJoint(const std::filesystem::path& file, matio_compression compression,
                      const std::string& from, const std::string& to) {
  writeJoint(file, {1.0, 2.0, 3.0}, {0.1, 0.2, 0.3}, {0.0, 0.0, 0.0}, compression);
  std::string bytes = readBytes(file);
  const int n = patchMat(bytes, from, to);
  writeText(file, bytes);
  return n;
}

// Cuts every element that holds `marker` `keep` bytes after the marker's end (inside a
// compressed element: its inflated stream ends there); returns how many were cut.
int cutMatAfter(std::string& bytes, const std::string& marker, std::size_t keep) {
  return editMat(bytes, [&](std::string& s) {
    const std::size_t at = s.find(marker);
    if (at == std::string::npos) return 0;
    s.resize(std::min(s.size(), at + marker.size() + keep));
    return 1;
  });
}

// The field-name-length sub-element of a struct as libmatio writes it (small element:
// miINT32, 4 bytes, 16 = the longest of t, scan, delta_pose rounded up to 8 + 8).
std::string fieldNameLengthElement(std::uint32_t length) {
  const std::uint32_t words[2] = {(4u << 16) | 5u, length};
  return {reinterpret_cast<const char*>(words), sizeof(words)};
}

Dataset load(const std::filesystem::path& p) {
  return ThorLoader().load(p.string(), {}, {}, {});
}

}  // namespace

class TestThorLoader : public QObject {
  Q_OBJECT
 private slots:
  void realJointFile() {
    PFSLAM_DATA_FILE(dir, "thor");
    const Dataset d = openDataset(dir.string());
    QCOMPARE(d.format, std::string("thor"));
    QCOMPARE(d.joints.size(), std::size_t(38318));  // head_angles (2, 38318)
    QVERIFY(d.scans.empty());
    QCOMPARE(d.metadata.at("missing_streams"), std::string("lidar"));
    for (const JointSample& j : d.joints) {
      QVERIFY(std::abs(j.angles.neckYaw) < std::numbers::pi);
      QVERIFY(std::abs(j.angles.headPitch) < std::numbers::pi / 2);
    }
    QVERIFY(d.joints.back().t > d.joints.front().t);
    QCOMPARE(d.robot.bodyHeight, 0.93);
  }
  void writtenLidarAndJoint() {
    TempDir tmp;
    writeLidar(tmp / "train_lidar4.mat", threeScans());
    writeJoint(tmp / "train_joint4.mat", {9.9, 10.04, 10.16, 10.3}, {0.1, 0.2, 0.3, 0.4},
               {-0.1, -0.2, -0.3, -0.4});
    const Dataset d = openDataset(tmp.path().string());
    QCOMPARE(d.name, std::string("thor-train_4"));
    QCOMPARE(d.scans.size(), std::size_t(3));
    QCOMPARE(d.joints.size(), std::size_t(4));
    const Scan& s = d.scans[1];
    QCOMPARE(s.t, 10.1);
    QCOMPARE(s.ranges.size(), ThorLoader::kBeams);
    QCOMPARE(s.ranges[100], 3.0F);  // 2.0 + 0.01·100
    QVERIFY(std::abs(s.angleMin + 0.75 * std::numbers::pi) < 1e-6);
    QVERIFY(std::abs(s.angleIncrement - std::numbers::pi / 720) < 1e-7);
    // Nearest joint samples: 10.0 → 9.9? no, 10.04 (0.04 < 0.1); 10.1 → 10.04 (0.06 <
    // 0.06 tie goes to the earlier), 10.2 → 10.16.
    QCOMPARE(d.scans[0].head->neckYaw, 0.2);
    QCOMPARE(d.scans[1].head->neckYaw, 0.2);
    QCOMPARE(d.scans[2].head->headPitch, -0.3);
    // Odometry integrates delta_pose: (0,0,0), (0.5,0,0.1), (0.75,-0.5,-0.2).
    QCOMPARE(d.odometry.size(), std::size_t(3));
    QCOMPARE(d.scans[2].odometry->x, 0.75);
    QCOMPARE(d.scans[2].odometry->y, -0.5);
    QVERIFY(std::abs(d.odometry[2].pose.theta + 0.2) < 1e-12);
    QCOMPARE(d.robot.lidarToBody.translation().z(), 0.48);
    QCOMPARE(int(d.robot.motionSource), int(MotionSource::Odometry));
    // The lidar file alone selects the same run.
    QCOMPARE(openDataset((tmp / "train_lidar4.mat").string()).scans.size(), std::size_t(3));
  }
  void nanAndNegativeRanges() {
    TempDir tmp;
    auto e = threeScans();
    e[0].scan[5] = std::numeric_limits<double>::quiet_NaN();
    writeLidar(tmp / "train_lidar1.mat", e);
    const Dataset d = load(tmp.path());
    QVERIFY(std::isnan(d.scans[0].ranges[5]) && !d.scans[0].valid(5));
    QCOMPARE(d.metadata.at("missing_streams"), std::string("joint"));
    e[2].scan[7] = -0.5;
    writeLidar(tmp / "train_lidar1.mat", e);
    PFSLAM_EXPECT_DATA_ERROR(load(tmp.path()), "train_lidar1.mat", "'lidar' element 3", "beam 7",
                             "negative");
  }
  void badStructure() {
    TempDir tmp;
    auto e = threeScans();
    e[1].scan.resize(1080);
    writeLidar(tmp / "train_lidar2.mat", e);
    PFSLAM_EXPECT_DATA_ERROR(load(tmp.path()), "'lidar' element 2", "'scan'", "1×1081", "1×1080");
    e = threeScans();
    e[2].t = 10.05;
    writeLidar(tmp / "train_lidar2.mat", e);
    PFSLAM_EXPECT_DATA_ERROR(load(tmp.path()), "'lidar'", "time stamp 2", "non-decreasing");
    e = threeScans();
    e[0].deltaPose = {1.0, 2.0};
    writeLidar(tmp / "train_lidar2.mat", e);
    PFSLAM_EXPECT_DATA_ERROR(load(tmp.path()), "element 1", "'delta_pose'", "1×3");
    std::filesystem::remove(tmp / "train_lidar2.mat");
    writeJoint(tmp / "train_joint2.mat", {1.0, 0.5}, {0, 0}, {0, 0});
    PFSLAM_EXPECT_DATA_ERROR(load(tmp.path()), "train_joint2.mat", "'ts'", "time stamp 1");
  }
  // fuzz_mat's crash input, rebuilt: an uncompressed joint file whose 'head_angles'
  // declares 1811939330 × 3 doubles. Before: libmatio allocated the 43.5 GB
  // (0xa20000030 bytes) it declares before reading (ASan: out of memory); after: a
  // DataError naming the variable, the dimensions and the file size, nothing allocated.
  void fuzzCrashHugeDimensions() {
    TempDir tmp;
    const auto file = tmp / "train_joint0.mat";
    writeJoint(file, {0.1, 0.2, 0.3}, {0.1, 0.1, 0.1}, {0, 0, 0}, MAT_COMPRESSION_NONE);
    std::string bytes = readBytes(file);
    QCOMPARE(patchMat(bytes, dimsElement(2, 3), dimsElement(1811939330u, 3)), 1);
    writeText(file, bytes);
    const std::string size = "file holds " + std::to_string(bytes.size()) + " bytes";
    PFSLAM_EXPECT_DATA_ERROR(load(file), "train_joint0.mat", "'head_angles'",
                             "declares dimensions 1811939330 x 3", size.c_str());
  }
  // fuzz_mat's timeout input, rebuilt: a compressed joint file whose first 117 bytes
  // (the header text and part of the subsystem offset) are gone, so no v5 header. Before,
  // libmatio's MAT v4 fallback in Mat_Open sized and filled 1.4 GB (34 s); after, a
  // DataError before libmatio opens it.
  void fuzzTimeoutHeaderlessFile() {
    TempDir tmp;
    const auto file = tmp / "train_joint0.mat";
    writeJoint(file, {0.1, 0.2, 0.3}, {0.1, 0.1, 0.1}, {0, 0, 0});
    QCOMPARE(load(file).joints.size(), std::size_t(3));
    writeText(file, readBytes(file).substr(117));
    PFSLAM_EXPECT_DATA_ERROR(load(file), "train_joint0.mat", "not a MATLAB v5/v7.3 .mat file");
  }
  // fuzz_mat's crash input, rebuilt: a compressed lidar struct whose inflated stream ends
  // inside the field names, so libmatio reports 3 fields and a null name table. Before,
  // the by-name lookup read address 0 (SEGV); after, the loader refuses the file with a
  // DataError naming it.
  void fuzzCrashNullFieldName() {
    TempDir tmp;
    const auto file = tmp / "train_lidar0.mat";
    writeLidar(file, threeScans());
    writeJoint(tmp / "train_joint0.mat", {10.0, 10.1, 10.2}, {0, 0, 0}, {0, 0, 0});
    QCOMPARE(load(file).scans.size(), std::size_t(3));
    std::string bytes = readBytes(file);
    QCOMPARE(cutMatAfter(bytes, fieldNameLengthElement(16), 24), 1);
    writeText(file, bytes);
    PFSLAM_EXPECT_DATA_ERROR(load(file), "train_lidar0.mat");
  }
  // fuzz_mat's out-of-memory input (a long run), rebuilt: a compressed lidar struct
  // whose dimensions declare 1 × 100000000 elements of 3 fields. Before: libmatio's
  // Mat_VarReadInfo allocated a pointer and a header per element × field before reading
  // them (the fuzzed 3.5 KB file: calloc of 5.3 GB); after: a DataError naming the
  // element and the count, before libmatio reads it.
  void fuzzHugeStructDeclaration() {
    TempDir tmp;
    std::vector<LidarElement> five = threeScans();
    five.push_back({10.3, rampScan(4.0), {0.0, 0.0, 0.0}});
    five.push_back({10.4, rampScan(5.0), {0.0, 0.0, 0.0}});
    const auto file = tmp / "train_lidar0.mat";
    writeLidar(file, five);
    writeJoint(tmp / "train_joint0.mat", {10.0, 10.2, 10.4}, {0, 0, 0}, {0, 0, 0});
    QCOMPARE(load(file).scans.size(), std::size_t(5));
    std::string bytes = readBytes(file);
    QCOMPARE(patchMat(bytes, dimsElement(1, 5), dimsElement(1, 100000000)), 1);
    writeText(file, bytes);
    PFSLAM_EXPECT_DATA_ERROR(load(file), "train_lidar0.mat", "data element at byte 128",
                             "declares a cell or struct array of 300000000 entries");
    // The fuzzed file's own lie: a dims sub-element declaring 0x4ef3fffd bytes, i.e.
    // 331153407 dimensions (libmatio: calloc of 5.3 GB for them).
    writeLidar(file, five);
    bytes = readBytes(file);
    const std::uint32_t hugeRank[4] = {5, 0x4ef3fffdu, 1, 5};
    QCOMPARE(patchMat(bytes, dimsElement(1, 5),
                      std::string(reinterpret_cast<const char*>(hugeRank), sizeof(hugeRank))),
             1);
    writeText(file, bytes);
    PFSLAM_EXPECT_DATA_ERROR(load(file), "train_lidar0.mat", "declares 331153407 dimensions");
    // The CI fuzz smoke's input (3.5 KB): a dims tag 0x50000005 0x50000008 — small format
    // to a reader of the tag's first word (type 5, 20480 bytes), but libmatio sizes its
    // dims buffer from the second word in a compressed element: calloc(0x50000008, 4),
    // 5.3 GB. Before: no error here (ASan: out of memory); after: refused first.
    writeLidar(file, five);
    bytes = readBytes(file);
    const std::uint32_t smallFormatLie[4] = {0x50000005u, 0x50000008u, 1, 5};
    QCOMPARE(patchMat(bytes, dimsElement(1, 5),
                      std::string(reinterpret_cast<const char*>(smallFormatLie),
                                  sizeof(smallFormatLie))),
             1);
    writeText(file, bytes);
    PFSLAM_EXPECT_DATA_ERROR(load(file), "train_lidar0.mat", "declares 335544322 dimensions");
  }
  // The CI fuzz smoke's second input (3.5 KB), rebuilt: a joint file whose 'head_angles'
  // name sub-element declares 0xc4110802 bytes. Before: Mat_VarReadInfo mallocs the 3.3 GB
  // for the name (ASan: out of memory); after: refused first, uncompressed or compressed.
  void fuzzHugeName() {
    TempDir tmp;
    const auto file = tmp / "train_joint0.mat";
    const std::string name = "head_angles";  // miINT8, 11 bytes
    for (const matio_compression c : {MAT_COMPRESSION_NONE, MAT_COMPRESSION_ZLIB}) {
      QCOMPARE(
          writePatchedJoint(file, c, wordBytes({1, 11}) + name, wordBytes({1, 0xc4110802u}) + name),
          1);
      PFSLAM_EXPECT_DATA_ERROR(load(file), "train_joint0.mat", "data element at byte",
                               "declares a sub-element (name, dimensions or field names) of "
                               "3289450498 bytes");
    }
  }
  // The CI fuzz smoke's fourth input (185 bytes), rebuilt: an uncompressed head_angles
  // whose dims tag declares 3 bytes. libmatio reads 3 / 4 = 0 dimensions and then the
  // name tag from the dims' data, here (miINT8, 0x9c000003 bytes). Before: a walk that
  // skipped the 3 bytes padded to 8 read the real name and let libmatio malloc 2.6 GB;
  // after: the walk follows libmatio and refuses the name.
  void fuzzDimsByteCountNotAWordMultiple() {
    TempDir tmp;
    const auto file = tmp / "train_joint0.mat";
    QCOMPARE(writePatchedJoint(file, MAT_COMPRESSION_NONE, dimsElement(2, 3),
                               wordBytes({5, 3, 1, 0x9c000003u})),
             1);
    PFSLAM_EXPECT_DATA_ERROR(load(file), "train_joint0.mat", "data element at byte 128",
                             "declares a sub-element (name, dimensions or field names) of "
                             "2617245699 bytes");
  }
  // The CI fuzz smoke's fifth input (336 bytes), rebuilt: an uncompressed head_angles
  // whose class byte says function handle (16) and whose dims say 1 x 4294964995.
  // Before: libmatio read it as one, allocating a pointer per element (34 GB); after:
  // refused like a cell array of that many entries.
  void fuzzFunctionHandleClass() {
    TempDir tmp;
    const auto file = tmp / "train_joint0.mat";
    QVERIFY(writePatchedJoint(
                file, MAT_COMPRESSION_NONE, wordBytes({6, 8, MAT_C_DOUBLE, 0}) + dimsElement(2, 3),
                wordBytes({6, 8, MAT_C_FUNCTION, 0}) + dimsElement(1, 4294964995u)) >= 1);
    PFSLAM_EXPECT_DATA_ERROR(load(file), "train_joint0.mat", "data element at byte 128",
                             "declares a cell or struct array of 4294964995 entries");
  }
  // fuzz_mat's long run (549334 execs): a variable whose declared 79 TB libmatio could
  // not allocate, so it came back with no data. Before: matrixOf resized its vector to
  // the declared size first (std::bad_alloc, ASan: allocation-size-too-big); after: a
  // DataError before allocating. Here with a variable made so directly.
  void matrixOfChecksTheDeclaredSizeFirst() {
    std::size_t dims[2] = {600000, 131072};
    matvar_t* v =
        Mat_VarCreate("x", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, nullptr, MAT_F_DONT_COPY_DATA);
    QVERIFY(v != nullptr);
    PFSLAM_EXPECT_DATA_ERROR(matrixOf(v, "'x'"), "'x'", "no data");
    Mat_VarFree(v);
  }
  // The CI fuzz smoke's third input (3.5 KB), rebuilt: the lidar struct's 'scan' fields
  // declare 1 × 1869635373 doubles in their few KB. Before: Mat_VarReadInfo, which reads
  // struct fields whole, malloced 15 GB for one (ASan: out of memory); after: the nested
  // field is refused with its count and the bytes that hold it.
  void fuzzHugeNestedField() {
    TempDir tmp;
    const auto file = tmp / "train_lidar0.mat";
    writeLidar(file, threeScans());
    writeJoint(tmp / "train_joint0.mat", {10.0, 10.2}, {0, 0}, {0, 0});
    QCOMPARE(load(file).scans.size(), std::size_t(3));
    std::string bytes = readBytes(file);
    QCOMPARE(patchMat(bytes, dimsElement(1, ThorLoader::kBeams), dimsElement(1, 1869635373)), 3);
    writeText(file, bytes);
    PFSLAM_EXPECT_DATA_ERROR(load(file), "train_lidar0.mat", "data element at byte 128",
                             "declares a struct field or cell of 1869635373 elements in");
  }
  // The same lie written from scratch, uncompressed and zlib-compressed: a valid joint file
  // whose head_angles header is patched to declare far more than the file holds (or may
  // unpack to: 64 MiB at least, io/unpack_limit.h). The unpatched file loads.
  void declaredDimensionsBeyondTheFile() {
    TempDir tmp;
    for (const matio_compression c : {MAT_COMPRESSION_NONE, MAT_COMPRESSION_ZLIB}) {
      const auto file = tmp / "train_joint1.mat";
      writeJoint(file, {1.0, 2.0, 3.0}, {0.1, 0.2, 0.3}, {0.0, 0.0, 0.0}, c);
      QCOMPARE(load(file).joints.size(), std::size_t(3));
      std::string bytes = readBytes(file);
      QCOMPARE(patchMat(bytes, dimsElement(2, 3), dimsElement(2, 100000000)), 1);
      writeText(file, bytes);
      if (c == MAT_COMPRESSION_NONE) {
        PFSLAM_EXPECT_DATA_ERROR(load(file), "'head_angles'", "declares dimensions 2 x 100000000",
                                 "at least 200000000 bytes", "but the file holds");
      } else {
        PFSLAM_EXPECT_DATA_ERROR(load(file), "'head_angles'", "declares dimensions 2 x 100000000",
                                 "unpacks to more than", "--max-unpack-ratio");
      }
    }
  }
  void truncatedAndMissing() {
    TempDir tmp;
    writeLidar(tmp / "train_lidar3.mat", threeScans());
    const std::string bytes = readBytes(tmp / "train_lidar3.mat");
    for (std::size_t cut :
         {std::size_t(0), std::size_t(100), std::size_t(200), bytes.size() / 2, bytes.size() - 8}) {
      writeText(tmp / "train_lidar3.mat", bytes.substr(0, cut));
      PFSLAM_EXPECT_DATA_ERROR(load(tmp.path()), "train_lidar3.mat");
    }
    TempDir empty;
    PFSLAM_EXPECT_DATA_ERROR(load(empty.path()), "no train_lidarN.mat");
    PFSLAM_EXPECT_DATA_ERROR(load(empty / "train_lidar0.mat"), "train_lidar0.mat");
  }
};

QTEST_GUILESS_MAIN(TestThorLoader)
#include "test_thor_loader.moc"
