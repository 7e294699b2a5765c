#include "data/records.h"

namespace pfslam {

std::size_t Scan::validCount() const {
  std::size_t n = 0;
  for (std::size_t i = 0; i < ranges.size(); ++i) n += valid(i) ? 1 : 0;
  return n;
}

}  // namespace pfslam
