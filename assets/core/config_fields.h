// Config fields, each listed once (DESIGN.md "Each fact written once"). Next to every config
// struct stands its field list,
//   template <class V> void visitFields(V& v, LearnerConfig& c) {
//     v("learning_rate", c.learning_rate, Flag("--lr", "Adam learning rate"));  // JSON key, field, flag
//     v("gamma", c.gamma);                                                      // JSON only
//   }
// with v.object("model", c.model) for a nested config. The JSON writer and reader below and
// the command line (tools/config_flags.h) all come from it, so a new setting is its struct
// member (with its default) plus one line there. Field types: bool, integers, double,
// std::string, std::filesystem::path (a JSON string), std::vector<std::string> (a JSON array; a
// comma list on the command line) and enums with fieldText / parseField / fieldChoices beside
// them (EnvLoss in config.h). Plain header: tools/ includes it.
#pragma once

#include "assets/core/error.h"
#include "assets/core/json_fields.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace emnav {

// A field's command-line flag and its check: its name as CLI11 takes it ("--lr", or
// "--x,!--no-x" for a bool with a negation), its help, and what values it admits. The check is
// written here once and enforced by the flag, the JSON reader below and the Python bindings
// alike; Flag::jsonOnly() is a check without a flag. The help shows the field's value as the
// default unless noDefault().
struct Flag {
  Flag(const char* flag_name, const char* help_text) : name(flag_name), help(help_text) {}
  static Flag jsonOnly() { return Flag(nullptr, ""); }
  Flag& choices(std::vector<std::string> names) {
    member = std::move(names);
    return *this;
  }
  Flag& range(double lo, double hi) {  // lo <= value <= hi
    min = lo, max = hi, min_open = max_open = false;
    return *this;
  }
  Flag& positive() {  // value > 0
    min = 0, min_open = true;
    return *this;
  }
  Flag& nonNegative() {  // value >= 0
    min = 0, min_open = false;
    return *this;
  }
  Flag& above(double lo) {  // value > lo
    min = lo, min_open = true;
    return *this;
  }
  Flag& atMost(double hi) {  // value <= hi
    max = hi, max_open = false;
    return *this;
  }
  Flag& below(double hi) {  // value < hi
    max = hi, max_open = true;
    return *this;
  }
  Flag& noDefault() {
    show_default = false;
    return *this;
  }

  bool hasFlag() const { return name != nullptr; }
  bool bounded() const { return min > -kUnbounded || max < kUnbounded; }
  bool admits(double v) const { return (min_open ? v > min : v >= min) && (max_open ? v < max : v <= max); }
  bool admits(const std::string& v) const {
    if (member.empty()) return true;
    for (const auto& m : member)
      if (m == v) return true;
    return false;
  }
  // What the check asks for: "in [0, 0.95]", "positive", "at least 1", "one of a, b".
  std::string describe() const;

  static constexpr double kUnbounded = 1e300;
  const char* name;
  const char* help;
  std::vector<std::string> member;  // the value must be one of these (empty: any)
  double min = -kUnbounded, max = kUnbounded;
  bool min_open = false, max_open = false;
  bool show_default = true;
};

// "KEY must be in [0, 1], got 2" when `value` fails the check (a number, or a string of a
// member list); nothing for other types.
template <class T>
void checkField(const std::string& where, const char* key, const T& value, const Flag& f) {
  if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
    if (f.bounded() && !f.admits(double(value))) {
      std::ostringstream s;
      s << "'" << key << "' must be " << f.describe() << ", got " << value;
      throw Error(where, s.str());
    }
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (!f.admits(value))
      throw Error(where, std::string("'") + key + "' must be " + f.describe() + ", got '" + value + "'");
  }
}

inline std::string Flag::describe() const {
  std::ostringstream s;
  if (!member.empty()) {
    s << "one of ";
    for (std::size_t i = 0; i < member.size(); ++i) s << (i ? ", " : "") << member[i];
    return s.str();
  }
  const bool lo = min > -kUnbounded, hi = max < kUnbounded;
  if (lo && hi) {
    s << "in " << (min_open ? "(" : "[") << min << ", " << max << (max_open ? ")" : "]");
  } else if (lo) {
    if (min == 0 && min_open) return "positive";
    if (min == 0) return "non-negative";
    s << (min_open ? "above " : "at least ") << min;
  } else if (hi) {
    s << (max_open ? "below " : "at most ") << max;
  } else {
    return "any value";
  }
  return s.str();
}

// Writes a config's fields as a JSON object (nested configs as nested objects).
class JsonWriter {
 public:
  template <class T>
  void operator()(const char* key, const T& field) {
    if constexpr (std::is_enum_v<T>)
      out_[key] = fieldText(field);
    else if constexpr (std::is_same_v<T, std::filesystem::path>)
      out_[key] = field.string();
    else
      out_[key] = field;
  }
  template <class T>
  void operator()(const char* key, const T& field, const Flag&) {
    (*this)(key, field);
  }
  template <class C>
  void object(const char* key, const C& sub);
  nlohmann::json& json() { return out_; }

 private:
  nlohmann::json out_ = nlohmann::json::object();
};

template <class C>
nlohmann::json fieldsToJson(const C& c) {
  JsonWriter w;
  visitFields(w, const_cast<C&>(c));  // the writer only reads: one field list serves both ways
  return std::move(w.json());
}

template <class C>
void JsonWriter::object(const char* key, const C& sub) {
  out_[key] = fieldsToJson(sub);
}

// Reads a config's fields from a JSON object with JsonFields: absent keys keep the field's
// value, an unknown key or a wrong type is an error naming `where` and the key. A nested config
// is read by its own validating reader, found as fromJson(json, where + ": " + key, sub).
class JsonReader {
 public:
  JsonReader(const nlohmann::json& j, std::string where) : fields_(j, std::move(where)) {}
  template <class T>
  void operator()(const char* key, T& field) {
    if constexpr (std::is_enum_v<T>) {
      std::string name = fieldText(field);
      fields_.get(key, name);
      // An unknown name is an error naming the file and the key (parseField's names the flag:
      // found by fuzz_run_config).
      deferred_.push_back([&field, name, where = fields_.where() + ": " + key] {
        try {
          parseField(name, field);
        } catch (const Error&) {
          std::string choices;
          for (const auto& c : fieldChoices(field)) choices += (choices.empty() ? "" : ", ") + c;
          throw Error(where, "expected one of " + choices + ", got '" + name + "'");
        }
      });
    } else if constexpr (std::is_same_v<T, std::filesystem::path>) {
      std::string text = field.string();
      fields_.get(key, text);
      field = text;
    } else {
      fields_.get(key, field);
    }
  }
  template <class T>
  void operator()(const char* key, T& field, const Flag& flag) {
    (*this)(key, field);
    checkField(fields_.where(), key, field, flag);
  }
  template <class C>
  void object(const char* key, C& sub) {
    if (const nlohmann::json* j = fields_.sub(key)) fromJson(*j, fields_.where() + ": " + key, sub);
  }
  // Rejects unknown keys first, then turns enum names into values.
  void finish() {
    fields_.finish();
    for (const auto& f : deferred_) f();
  }

 private:
  JsonFields fields_;
  std::vector<std::function<void()>> deferred_;
};

// Fills `c`'s fields from `j` (the struct's own checks come after, in its reader).
template <class C>
void readFields(const nlohmann::json& j, const std::string& where, C& c) {
  JsonReader r(j, where);
  visitFields(r, c);
  r.finish();
}

// Checks every field against its field list's check (the JSON reader does as it reads; this is
// for configs filled in code): throws emnav::Error naming `where` and the key.
class FieldChecker {
 public:
  explicit FieldChecker(std::string where) : where_(std::move(where)) {}
  template <class T>
  void operator()(const char*, const T&) {}
  template <class T>
  void operator()(const char* key, const T& field, const Flag& flag) {
    checkField(where_, key, field, flag);
  }
  template <class C>
  void object(const char* key, const C& sub) {
    FieldChecker inner(where_ + ": " + key);
    visitFields(inner, const_cast<C&>(sub));
  }

 private:
  std::string where_;
};

template <class C>
void checkFields(const C& c, const std::string& where) {
  FieldChecker k(where);
  visitFields(k, const_cast<C&>(c));  // the checker only reads
}

}  // namespace emnav
