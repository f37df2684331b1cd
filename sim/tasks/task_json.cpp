#include "sim/tasks/task_json.h"

#include <algorithm>
#include <cmath>

namespace emnav::sim {

std::string jsonTypeName(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null: return "null";
    case nlohmann::json::value_t::object: return "object";
    case nlohmann::json::value_t::array: return "list";
    case nlohmann::json::value_t::string: return "string";
    case nlohmann::json::value_t::boolean: return "boolean";
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned: return "integer";
    case nlohmann::json::value_t::number_float: return "number";
    default: return "value";
  }
}

const nlohmann::json& expectList(const nlohmann::json& doc, const std::string& file) {
  if (!doc.is_array()) throw Error(file, "expected a JSON list of entries, got " + jsonTypeName(doc));
  return doc;
}

EntryReader::EntryReader(const nlohmann::json& entry, std::string file, std::size_t index, std::string prefix)
    : j_(entry), file_(std::move(file)), index_(index), prefix_(std::move(prefix)) {
  if (!j_.is_object()) {
    if (prefix_.empty()) failEntry("expected an object, got " + jsonTypeName(j_));
    throw Error(file_, "entry " + std::to_string(index_) + ": field '" + prefix_.substr(0, prefix_.size() - 1) +
                           "': expected an object, got " + jsonTypeName(j_));
  }
}

nlohmann::json EntryReader::otherFields(const char* const* known, std::size_t count) const {
  nlohmann::json out = nlohmann::json::object();
  for (auto it = j_.begin(); it != j_.end(); ++it)
    if (std::none_of(known, known + count, [&](const char* f) { return it.key() == f; })) out[it.key()] = it.value();
  return out;
}

std::string EntryReader::where() const { return file_ + ": entry " + std::to_string(index_); }

void EntryReader::fail(const std::string& field, const std::string& problem) const {
  throw Error(where() + ": field '" + prefix_ + field + "': " + problem);
}

void EntryReader::failEntry(const std::string& problem) const { throw Error(where() + ": " + problem); }

const nlohmann::json& EntryReader::raw(const std::string& field) const {
  auto it = j_.find(field);
  if (it == j_.end()) fail(field, "missing");
  return *it;
}

std::string EntryReader::str(const std::string& field) const {
  const auto& v = raw(field);
  if (!v.is_string()) fail(field, "expected a string, got " + jsonTypeName(v));
  return v.get<std::string>();
}

double EntryReader::num(const std::string& field) const {
  const auto& v = raw(field);
  if (!v.is_number()) fail(field, "expected a number, got " + jsonTypeName(v));
  return v.get<double>();
}

long long EntryReader::integer(const std::string& field) const {
  const auto& v = raw(field);
  constexpr double kRange = 9.2e18;  // within long long (2^63 = 9.22e18)
  if (v.is_number_unsigned()) {
    if (v.get<unsigned long long>() <= static_cast<unsigned long long>(kRange)) return v.get<long long>();
  } else if (v.is_number_integer()) {
    return v.get<long long>();
  } else if (v.is_number_float()) {  // 7.0; a number too long for an integer ("666...6") is a float
    const double d = v.get<double>();
    if (std::abs(d) <= kRange && d == std::trunc(d)) return static_cast<long long>(d);
  }
  const bool beyond = v.is_number() && !(std::abs(v.get<double>()) <= kRange);
  fail(field, "expected an integer, got " + jsonTypeName(v) + (beyond ? " " + v.dump() + " beyond +-9.2e18" : ""));
}

std::vector<std::string> EntryReader::strList(const std::string& field) const {
  const auto& v = raw(field);
  if (!v.is_array()) fail(field, "expected a list of strings, got " + jsonTypeName(v));
  std::vector<std::string> out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_string())
      fail(field, "element " + std::to_string(i) + ": expected a string, got " + jsonTypeName(v[i]));
    out.push_back(v[i].get<std::string>());
  }
  return out;
}

EntryReader EntryReader::object(const std::string& field) const {
  return EntryReader(raw(field), file_, index_, prefix_ + field + ".");
}

std::vector<EntryReader> EntryReader::objectList(const std::string& field) const {
  const auto& v = raw(field);
  if (!v.is_array()) fail(field, "expected a list of objects, got " + jsonTypeName(v));
  std::vector<EntryReader> out;
  for (std::size_t i = 0; i < v.size(); ++i)
    out.emplace_back(v[i], file_, index_, prefix_ + field + "[" + std::to_string(i) + "].");
  return out;
}

}  // namespace emnav::sim
