#include "export/map_writer.h"

#include <cmath>
#include <fstream>
#include <limits>

#include "common/atomic_file.h"
#include "common/error.h"

namespace pfslam {

unsigned char mapPixel(float logOdds) {
  const double p = 1.0 / (1.0 + std::exp(-static_cast<double>(logOdds)));
  return static_cast<unsigned char>(std::lround(255.0 * (1.0 - p)));
}

void writeMap(const std::filesystem::path& pgm, const std::filesystem::path& yaml,
              const GridImage& g) {
  writeFileAtomically(pgm, [&](std::ostream& out) {
    out << "P5\n" << g.width << ' ' << g.height << "\n255\n";
    std::vector<char> row(static_cast<std::size_t>(g.width));
    for (int r = g.height - 1; r >= 0; --r) {
      for (int c = 0; c < g.width; ++c) row[c] = static_cast<char>(mapPixel(g.at(c, r)));
      out.write(row.data(), static_cast<std::streamsize>(row.size()));
    }
  });
  writeFileAtomically(yaml, [&](std::ostream& out) {
    out.precision(15);  // 15 significant digits: exact for decimal inputs such as 0.05
    out << "image: " << pgm.filename().string() << "\n"
        << "resolution: " << g.resolution << "\n"
        << "origin: [" << g.originX << ", " << g.originY << ", 0.0]\n"
        << "negate: 0\n"
        << "occupied_thresh: " << g.occupiedThreshold << "\n"
        << "free_thresh: " << g.freeThreshold << "\n";
  });
}

PgmImage readPgm(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw DataError(file.string() + ": cannot open the PGM");
  std::string magic;
  PgmImage image;
  int maxValue = 0;
  in >> magic >> image.width >> image.height >> maxValue;
  if (!in || magic != "P5" || image.width <= 0 || image.height <= 0 || maxValue != 255) {
    throw DataError(file.string() + ": expected an 8-bit binary PGM (P5, maxval 255)");
  }
  in.get();
  image.pixels.resize(static_cast<std::size_t>(image.width) * image.height);
  in.read(reinterpret_cast<char*>(image.pixels.data()),
          static_cast<std::streamsize>(image.pixels.size()));
  if (in.gcount() != static_cast<std::streamsize>(image.pixels.size())) {
    throw DataError(file.string() + ": truncated PGM pixel data");
  }
  return image;
}

}  // namespace pfslam
