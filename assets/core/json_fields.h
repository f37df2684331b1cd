// Reads a JSON object's keys into config fields and rejects unknown keys, so that a typo in a
// config file is an error naming the file and the key rather than a silently ignored setting.
#pragma once

#include "assets/core/error.h"

#include <nlohmann/json.hpp>

#include <set>
#include <string>

namespace emnav {

class JsonFields {
 public:
  JsonFields(const nlohmann::json& j, std::string where) : j_(j), where_(std::move(where)) {
    if (!j_.is_object()) throw Error(where_, "expected a JSON object");
  }
  // Leaves `field` at its default when the key is absent.
  template <class T>
  void get(const char* key, T& field) {
    seen_.insert(key);
    if (!j_.contains(key)) return;
    try {
      field = j_.at(key).get<T>();
    } catch (const nlohmann::json::exception& e) {
      throw Error(where_, std::string("entry '") + key + "': " + e.what());
    }
  }
  // A nested object (nullptr when absent), marked as known.
  const nlohmann::json* sub(const char* key) {
    seen_.insert(key);
    return j_.contains(key) ? &j_.at(key) : nullptr;
  }
  // Throws for the first key that no get()/sub() asked for.
  void finish() const {
    for (auto it = j_.begin(); it != j_.end(); ++it)
      if (!seen_.count(it.key())) throw Error(where_, "unknown entry '" + it.key() + "'");
  }
  const std::string& where() const { return where_; }

 private:
  const nlohmann::json& j_;
  std::string where_;
  std::set<std::string> seen_;
};

}  // namespace emnav
