// Typed access to one entry of an episode or prediction file, with errors that name the
// file, the entry index and the field ("R2R_train.json: entry 12: field 'path': expected a
// list of strings, got number"). Shared by the R2R, NDH and prediction readers.
#pragma once

#include "assets/core/error.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace emnav::sim {

class EntryReader {
 public:
  EntryReader(const nlohmann::json& entry, std::string file, std::size_t index, std::string prefix = "");

  bool has(const std::string& field) const { return j_.contains(field); }
  const nlohmann::json& raw(const std::string& field) const;  // throws if missing
  std::string str(const std::string& field) const;
  double num(const std::string& field) const;
  long long integer(const std::string& field) const;
  std::vector<std::string> strList(const std::string& field) const;
  // A nested object as its own reader ("field 'start_pano.heading'").
  EntryReader object(const std::string& field) const;
  // Elements of a list of objects ("field 'dialog_history[2].role'").
  std::vector<EntryReader> objectList(const std::string& field) const;

  // The entry's fields not named in `known` (an object), kept so that files with extra
  // fields (VALAN's "label", ...) round-trip losslessly.
  template <std::size_t N>
  nlohmann::json otherFields(const char* const (&known)[N]) const {
    return otherFields(known, N);
  }
  nlohmann::json otherFields(const char* const* known, std::size_t count) const;

  [[noreturn]] void fail(const std::string& field, const std::string& problem) const;
  [[noreturn]] void failEntry(const std::string& problem) const;  // no field
  std::string where() const;                                      // "FILE: entry N"
  const std::string& file() const { return file_; }
  std::size_t index() const { return index_; }
  const nlohmann::json& json() const { return j_; }

 private:
  const nlohmann::json& j_;
  std::string file_;
  std::size_t index_;
  std::string prefix_;  // "start_pano." for nested objects
};

// "number", "string", "list", ... for messages.
std::string jsonTypeName(const nlohmann::json& j);
// The top-level list of a task or prediction file; throws naming the file otherwise.
const nlohmann::json& expectList(const nlohmann::json& doc, const std::string& file);

}  // namespace emnav::sim
