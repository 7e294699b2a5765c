#include "io/npz_reader.h"

#include <zip.h>

#include <algorithm>
#include <cstdlib>

#ifdef PFSLAM_HAVE_LIBDEFLATE
#include <libdeflate.h>
#endif
#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "common/error.h"
#include "io/quoted_path.h"
#include "io/unpack_limit.h"

namespace pfslam {
namespace {

// An uninitialised buffer for one decompressed member. Large ones are aligned to 2 MiB
// and marked for transparent huge pages: the kernel then maps them in 2 MiB faults
// instead of 4 KiB ones (512 times fewer page faults, which otherwise cost as much as
// copying the data).
std::shared_ptr<char[]> allocateMember(std::size_t bytes, const std::string& where) {
  constexpr std::size_t kHuge = std::size_t{2} << 20;
  const std::size_t n = std::max<std::size_t>(bytes, 1);
  void* p = nullptr;
  if (n >= 2 * kHuge) {
    p = std::aligned_alloc(kHuge, (n + kHuge - 1) / kHuge * kHuge);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (p != nullptr) madvise(p, (n + kHuge - 1) / kHuge * kHuge, MADV_HUGEPAGE);
#endif
  } else {
    p = std::malloc(n);
  }
  if (p == nullptr) {
    throw DataError(where + ": cannot allocate " + std::to_string(bytes) + " bytes");
  }
  return std::shared_ptr<char[]>(static_cast<char*>(p), [](char* q) { std::free(q); });
}

// Reads up to n bytes of an open zip entry; returns the count (< n only at its end).
std::size_t readEntry(zip_file_t* f, char* dst, std::size_t n, const std::string& where) {
  std::size_t got = 0;
  while (got < n) {
    const zip_int64_t r = zip_fread(f, dst + got, n - got);
    if (r < 0) throw DataError(where + ": corrupt zip data: " + zip_file_strerror(f));
    if (r == 0) break;
    got += static_cast<std::size_t>(r);
  }
  return got;
}

struct ZipFile {
  zip_file_t* f;
  ~ZipFile() { zip_fclose(f); }
};

zip_file_t* openEntry(zip_t* zip, zip_uint64_t index, zip_flags_t flags, const std::string& where) {
  zip_file_t* f = zip_fopen_index(zip, index, flags);
  if (f == nullptr) {
    throw DataError(where + ": cannot open the zip entry: " + zip_strerror(zip));
  }
  return f;
}

// Through libzip: stored members are copied, others decompressed by libzip (zlib,
// bzip2…); libzip verifies the CRC when the end of the entry is reached.
void readWithLibzip(zip_t* zip, zip_uint64_t index, const zip_stat_t& st, char* out,
                    const std::string& where) {
  const ZipFile file{openEntry(zip, index, 0, where)};
  const std::size_t got = readEntry(file.f, out, static_cast<std::size_t>(st.size), where);
  if (got != st.size) {
    throw DataError(where + ": truncated zip entry: expected " + std::to_string(st.size) +
                    " bytes, read " + std::to_string(got));
  }
  // Reading one more byte hits the end of the entry and makes libzip verify the CRC.
  char extra = 0;
  if (readEntry(file.f, &extra, 1, where) != 0) {
    throw DataError(where + ": corrupt zip data: more data than the declared " +
                    std::to_string(st.size) + " bytes");
  }
}

#ifdef PFSLAM_HAVE_LIBDEFLATE
// The member's bytes as stored in the archive, exactly n of them (ZIP_FL_COMPRESSED: for
// a compressed member libzip adds no decompression or CRC layer).
void readRaw(zip_t* zip, zip_uint64_t index, char* out, std::size_t n, const std::string& where) {
  const ZipFile file{openEntry(zip, index, ZIP_FL_COMPRESSED, where)};
  const std::size_t got = readEntry(file.f, out, n, where);
  if (got != n) {
    throw DataError(where + ": truncated zip entry: expected " + std::to_string(n) +
                    " stored bytes, read " + std::to_string(got));
  }
}

// Deflated members: the compressed bytes decompressed by libdeflate in one call
// straight into `out` (about twice zlib's inflate speed), then CRC-checked.
void readDeflated(zip_t* zip, zip_uint64_t index, const zip_stat_t& st, char* out,
                  const std::string& where) {
  const auto compressedSize = static_cast<std::size_t>(st.comp_size);
  const std::shared_ptr<char[]> compressed = allocateMember(compressedSize, where);
  readRaw(zip, index, compressed.get(), compressedSize, where);
  struct Decompressor {
    libdeflate_decompressor* d = libdeflate_alloc_decompressor();
    ~Decompressor() { libdeflate_free_decompressor(d); }
  } dec;
  if (dec.d == nullptr) throw DataError(where + ": cannot allocate a deflate decompressor");
  const auto size = static_cast<std::size_t>(st.size);
  std::size_t actual = 0;
  const libdeflate_result r =
      libdeflate_deflate_decompress(dec.d, compressed.get(), compressedSize, out, size, &actual);
  if (r == LIBDEFLATE_INSUFFICIENT_SPACE) {
    throw DataError(where + ": corrupt zip data: more data than the declared " +
                    std::to_string(size) + " bytes");
  }
  if (r != LIBDEFLATE_SUCCESS) throw DataError(where + ": corrupt zip data: bad deflate stream");
  if (actual != size) {
    throw DataError(where + ": truncated zip entry: expected " + std::to_string(size) +
                    " bytes, read " + std::to_string(actual));
  }
  // libdeflate_crc32 (carry-less multiply) runs at about 4 times zlib's crc32.
  if (libdeflate_crc32(0, out, size) != st.crc) {
    throw DataError(where + ": corrupt zip data: CRC error");
  }
}
#endif

}  // namespace

struct NpzReader::Archive {
  zip_t* zip = nullptr;
  std::size_t bytes = 0;  // of the archive file (the input UnpackLimit is relative to)
  ~Archive() {
    if (zip != nullptr) zip_discard(zip);
  }
};

NpzReader::NpzReader(const std::filesystem::path& path)
    : path_(path), archive_(std::make_unique<Archive>()) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw DataError("cannot open '" + path.string() + "': no such file");
  }
  const auto fileBytes = std::filesystem::file_size(path, ec);
  archive_->bytes = ec ? 0 : static_cast<std::size_t>(fileBytes);
  int err = 0;
  archive_->zip = zip_open(path.c_str(), ZIP_RDONLY | ZIP_CHECKCONS, &err);
  if (archive_->zip == nullptr) {
    zip_error_t ze;
    zip_error_init_with_code(&ze, err);
    const std::string why = zip_error_strerror(&ze);
    zip_error_fini(&ze);
    throw DataError("'" + path.string() + "' is not a readable npz (zip) archive: " + why);
  }
}

NpzReader::~NpzReader() = default;

std::vector<std::string> NpzReader::names() const {
  std::vector<std::string> out;
  const zip_int64_t n = zip_get_num_entries(archive_->zip, 0);
  for (zip_int64_t i = 0; i < n; ++i) {
    const char* name = zip_get_name(archive_->zip, static_cast<zip_uint64_t>(i), 0);
    if (name == nullptr) continue;
    std::string s(name);
    if (s.ends_with(".npy")) s.resize(s.size() - 4);
    out.push_back(s);
  }
  return out;
}

bool NpzReader::contains(const std::string& name) const {
  return zip_name_locate(archive_->zip, (name + ".npy").c_str(), 0) >= 0;
}

NpyArray NpzReader::read(const std::string& name) const {
  const std::string where = quotedPath(path_) + " array '" + name + "'";
  const zip_int64_t found = zip_name_locate(archive_->zip, (name + ".npy").c_str(), 0);
  if (found < 0) throw DataError(where + ": not in the archive (expected " + name + ".npy)");
  const auto index = static_cast<zip_uint64_t>(found);
  zip_stat_t st;
  zip_stat_init(&st);
  if (zip_stat_index(archive_->zip, index, 0, &st) != 0 || (st.valid & ZIP_STAT_SIZE) == 0) {
    throw DataError(where + ": cannot read the zip entry");
  }
  if (st.size > (zip_uint64_t{1} << 40)) throw DataError(where + ": entry too large");
  const bool known = (st.valid & ZIP_STAT_COMP_SIZE) != 0 && (st.valid & ZIP_STAT_CRC) != 0 &&
                     (st.valid & ZIP_STAT_COMP_METHOD) != 0;
  // Deflate expands at most 1032:1; a larger declared size is a corrupt directory entry,
  // refused before anything is allocated for it.
  if (known && st.comp_method == ZIP_CM_DEFLATE && st.size > st.comp_size * 1032 + 1024) {
    throw DataError(where + ": corrupt zip data: declared size " + std::to_string(st.size) +
                    " bytes from " + std::to_string(st.comp_size) + " compressed bytes");
  }

  // A member may not unpack beyond the UnpackLimit of the whole archive's size.
  if (st.size > unpackLimit().capFor(archive_->bytes)) {
    throw DataError(where + ": declared size " + std::to_string(st.size) + " bytes; the archive " +
                    unpackLimit().describe(archive_->bytes));
  }

  // The whole member (.npy header and data), decompressed straight into the buffer the
  // array keeps.
  const auto size = static_cast<std::size_t>(st.size);
  const std::shared_ptr<char[]> member = allocateMember(size, where);
#ifdef PFSLAM_HAVE_LIBDEFLATE
  const bool plain = known && ((st.valid & ZIP_STAT_ENCRYPTION_METHOD) == 0 ||
                               st.encryption_method == ZIP_EM_NONE);
  // Stored members go through libzip, which checks their CRC whatever the flags.
  if (plain && st.comp_method == ZIP_CM_DEFLATE) {
    readDeflated(archive_->zip, index, st, member.get(), where);
  } else {
    readWithLibzip(archive_->zip, index, st, member.get(), where);
  }
#else
  readWithLibzip(archive_->zip, index, st, member.get(), where);
#endif

  NpyHeader header;
  try {
    header = parseNpyHeader(std::string_view(member.get(), size));
  } catch (const DataError& e) {
    throw DataError(where + ": " + e.what());
  }
  requireNpyData(header, size - header.dataOffset, where);
  std::shared_ptr<const char[]> data(member, member.get() + header.dataOffset);
  return NpyArray(std::move(header), std::move(data), where);
}

}  // namespace pfslam
