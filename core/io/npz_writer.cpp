#include "io/npz_writer.h"

#include <bit>
#include <cstring>
#include <functional>
#include <numeric>

#include <zip.h>

#include "common/atomic_file.h"
#include "common/error.h"
#include "io/quoted_path.h"

namespace pfslam {

static_assert(std::endian::native == std::endian::little,
              "NpzWriter writes host byte order and labels it little-endian");

std::string npyHeader(const std::string& descr, bool fortranOrder,
                      const std::vector<std::size_t>& shape) {
  std::string dict = "{'descr': '";
  dict += descr;
  dict += "', 'fortran_order': ";
  dict += fortranOrder ? "True" : "False";
  dict += ", 'shape': (";
  for (std::size_t k = 0; k < shape.size(); ++k) {
    dict += std::to_string(shape[k]);
    if (k + 1 < shape.size() || shape.size() == 1) dict += ",";
    if (k + 1 < shape.size()) dict += " ";
  }
  dict += "), }";
  // magic (6) + version (2) + length (2) + dict + padding + '\n' ≡ 0 (mod 64).
  const std::size_t unpadded = 10 + dict.size() + 1;
  dict.append((64 - unpadded % 64) % 64, ' ');
  dict += '\n';
  std::string out("\x93NUMPY\x01\x00", 8);
  const auto len = static_cast<std::uint16_t>(dict.size());
  out += static_cast<char>(len & 0xff);
  out += static_cast<char>(len >> 8);
  return out + dict;
}

template <typename T>
void NpzWriter::add(const std::string& name, const char* descr, const std::vector<T>& values,
                    const std::vector<std::size_t>& shape, bool fortranOrder) {
  const std::size_t count =
      std::accumulate(shape.begin(), shape.end(), std::size_t{1}, std::multiplies<>());
  if (count != values.size()) {
    throw Error("npz array '" + name + "': " + std::to_string(values.size()) +
                " values for a shape of " + std::to_string(count) + " elements");
  }
  std::string bytes = npyHeader(descr, fortranOrder, shape);
  const std::size_t offset = bytes.size();
  bytes.resize(offset + values.size() * sizeof(T));
  if (!values.empty()) std::memcpy(bytes.data() + offset, values.data(), values.size() * sizeof(T));
  members_.push_back({name, std::move(bytes)});
}

void NpzWriter::addFloat64(const std::string& name, const std::vector<double>& values,
                           const std::vector<std::size_t>& shape, bool fortranOrder) {
  add(name, "<f8", values, shape, fortranOrder);
}

void NpzWriter::addFloat32(const std::string& name, const std::vector<float>& values,
                           const std::vector<std::size_t>& shape, bool fortranOrder) {
  add(name, "<f4", values, shape, fortranOrder);
}

void NpzWriter::addInt16(const std::string& name, const std::vector<std::int16_t>& values,
                         const std::vector<std::size_t>& shape, bool fortranOrder) {
  add(name, "<i2", values, shape, fortranOrder);
}

void NpzWriter::addScalar(const std::string& name, double value) {
  add(name, "<f8", std::vector<double>{value}, {}, false);
}

void NpzWriter::write(const std::filesystem::path& file) const {
  std::error_code ec;
  if (!file.parent_path().empty()) std::filesystem::create_directories(file.parent_path(), ec);
  const std::filesystem::path tmp = temporarySibling(file);
  int err = 0;
  zip_t* za = zip_open(tmp.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &err);
  if (za == nullptr) throw Error("cannot create the npz archive " + quotedPath(file));
  const auto fail = [&](const std::string& what) {
    zip_discard(za);
    std::filesystem::remove(tmp, ec);
    throw Error("cannot write " + quotedPath(file) + ": " + what);
  };
  for (const Member& m : members_) {
    // The buffers stay alive (owned by this writer) until zip_close() has written them.
    zip_source_t* src = zip_source_buffer(za, m.bytes.data(), m.bytes.size(), 0);
    if (src == nullptr) fail("array '" + m.name + "': " + zip_strerror(za));
    const zip_int64_t index = zip_file_add(za, (m.name + ".npy").c_str(), src, ZIP_FL_ENC_UTF_8);
    if (index < 0) {
      zip_source_free(src);
      fail("array '" + m.name + "': " + zip_strerror(za));
    }
    // A fixed modification time (2000-01-01) makes the archive a function of its content.
    if (zip_file_set_mtime(za, static_cast<zip_uint64_t>(index), 946684800, 0) != 0 ||
        zip_set_file_compression(za, static_cast<zip_uint64_t>(index), ZIP_CM_DEFLATE, 1) != 0) {
      fail("array '" + m.name + "': " + zip_strerror(za));
    }
  }
  if (zip_close(za) != 0) fail(zip_strerror(za));
  commitTemporary(tmp, file);
}

}  // namespace pfslam
