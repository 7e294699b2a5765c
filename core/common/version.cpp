#include "common/version.h"

namespace pfslam {
std::string versionString() { return PFSLAM_VERSION_STRING; }
}  // namespace pfslam
