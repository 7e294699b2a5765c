#pragma once
// Thin RAII layer over libmatio for MATLAB v5/v7.3 files: numeric variables and struct
// fields as double matrices, with messages that name the file and the variable.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

struct _mat_t;
struct matvar_t;

namespace pfslam {

// A numeric MATLAB array converted to double, column-major as stored; rows × cols
// (higher ranks are rejected).
struct MatMatrix {
  std::size_t rows = 0, cols = 0;
  std::vector<double> values;  // element (i, j) at i + j·rows
  double at(std::size_t i, std::size_t j) const { return values[i + j * rows]; }
  std::size_t size() const { return values.size(); }
};

// Converts a numeric (double/single/integer) variable; throws DataError naming `where`.
MatMatrix matrixOf(const matvar_t* var, const std::string& where);

class MatFile {
 public:
  // Throws DataError naming the file when it is missing or not a MAT file.
  explicit MatFile(const std::filesystem::path& path);
  ~MatFile();
  MatFile(const MatFile&) = delete;
  MatFile& operator=(const MatFile&) = delete;

  // Reads variable `name` fully; throws DataError naming file and variable when it is
  // absent or unreadable (truncated/corrupt), or when its declared dimensions need more
  // bytes than the file holds (or, compressed, may unpack to) — checked before libmatio
  // allocates them.
  std::shared_ptr<matvar_t> read(const std::string& name) const;
  bool contains(const std::string& name) const;
  // "'<file>' variable '<name>'" for messages.
  std::string where(const std::string& name) const;
  const std::filesystem::path& path() const { return path_; }

 private:
  void checkDeclaredSize(const std::string& name) const;

  std::filesystem::path path_;
  _mat_t* mat_ = nullptr;
  std::size_t fileBytes_ = 0;
};

}  // namespace pfslam
