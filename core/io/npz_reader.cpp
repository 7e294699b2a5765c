#include "io/npz_reader.h"

#include <zip.h>

#include "common/error.h"
#include "io/quoted_path.h"

namespace pfslam {

struct NpzReader::Archive {
  zip_t* zip = nullptr;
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
  const zip_int64_t index = zip_name_locate(archive_->zip, (name + ".npy").c_str(), 0);
  if (index < 0) throw DataError(where + ": not in the archive (expected " + name + ".npy)");
  zip_stat_t st;
  zip_stat_init(&st);
  if (zip_stat_index(archive_->zip, static_cast<zip_uint64_t>(index), 0, &st) != 0 ||
      (st.valid & ZIP_STAT_SIZE) == 0) {
    throw DataError(where + ": cannot read the zip entry");
  }
  if (st.size > (zip_uint64_t{1} << 40)) throw DataError(where + ": entry too large");
  zip_file_t* f = zip_fopen_index(archive_->zip, static_cast<zip_uint64_t>(index), 0);
  if (f == nullptr) {
    throw DataError(where + ": cannot open the zip entry: " + zip_strerror(archive_->zip));
  }
  std::string bytes(static_cast<std::size_t>(st.size), '\0');
  const zip_int64_t got = zip_fread(f, bytes.data(), st.size);
  std::string why;
  if (got < 0) why = zip_file_strerror(f);
  // Reading one more byte hits end of entry and makes libzip verify the CRC.
  char extra = 0;
  const zip_int64_t more = got >= 0 ? zip_fread(f, &extra, 1) : 0;
  if (more < 0 && why.empty()) why = zip_file_strerror(f);
  zip_fclose(f);
  if (got < 0 || more < 0) throw DataError(where + ": corrupt zip data: " + why);
  if (static_cast<zip_uint64_t>(got) != st.size || more != 0) {
    throw DataError(where + ": truncated zip entry: expected " + std::to_string(st.size) +
                    " bytes, read " + std::to_string(got));
  }
  return NpyArray(std::move(bytes), where);
}

}  // namespace pfslam
