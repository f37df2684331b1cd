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
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace emnav::agent {

// A field's command-line flag: its name as CLI11 takes it ("--lr", or "--x,!--no-x" for a bool
// with a negation), its help and its check. The help shows the field's value as the default
// unless noDefault().
struct Flag {
  enum class Sign : std::uint8_t { kAny, kPositive, kNonNegative };

  Flag(const char* flag_name, const char* help_text) : name(flag_name), help(help_text) {}
  Flag& choices(std::vector<std::string> names) {
    member = std::move(names);
    return *this;
  }
  Flag& range(double lo, double hi) {
    has_range = true, min = lo, max = hi;
    return *this;
  }
  Flag& positive() {
    sign = Sign::kPositive;
    return *this;
  }
  Flag& nonNegative() {
    sign = Sign::kNonNegative;
    return *this;
  }
  Flag& noDefault() {
    show_default = false;
    return *this;
  }

  const char* name;
  const char* help;
  std::vector<std::string> member;  // the value must be one of these (empty: any)
  bool has_range = false;
  double min = 0, max = 0;
  Sign sign = Sign::kAny;
  bool show_default = true;
};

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
  void operator()(const char* key, T& field, const Flag&) {
    (*this)(key, field);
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

}  // namespace emnav::agent
