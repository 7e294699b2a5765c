#pragma once
// Error type thrown by core code and caught at the boundaries (CLI main, GUI worker).
// Messages name the file, line or array and what was expected.
#include <stdexcept>
#include <string>

namespace pfslam {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Input data could not be read: missing file, corrupt content, wrong shape, bad values.
class DataError : public Error {
 public:
  using Error::Error;
};

// A configuration/preset problem: unknown key, wrong type, value out of range.
class ConfigError : public Error {
 public:
  using Error::Error;
};

// A run would need more memory than allowed or available: the message names what was
// to be allocated, its size and the option that drives it (slam/memory_estimate.h).
class ResourceError : public Error {
 public:
  using Error::Error;
};

// Thrown by long loops when their stop token or progress callback asks them to stop.
class Cancelled : public Error {
 public:
  Cancelled() : Error("cancelled") {}
};

}  // namespace pfslam
