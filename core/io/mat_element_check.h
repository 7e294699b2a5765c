#pragma once
// checkMatElement: walks the miMATRIX tree of one MAT v5 data element before libmatio
// reads it — the array's header sub-elements (flags, dimensions, name, struct field
// names) and, for struct and cell arrays, every nested field or cell, to any depth —
// and reports the first size it declares beyond the bytes that contain it.
//
// Why: libmatio's Mat_VarReadInfo allocates what headers declare before it reads them
// (fuzzed 3.5 KB files made it ask for 3.3, 5.3 and 15 GB: a name, a dims sub-element,
// a nested struct field). Each size is checked against its container: a nested array
// against the rest of its parent, a sub-element against the rest of its array, the
// top array against its element (uncompressed) or the unpack limit (miCOMPRESSED,
// io/unpack_limit.h). A compressed element is inflated as a stream, 64 KiB at a time,
// so the check takes constant memory; where the stream ends or breaks the walk stops
// (libmatio cannot read further either).
// Layout: MathWorks, "MAT-File Format" (R2021), "Data Element Format" (8-byte tags,
// the small format for up to 4 bytes) and "miMATRIX Format" (array flags, dimensions,
// name, field name length, field names, then the fields or cells as miMATRIX elements).
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>

namespace pfslam {

// `f` is open on the file; the data element's tag is at byte `offset`, of `type`
// (14 miMATRIX or 15 miCOMPRESSED; others are not walked) and `bytes`; `swap` for a
// big-endian file. nullopt when every declared size fits its container, else what was
// declared and by what ("declares 335544322 dimensions, more than …").
std::optional<std::string> checkMatElement(std::FILE* f, long offset, std::uint32_t type,
                                           std::uint32_t bytes, bool swap);

}  // namespace pfslam
