#pragma once
// UnpackLimit: the most bytes a compressed input may expand to before it is refused
// (gzip/bzip2 streams, npz members), checked while decompressing — before the bytes
// are allocated — so a small "zip bomb" ends in a DataError instead of the OOM killer.
// The cap is relative to the input: max(floorBytes, ratio × compressed bytes). Real
// logs expand ~10× (CARMEN .clf.bz2: aces 9.7×, intel 7.2×, mit-csail 7.1×), so the
// default ratio 50 leaves room; $PFSLAM_MAX_UNPACK_RATIO or `pfslam --max-unpack-ratio`
// overrides it (0 = unlimited).
#include <cstddef>
#include <string>

namespace pfslam {

struct UnpackLimit {
  double ratio = 50.0;                             // unpacked / compressed bytes; 0 = no cap
  std::size_t floorBytes = std::size_t{64} << 20;  // never refused below 64 MiB

  // The cap for an input of `compressedBytes` (SIZE_MAX when unlimited).
  std::size_t capFor(std::size_t compressedBytes) const;
  // "unpacks to more than N bytes (R× its M compressed bytes; raise with …)".
  std::string describe(std::size_t compressedBytes) const;
};

// The process-wide limit: the default, $PFSLAM_MAX_UNPACK_RATIO when set (read once),
// or what setUnpackLimit() set last.
UnpackLimit unpackLimit();
void setUnpackLimit(const UnpackLimit& limit);

}  // namespace pfslam
