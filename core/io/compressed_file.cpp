#include "io/compressed_file.h"

#include <bzlib.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <memory>
#include <vector>

#include "common/error.h"
#include "io/unpack_limit.h"

namespace pfslam {
namespace {

constexpr std::size_t kChunk = 1 << 20;      // the largest output step and input read, bytes
constexpr std::size_t kFirstStep = 1 << 16;  // the first output step, bytes

// How far the output grows before the next inflate call: geometric from 64 KiB to 1 MiB
// and never past maxBytes, so a peek at 4 KiB or a small file does not allocate and zero
// megabytes (with 1 MiB steps every read did: fuzz_compressed ran 41 inputs/s under ASan).
std::size_t outputStep(std::size_t have, std::size_t maxBytes) {
  const std::size_t step = std::min(kChunk, std::max(kFirstStep, have));
  return std::min(step, maxBytes - std::min(maxBytes, have));
}

// Throws once a stream has unpacked beyond `cap` (UnpackLimit), at most one chunk late.
void checkCap(std::size_t unpacked, std::size_t cap, std::size_t packed,
              const std::filesystem::path& path) {
  if (unpacked > cap) {
    throw DataError("'" + path.string() + "' " + unpackLimit().describe(packed));
  }
}

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

FilePtr openFile(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw DataError("cannot open '" + path.string() + "': no such file");
  }
  FilePtr f(std::fopen(path.c_str(), "rb"));
  if (!f) throw DataError("cannot open '" + path.string() + "' for reading");
  return f;
}

// An uncompressed file: one read of its size (`packed`, bytes), then on in 64 KiB pieces
// while there is more (it grew, or its size was unknown). A buffer sized to the file, not
// a zeroed 1 MiB chunk: that zeroing was most of fuzz_carmen_file's time (163 inputs/s
// under ASan).
std::string readPlain(std::FILE* f, std::size_t maxBytes, std::size_t packed) {
  std::string out(std::min(packed, maxBytes), '\0');
  out.resize(std::fread(out.data(), 1, out.size(), f));
  std::array<char, kFirstStep> buf;  // not zeroed
  std::size_t n = 0;
  while (out.size() < maxBytes && (n = std::fread(buf.data(), 1, buf.size(), f)) > 0) {
    out.append(buf.data(), n);
  }
  if (out.size() > maxBytes) out.resize(maxBytes);
  return out;
}

// zlib inflate with gzip header detection (windowBits 15 + 32); concatenated members ok.
std::string readGzip(std::FILE* f, const std::filesystem::path& path, std::size_t maxBytes,
                     std::size_t cap, std::size_t packed) {
  z_stream zs{};
  if (inflateInit2(&zs, 15 + 32) != Z_OK) throw DataError("zlib init failed for " + path.string());
  std::vector<unsigned char> in(packed < kChunk ? packed + 1 : kChunk);  // the whole file, if small
  std::string out;
  int rc = Z_OK;
  std::size_t n = 0;
  while (out.size() < maxBytes && (n = std::fread(in.data(), 1, in.size(), f)) > 0) {
    zs.next_in = in.data();
    zs.avail_in = static_cast<uInt>(n);
    while (zs.avail_in > 0 && out.size() < maxBytes) {
      if (rc == Z_STREAM_END) inflateReset(&zs);  // next gzip member
      const std::size_t old = out.size();
      const std::size_t step = outputStep(old, maxBytes);
      out.resize(old + step);
      zs.next_out = reinterpret_cast<Bytef*>(out.data() + old);
      zs.avail_out = static_cast<uInt>(step);
      rc = inflate(&zs, Z_NO_FLUSH);
      out.resize(old + step - zs.avail_out);
      if (out.size() > cap) inflateEnd(&zs);
      checkCap(out.size(), cap, packed, path);
      if (rc != Z_OK && rc != Z_STREAM_END && rc != Z_BUF_ERROR) {
        inflateEnd(&zs);
        throw DataError("corrupt gzip data in '" + path.string() + "' at decompressed byte " +
                        std::to_string(out.size()));
      }
    }
  }
  inflateEnd(&zs);
  if (out.size() < maxBytes && rc != Z_STREAM_END) {
    throw DataError("truncated gzip stream in '" + path.string() + "' after " +
                    std::to_string(out.size()) + " decompressed bytes");
  }
  if (out.size() > maxBytes) out.resize(maxBytes);
  return out;
}

void restartBzip2(bz_stream& bs, const std::filesystem::path& path) {
  char* rest = bs.next_in;
  const unsigned restLen = bs.avail_in;
  BZ2_bzDecompressEnd(&bs);
  bs = bz_stream{};
  if (BZ2_bzDecompressInit(&bs, 0, 0) != BZ_OK) {
    throw DataError("bzip2 init failed for " + path.string());
  }
  bs.next_in = rest;
  bs.avail_in = restLen;
}

std::string readBzip2(std::FILE* f, const std::filesystem::path& path, std::size_t maxBytes,
                      std::size_t cap, std::size_t packed) {
  bz_stream bs{};
  if (BZ2_bzDecompressInit(&bs, 0, 0) != BZ_OK) {
    throw DataError("bzip2 init failed for " + path.string());
  }
  std::vector<char> in(packed < kChunk ? packed + 1 : kChunk);  // the whole file, if small
  std::string out;
  int rc = BZ_OK;
  std::size_t n = 0;
  while (out.size() < maxBytes && (n = std::fread(in.data(), 1, in.size(), f)) > 0) {
    bs.next_in = in.data();
    bs.avail_in = static_cast<unsigned>(n);
    while (bs.avail_in > 0 && out.size() < maxBytes) {
      if (rc == BZ_STREAM_END) restartBzip2(bs, path);  // concatenated streams (pbzip2)
      const std::size_t old = out.size();
      const std::size_t step = outputStep(old, maxBytes);
      out.resize(old + step);
      bs.next_out = out.data() + old;
      bs.avail_out = static_cast<unsigned>(step);
      rc = BZ2_bzDecompress(&bs);
      out.resize(old + step - bs.avail_out);
      if (out.size() > cap) BZ2_bzDecompressEnd(&bs);
      checkCap(out.size(), cap, packed, path);
      if (rc != BZ_OK && rc != BZ_STREAM_END) {
        BZ2_bzDecompressEnd(&bs);
        throw DataError("corrupt bzip2 data in '" + path.string() + "' at decompressed byte " +
                        std::to_string(out.size()));
      }
    }
  }
  BZ2_bzDecompressEnd(&bs);
  if (out.size() < maxBytes && rc != BZ_STREAM_END) {
    throw DataError("truncated bzip2 stream in '" + path.string() + "' after " +
                    std::to_string(out.size()) + " decompressed bytes");
  }
  if (out.size() > maxBytes) out.resize(maxBytes);
  return out;
}

Compression sniff(std::FILE* f) {
  unsigned char magic[3] = {0, 0, 0};
  const std::size_t n = std::fread(magic, 1, 3, f);
  std::rewind(f);
  if (n >= 2 && magic[0] == 0x1f && magic[1] == 0x8b) return Compression::Gzip;
  if (n == 3 && magic[0] == 'B' && magic[1] == 'Z' && magic[2] == 'h') return Compression::Bzip2;
  return Compression::None;
}

std::string readUpTo(const std::filesystem::path& path, std::size_t maxBytes) {
  FilePtr f = openFile(path);
  std::error_code ec;
  const auto packed = static_cast<std::size_t>(std::filesystem::file_size(path, ec));
  const std::size_t cap = unpackLimit().capFor(ec ? 0 : packed);
  switch (sniff(f.get())) {
    case Compression::Gzip:
      return readGzip(f.get(), path, maxBytes, cap, packed);
    case Compression::Bzip2:
      return readBzip2(f.get(), path, maxBytes, cap, packed);
    case Compression::None:
      break;
  }
  return readPlain(f.get(), maxBytes, ec ? 0 : packed);
}

}  // namespace

Compression detectCompression(const std::filesystem::path& path) {
  FilePtr f(std::fopen(path.c_str(), "rb"));
  return f ? sniff(f.get()) : Compression::None;
}

std::string readDecompressed(const std::filesystem::path& path) {
  return readUpTo(path, std::string::npos);
}

std::string peekDecompressed(const std::filesystem::path& path, std::size_t maxBytes) {
  try {
    return readUpTo(path, maxBytes);
  } catch (const std::exception&) {
    return {};
  }
}

}  // namespace pfslam
