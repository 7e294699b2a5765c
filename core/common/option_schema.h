#pragma once
// The option schema (DESIGN.md, Configuration): every option is declared once, as one row
// of its component's OptionTable — key, type, unit, hard bounds or choices, a one-line
// help and how to read and write it in the component's options struct. A component that
// uses another's options nests that table under a prefix (rbpf holds the filter, the
// grid and the motion-noise options); the engines using an option are set where a table
// is nested into SlamOptions. Strict parsing (unknown keys, wrong types and values out of
// bounds are ConfigErrors naming the key path), toJson, `pfslam options`, `--set`, the
// workbench's parameter forms and docs/options.md all read these tables.
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/error.h"

namespace pfslam {

enum class OptionType { Integer, Count, Number, Boolean, Choice };

// The engines that use an option (a bit mask; slam/engine_factory.h names them).
enum EngineBit : unsigned { kEngineDr = 1u, kEnginePf = 2u, kEngineRbpf = 4u };

// Hard bounds of a numeric option; an open end excludes its value.
struct OptionBounds {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool minOpen = false;
  bool maxOpen = false;
};
inline OptionBounds unbounded() {
  return {};
}
inline OptionBounds closedRange(double lo, double hi) {
  return {lo, hi, false, false};
}
inline OptionBounds positive() {
  return {0.0, std::numeric_limits<double>::infinity(), true};
}
inline OptionBounds nonNegative() {
  return {0.0, std::numeric_limits<double>::infinity()};
}
inline OptionBounds openClosed(double lo, double hi) {
  return {lo, hi, true, false};
}

struct OptionInfo {
  std::string key;  // path in the preset document, "filter.particles"
  OptionType type = OptionType::Number;
  std::string unit;  // "m", "rad", "m²/m²"; empty = dimensionless
  OptionBounds bounds;
  std::vector<std::string> choices;  // Choice: the accepted spellings, in enum order
  std::string help;                  // one line
  unsigned engines = 0;              // EngineBit mask
  nlohmann::json defaultValue;       // filled by OptionTable::infos()
};

// "" when `value` is acceptable for `info`, otherwise what was expected
// ("expected a positive number", "expected a value in [1, 100000], got 0").
std::string checkOptionValue(const OptionInfo& info, const nlohmann::json& value);
// The bounds or choices as text: "[1, 100000]", "> 0", ">= 0", "stratified | systematic".
std::string optionBoundsText(const OptionInfo& info);
const char* optionTypeName(OptionType type);
// "dr, pf, rbpf" for a mask.
std::string optionEngineNames(unsigned engines);
// A number as JSON writes it, without a trailing ".0".
std::string optionNumberText(double value);

// A cross-field check's report: key (relative to the table) and what was expected.
using OptionFail = std::function<void(const std::string& key, const std::string& what)>;

// How a nested table appears in its parent: only some of its keys (empty = all), the
// engines using them (0 = keep), and adjustments of a row (help, unit, bounds) where the
// parent uses the option differently.
struct NestRule {
  std::vector<std::string> only;
  unsigned engines = 0;
  std::function<void(OptionInfo&)> adjust;
};

template <class T>
struct OptionField {
  OptionInfo info;
  std::function<nlohmann::json(const T&)> get;
  std::function<void(T&, const nlohmann::json&)> set;  // the value passed checkOptionValue
};

template <class T>
class OptionTable {
 public:
  // A numeric or boolean option; `ref` is a data-member pointer or a callable
  // `auto& (auto& options)`.
  template <class Ref>
  OptionTable& add(const char* key, Ref ref, const char* unit, OptionBounds bounds,
                   const char* help) {
    using V = std::remove_cvref_t<std::invoke_result_t<Ref, T&>>;
    OptionField<T> f;
    f.info.key = key;
    f.info.type = typeOf<V>();
    f.info.unit = unit;
    f.info.bounds = bounds;
    f.info.help = help;
    f.get = [ref](const T& o) { return nlohmann::json(std::invoke(ref, o)); };
    f.set = [ref](T& o, const nlohmann::json& v) { std::invoke(ref, o) = v.get<V>(); };
    fields_.push_back(std::move(f));
    return *this;
  }
  // An enumeration spelt as one of `names` (names[i] is the enumerator of value i).
  template <class Ref>
  OptionTable& choice(const char* key, Ref ref, std::vector<std::string> names, const char* help) {
    using E = std::remove_cvref_t<std::invoke_result_t<Ref, T&>>;
    OptionField<T> f;
    f.info.key = key;
    f.info.type = OptionType::Choice;
    f.info.choices = names;
    f.info.help = help;
    f.get = [ref, names](const T& o) {
      return nlohmann::json(names.at(static_cast<std::size_t>(std::invoke(ref, o))));
    };
    f.set = [ref, names](T& o, const nlohmann::json& v) {
      for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == v.get<std::string>()) std::invoke(ref, o) = static_cast<E>(i);
    };
    fields_.push_back(std::move(f));
    return *this;
  }
  // A check over several fields of one parsed struct (e.g. logOddsMin < 0 < logOddsMax).
  OptionTable& check(std::function<void(const T&, const OptionFail&)> c) {
    checks_.push_back(std::move(c));
    return *this;
  }
  // The rows of `sub` under `prefix` ("" = the same level), read through `ref`.
  template <class S, class Ref>
  OptionTable& nest(const std::string& prefix, Ref ref, const OptionTable<S>& sub,
                    const NestRule& rule = {}) {
    const auto wanted = [&](const std::string& key) {
      if (rule.only.empty()) return true;
      for (const auto& k : rule.only)
        if (k == key) return true;
      return false;
    };
    for (const OptionField<S>& s : sub.fields()) {
      if (!wanted(s.info.key)) continue;
      OptionField<T> f;
      f.info = s.info;
      f.info.key = join(prefix, s.info.key);
      if (rule.engines) f.info.engines = rule.engines;
      if (rule.adjust) rule.adjust(f.info);
      f.get = [ref, get = s.get](const T& o) { return get(std::invoke(ref, o)); };
      f.set = [ref, set = s.set](T& o, const nlohmann::json& v) { set(std::invoke(ref, o), v); };
      fields_.push_back(std::move(f));
    }
    for (const auto& c : sub.checks()) {
      checks_.push_back([ref, c, prefix](const T& o, const OptionFail& fail) {
        c(std::invoke(ref, o),
          [&](const std::string& key, const std::string& what) { fail(join(prefix, key), what); });
      });
    }
    return *this;
  }
  // Marks the rows declared so far that have no engines yet.
  OptionTable& usedBy(unsigned engines) {
    for (auto& f : fields_)
      if (!f.info.engines) f.info.engines = engines;
    return *this;
  }

  const std::vector<OptionField<T>>& fields() const { return fields_; }
  const std::vector<std::function<void(const T&, const OptionFail&)>>& checks() const {
    return checks_;
  }
  const OptionField<T>* find(const std::string& key) const {
    for (const auto& f : fields_)
      if (f.info.key == key) return &f;
    return nullptr;
  }
  // Every row with its default (the value in a default-constructed T).
  std::vector<OptionInfo> infos() const {
    const T defaults{};
    std::vector<OptionInfo> out;
    for (const auto& f : fields_) {
      out.push_back(f.info);
      out.back().defaultValue = f.get(defaults);
    }
    return out;
  }

  // Reads `object` into `options` (keys absent keep their value). Key paths in errors
  // start with `path` ("" = the document's root).
  void parse(const nlohmann::json& object, T& options, const std::string& path = "") const {
    walk(object, options, path, "");
    for (const auto& c : checks_) {
      c(options, [&](const std::string& key, const std::string& what) {
        throw ConfigError(join(path, key) + ": " + what);
      });
    }
  }
  nlohmann::json toJson(const T& options) const {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& f : fields_) out[pointer(f.info.key)] = f.get(options);
    return out;
  }

  static std::string join(const std::string& a, const std::string& b) {
    return a.empty() ? b : b.empty() ? a : a + "." + b;
  }

 private:
  template <class V>
  static constexpr OptionType typeOf() {
    if constexpr (std::is_same_v<V, bool>)
      return OptionType::Boolean;
    else if constexpr (std::is_floating_point_v<V>)
      return OptionType::Number;
    else if constexpr (std::is_unsigned_v<V>)
      return OptionType::Count;
    else
      return OptionType::Integer;
  }
  static nlohmann::json::json_pointer pointer(std::string key) {
    for (char& c : key)
      if (c == '.') c = '/';
    return nlohmann::json::json_pointer("/" + key);
  }
  bool isSection(const std::string& key) const {
    for (const auto& f : fields_)
      if (f.info.key.size() > key.size() && f.info.key.starts_with(key + ".")) return true;
    return false;
  }
  // `rel` is the key path inside this table, `path` the prefix naming it in errors.
  void walk(const nlohmann::json& node, T& options, const std::string& path,
            const std::string& rel) const {
    if (!node.is_object()) {
      const std::string where = join(path, rel);
      throw ConfigError((where.empty() ? std::string("options") : where) + ": expected an object");
    }
    for (const auto& item : node.items()) {
      const std::string key = join(rel, item.key());
      if (const OptionField<T>* f = find(key)) {
        const std::string what = checkOptionValue(f->info, item.value());
        if (!what.empty()) throw ConfigError(join(path, key) + ": " + what);
        f->set(options, item.value());
      } else if (isSection(key)) {
        walk(item.value(), options, path, key);
      } else {
        throw ConfigError(join(path, key) + ": unknown key");
      }
    }
  }

  std::vector<OptionField<T>> fields_;
  std::vector<std::function<void(const T&, const OptionFail&)>> checks_;
};

}  // namespace pfslam
