#pragma once
// JsonFields: strict reading of one JSON object of an options struct (DESIGN.md,
// Configuration). Every key read is checked for its type; finish() rejects keys that
// were never read, so a misspelt or unknown key is an error naming its full path
// (e.g. "mapping.logOddsHit: expected a number").
#include <cstdint>
#include <initializer_list>
#include <set>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "common/error.h"

namespace pfslam {

class JsonFields {
 public:
  // `path` is the key path of `object` ("" for the root).
  JsonFields(const nlohmann::json& object, std::string path)
      : json_(object), path_(std::move(path)) {
    if (!json_.is_object()) throw ConfigError(where() + "expected an object");
  }

  bool has(const char* key) const { return json_.contains(key); }

  void read(const char* key, double& value) {
    if (const auto* v = find(key)) {
      if (!v->is_number()) fail(key, "expected a number");
      value = v->get<double>();
    }
  }
  void read(const char* key, float& value) {
    double d = value;
    read(key, d);
    value = static_cast<float>(d);
  }
  void read(const char* key, int& value) {
    if (const auto* v = find(key)) {
      if (!v->is_number_integer()) fail(key, "expected an integer");
      value = v->get<int>();
    }
  }
  void read(const char* key, std::size_t& value) {
    if (const auto* v = find(key)) {
      if (!v->is_number_integer() || v->get<std::int64_t>() < 0) {
        fail(key, "expected a non-negative integer");
      }
      value = v->get<std::size_t>();
    }
  }
  void read(const char* key, bool& value) {
    if (const auto* v = find(key)) {
      if (!v->is_boolean()) fail(key, "expected true or false");
      value = v->get<bool>();
    }
  }
  void read(const char* key, std::string& value) {
    if (const auto* v = find(key)) {
      if (!v->is_string()) fail(key, "expected a string");
      value = v->get<std::string>();
    }
  }
  // Range checks of a value read: fail naming the key's path unless value > 0 / >= 0
  // (a NaN fails both).
  void requirePositive(const char* key, double value) {
    if (!(value > 0.0)) fail(key, "expected a positive number");
  }
  void requireNonNegative(const char* key, double value) {
    if (!(value >= 0.0)) fail(key, "expected a non-negative number");
  }
  // A hard bound of an option (DESIGN.md, Configuration): fail naming the key's path
  // unless lo <= value <= hi (a NaN fails). Sizes that drive allocations (particles,
  // resolution, window sizes, beam strides) are bounded so that no preset or --set can
  // ask for an allocation the machine cannot make (see slam/memory_estimate.h for the
  // finer, dataset-dependent check).
  void requireRange(const char* key, double value, double lo, double hi) {
    if (!(value >= lo && value <= hi)) {
      fail(key,
           "expected a value in [" + number(lo) + ", " + number(hi) + "], got " + number(value));
    }
  }
  // An enumeration spelt as one of `names`.
  template <class E>
  void readEnum(const char* key, E& value, std::initializer_list<std::pair<const char*, E>> names) {
    const auto* v = find(key);
    if (!v) return;
    std::string list;
    for (const auto& [name, e] : names) {
      if (v->is_string() && v->get<std::string>() == name) {
        value = e;
        return;
      }
      list += (list.empty() ? "" : ", ") + std::string("\"") + name + "\"";
    }
    fail(key, "expected one of " + list);
  }
  // The nested object `key` (an empty object when absent); its keys are checked by the
  // returned reader's own finish().
  JsonFields child(const char* key) {
    static const nlohmann::json empty = nlohmann::json::object();
    const auto* v = find(key);
    return JsonFields(v ? *v : empty, join(key));
  }
  // Throws ConfigError for the first key that was never read.
  void finish() const {
    for (const auto& item : json_.items()) {
      if (!read_.count(item.key())) fail(item.key().c_str(), "unknown key");
    }
  }
  [[noreturn]] void fail(const char* key, const std::string& what) const {
    throw ConfigError(join(key) + ": " + what);
  }

 private:
  const nlohmann::json* find(const char* key) {
    read_.insert(key);
    const auto it = json_.find(key);
    return it == json_.end() ? nullptr : &*it;
  }
  static std::string number(double v) {
    std::string s = nlohmann::json(v).dump();
    if (s.ends_with(".0")) s.resize(s.size() - 2);
    return s;
  }
  std::string join(const char* key) const { return path_.empty() ? key : path_ + "." + key; }
  std::string where() const { return path_.empty() ? "options: " : path_ + ": "; }

  const nlohmann::json& json_;
  std::string path_;
  std::set<std::string> read_;
};

}  // namespace pfslam
