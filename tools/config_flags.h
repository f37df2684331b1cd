// The command-line flags of a config struct, from its field list (assets/core/config_fields.h): every
// field with a Flag becomes one CLI11 option with that flag's name, help and check, showing the
// field's value as its default. Lists are comma lists ("vln,ndh", empty items dropped), enums
// their names. addFlags binds the options to a config directly; FlagOverrides keeps them apart,
// for flags that override a config file read after parsing (`emnav train --config F --lr X`).
#pragma once

#include "assets/core/config_fields.h"
#include "tools/cli_util.h"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <string>
#include <type_traits>
#include <vector>

namespace emnav::tools {

namespace detail {

// One visited field, in field-list order: its option (nullptr: no flag) and the value the
// option writes (a field of the same type as the one visited at this place in another config).
struct BoundField {
  const CLI::Option* option = nullptr;
  const void* value = nullptr;
};

class FlagBinder {
 public:
  explicit FlagBinder(CLI::App& cmd) : cmd_(cmd) {}
  template <class T>
  void operator()(const char*, T&) {
    bound_.push_back({});
  }
  template <class T>
  void operator()(const char*, T& field, const Flag& flag) {
    bound_.push_back({flag.hasFlag() ? add(field, flag) : nullptr, &field});
  }
  template <class C>
  void object(const char*, C& sub) {
    visitFields(*this, sub);
  }
  std::vector<BoundField> take() { return std::move(bound_); }

 private:
  template <class T>
  CLI::Option* add(T& field, const Flag& f) {
    if constexpr (std::is_same_v<T, bool>) {
      return cmd_.add_flag(f.name, field, f.help);
    } else {
      CLI::Option* o = nullptr;
      if constexpr (std::is_enum_v<T>) {
        o = cmd_.add_option_function<std::string>(
            f.name, [&field](const std::string& name) { parseField(name, field); }, f.help);
        o->check(CLI::IsMember(fieldChoices(field)));
        if (f.show_default) o->default_str(fieldText(field));
      } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
        o = cmd_.add_option_function<std::string>(
            f.name, [&field](const std::string& text) { field = splitList(text); }, f.help);
        if (f.show_default) o->default_str(joinList(field));
      } else if constexpr (std::is_same_v<T, std::filesystem::path>) {
        o = cmd_.add_option(f.name, field, f.help);
        if (f.show_default) o->default_str(field.string());
      } else {
        o = cmd_.add_option(f.name, field, f.help);
        if (f.show_default) o->capture_default_str();
      }
      if (!f.member.empty()) o->check(CLI::IsMember(f.member));
      if constexpr (std::is_arithmetic_v<T>)
        if (f.bounded()) o->check(admitted(f));
      return o;
    }
  }

  // The flag's check as a CLI11 validator (the JSON reader enforces the same, config_fields.h).
  static CLI::Validator admitted(const Flag& f) {
    return CLI::Validator(
        [f](std::string& text) -> std::string {
          double v = 0;
          try {
            std::size_t used = 0;
            v = std::stod(text, &used);
            if (used != text.size()) return "not a number: " + text;
          } catch (const std::exception&) {
            return "not a number: " + text;
          }
          return f.admits(v) ? std::string() : "must be " + f.describe() + ", got " + text;
        },
        f.describe());
  }

  CLI::App& cmd_;
  std::vector<BoundField> bound_;
};

// Copies the fields whose options the command line gave: the same field list visited again,
// so the n-th field here is the n-th the binder bound.
class FlagCopier {
 public:
  explicit FlagCopier(const std::vector<BoundField>& bound) : bound_(bound) {}
  template <class T>
  void operator()(const char*, T& field, const Flag& = {nullptr, ""}) {
    const BoundField& b = bound_.at(next_++);
    if (b.option && b.option->count() > 0) field = *static_cast<const T*>(b.value);
  }
  template <class C>
  void object(const char*, C& sub) {
    visitFields(*this, sub);
  }

 private:
  const std::vector<BoundField>& bound_;
  std::size_t next_ = 0;
};

}  // namespace detail

// Adds the flags of `c`'s fields to `cmd`, bound to those fields (which must outlive parsing).
template <class C>
void addFlags(CLI::App& cmd, C& c) {
  detail::FlagBinder b(cmd);
  visitFields(b, c);
}

// The flags of a config's fields, parsed into a copy of `defaults` (whose values the help
// shows); applyTo copies onto a config the ones the command line gave. Not copyable: the
// options write into it.
template <class C>
class FlagOverrides {
 public:
  FlagOverrides(CLI::App& cmd, C defaults) : values_(std::move(defaults)) {
    detail::FlagBinder b(cmd);
    visitFields(b, values_);
    bound_ = b.take();
  }
  FlagOverrides(const FlagOverrides&) = delete;
  FlagOverrides& operator=(const FlagOverrides&) = delete;

  void applyTo(C& c) const {
    detail::FlagCopier k(bound_);
    visitFields(k, c);
  }

 private:
  C values_;
  std::vector<detail::BoundField> bound_;
};

}  // namespace emnav::tools
