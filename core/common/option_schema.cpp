#include "common/option_schema.h"

namespace pfslam {
namespace {

bool inBounds(const OptionBounds& b, double v) {
  const bool low = b.minOpen ? v > b.min : v >= b.min;
  const bool high = b.maxOpen ? v < b.max : v <= b.max;
  return low && high;  // a NaN fails both
}

std::string typeProblem(const OptionInfo& info, const nlohmann::json& value) {
  switch (info.type) {
    case OptionType::Boolean:
      return value.is_boolean() ? "" : "expected true or false";
    case OptionType::Number:
      return value.is_number() ? "" : "expected a number";
    case OptionType::Integer:
      return value.is_number_integer() ? "" : "expected an integer";
    case OptionType::Count:
      return value.is_number_unsigned() ||
                     (value.is_number_integer() && value.get<std::int64_t>() >= 0)
                 ? ""
                 : "expected a non-negative integer";
    case OptionType::Choice:
      if (value.is_string())
        for (const auto& name : info.choices)
          if (value.get<std::string>() == name) return "";
      std::string list;
      for (const auto& name : info.choices) list += (list.empty() ? "\"" : ", \"") + name + "\"";
      return "expected one of " + list;
  }
  return "";
}

}  // namespace

std::string optionNumberText(double v) {
  std::string s = nlohmann::json(v).dump();
  if (s.ends_with(".0")) s.resize(s.size() - 2);
  return s;
}

std::string optionBoundsText(const OptionInfo& info) {
  if (info.type == OptionType::Choice) {
    std::string list;
    for (const auto& name : info.choices) list += (list.empty() ? "" : " | ") + name;
    return list;
  }
  if (info.type == OptionType::Boolean) return "true | false";
  const OptionBounds& b = info.bounds;
  const bool lo = std::isfinite(b.min), hi = std::isfinite(b.max);
  if (lo && hi) {
    return std::string(b.minOpen ? "(" : "[") + optionNumberText(b.min) + ", " +
           optionNumberText(b.max) + (b.maxOpen ? ")" : "]");
  }
  if (lo) return std::string(b.minOpen ? "> " : ">= ") + optionNumberText(b.min);
  if (hi) return std::string(b.maxOpen ? "< " : "<= ") + optionNumberText(b.max);
  return "";
}

std::string checkOptionValue(const OptionInfo& info, const nlohmann::json& value) {
  if (std::string problem = typeProblem(info, value); !problem.empty()) return problem;
  if (info.type == OptionType::Boolean || info.type == OptionType::Choice) return "";
  const double v = value.get<double>();
  const OptionBounds& b = info.bounds;
  if (inBounds(b, v)) return "";
  if (b.min == 0.0 && !std::isfinite(b.max)) {
    return b.minOpen ? "expected a positive number" : "expected a non-negative number";
  }
  const std::string range = optionBoundsText(info);
  return (range.starts_with("[") || range.starts_with("(") ? "expected a value in "
                                                           : "expected a value ") +
         range + ", got " + optionNumberText(v);
}

const char* optionTypeName(OptionType type) {
  switch (type) {
    case OptionType::Integer:
      return "integer";
    case OptionType::Count:
      return "count";
    case OptionType::Number:
      return "number";
    case OptionType::Boolean:
      return "boolean";
    case OptionType::Choice:
      return "choice";
  }
  return "";
}

std::string optionEngineNames(unsigned engines) {
  std::string out;
  const std::pair<unsigned, const char*> names[] = {
      {kEngineDr, "dr"}, {kEnginePf, "pf"}, {kEngineRbpf, "rbpf"}};
  for (const auto& [bit, name] : names)
    if (engines & bit) out += (out.empty() ? "" : ", ") + std::string(name);
  return out;
}

}  // namespace pfslam
