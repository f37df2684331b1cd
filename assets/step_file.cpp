#include "assets/step_file.h"

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace emnav::assets {
namespace {

void appendUtf8(std::string& out, unsigned long cp) {
  if (cp < 0x80) {
    out += char(cp);
  } else if (cp < 0x800) {
    out += char(0xC0 | (cp >> 6)), out += char(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += char(0xE0 | (cp >> 12)), out += char(0x80 | ((cp >> 6) & 0x3F)), out += char(0x80 | (cp & 0x3F));
  } else {
    out += char(0xF0 | (cp >> 18)), out += char(0x80 | ((cp >> 12) & 0x3F));
    out += char(0x80 | ((cp >> 6) & 0x3F)), out += char(0x80 | (cp & 0x3F));
  }
}

bool hexDigits(const std::string& s, std::size_t at, std::size_t n, unsigned long& value) {
  if (at + n > s.size()) return false;
  value = 0;
  for (std::size_t i = at; i < at + n; ++i) {
    if (!std::isxdigit(static_cast<unsigned char>(s[i]))) return false;
    value = value * 16 + std::stoul(s.substr(i, 1), nullptr, 16);
  }
  return true;
}

// The top-level, comma-separated arguments of the entity whose '(' is at `open`, as written.
std::vector<std::string> arguments(const std::string& text, std::size_t open) {
  std::vector<std::string> args;
  std::string cur;
  int depth = 0;
  for (std::size_t i = open + 1; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\'') {  // a string: '' is a quote inside it
      std::size_t j = i + 1;
      for (; j < text.size(); ++j) {
        if (text[j] == '\'' && j + 1 < text.size() && text[j + 1] == '\'') {
          ++j;
        } else if (text[j] == '\'') {
          break;
        }
      }
      cur += text.substr(i, j - i + 1);
      i = j;
    } else if (c == '(') {
      ++depth, cur += c;
    } else if (c == ')') {
      if (depth == 0) break;
      --depth, cur += c;
    } else if (c == ',' && depth == 0) {
      args.push_back(cur), cur.clear();
    } else if (!std::isspace(static_cast<unsigned char>(c))) {
      cur += c;
    }
  }
  args.push_back(cur);
  return args;
}

std::string upper(std::string s) {
  for (auto& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// Comments (/* ... */) blanked, strings kept: the rest of the reader then needs no care for them.
std::string withoutComments(const std::string& text) {
  std::string out = text;
  bool in_string = false;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (out[i] == '\'') {
      in_string = !in_string;
    } else if (!in_string && out.compare(i, 2, "/*") == 0) {
      const std::size_t end = out.find("*/", i + 2);
      const std::size_t stop = end == std::string::npos ? out.size() : end + 2;
      for (std::size_t j = i; j < stop; ++j)
        if (out[j] != '\n') out[j] = ' ';
      i = stop - 1;
    }
  }
  return out;
}

std::size_t skipSpace(const std::string& t, std::size_t i) {
  while (i < t.size() && std::isspace(static_cast<unsigned char>(t[i]))) ++i;
  return i;
}

}  // namespace

std::vector<std::pair<long, const StepEntity*>> StepFile::ofType(const std::string& type) const {
  std::vector<std::pair<long, const StepEntity*>> out;
  for (const auto& [id, e] : entities)
    if (e.type == type) out.emplace_back(id, &e);
  return out;
}

namespace {

// FILE_SCHEMA's first name in the header, upper case.
std::string schemaOf(const std::string& text) {
  const std::size_t end = text.find("ENDSEC;");
  const std::size_t s = text.find("FILE_SCHEMA");
  if (s == std::string::npos || s > end) return "";
  const std::size_t q = text.find('\'', s), e = q == std::string::npos ? q : text.find('\'', q + 1);
  return e == std::string::npos ? "" : upper(text.substr(q + 1, e - q - 1));
}

}  // namespace

StepFile parseStep(const std::string& raw) {
  StepFile f;
  if (raw.compare(0, 13, "ISO-10303-21;") != 0) return f;
  const std::string text = withoutComments(raw);
  f.schema = schemaOf(text);
  const std::size_t data = text.find("DATA;");
  for (std::size_t at = text.find('#', data == std::string::npos ? 0 : data); at != std::string::npos;
       at = text.find('#', at + 1)) {
    // #id = TYPE ( args ) ;
    std::size_t i = at + 1;
    const std::size_t digits = i;
    while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) ++i;
    if (i == digits) continue;
    const long id = std::strtol(text.c_str() + digits, nullptr, 10);
    i = skipSpace(text, i);
    if (i >= text.size() || text[i] != '=') continue;  // a reference inside arguments
    i = skipSpace(text, i + 1);
    const std::size_t name = i;
    while (i < text.size() && (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '_')) ++i;
    if (i == name) continue;  // a complex instance #id=(A() B()): not read
    const std::string type = upper(text.substr(name, i - name));
    i = skipSpace(text, i);
    if (i >= text.size() || text[i] != '(') continue;
    f.entities[id] = {type, arguments(text, i)};
    at = i;
  }
  return f;
}

StepFile readStepFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return {};
  std::stringstream ss;
  ss << in.rdbuf();
  return parseStep(ss.str());
}

std::string readStepSchema(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string head(64 * 1024, '\0');
  in.read(head.data(), std::streamsize(head.size()));
  head.resize(std::size_t(in.gcount()));
  if (head.compare(0, 13, "ISO-10303-21;") != 0) return "";
  return schemaOf(withoutComments(head));
}

std::string stepString(const std::string& arg) {
  if (arg.size() < 2 || arg.front() != '\'' || arg.back() != '\'') return "";
  return decodeStepString(arg.substr(1, arg.size() - 2));
}

long stepReference(const std::string& arg) {
  if (arg.size() < 2 || arg[0] != '#') return -1;
  for (std::size_t i = 1; i < arg.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(arg[i]))) return -1;
  return std::strtol(arg.c_str() + 1, nullptr, 10);
}

std::vector<std::string> stepList(const std::string& arg) {
  if (arg.size() < 2 || arg.front() != '(' || arg.back() != ')') return {};
  // The list's items are the arguments of a pseudo-instance whose '(' is the list's.
  std::vector<std::string> items = arguments(arg, 0);
  if (items.size() == 1 && items[0].empty()) items.clear();
  return items;
}

double stepNumber(const std::string& arg, double fallback) {
  if (arg.empty()) return fallback;
  char* end = nullptr;
  const double v = std::strtod(arg.c_str(), &end);
  return end && *end == '\0' && end != arg.c_str() ? v : fallback;
}

std::string decodeStepString(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    unsigned long v = 0;
    if (s[i] == '\'' && i + 1 < s.size() && s[i + 1] == '\'') {
      out += '\'', ++i;
    } else if (s.compare(i, 3, "\\S\\") == 0 && i + 3 < s.size()) {
      appendUtf8(out, static_cast<unsigned char>(s[i + 3]) + 128u), i += 3;
    } else if (s.compare(i, 3, "\\X\\") == 0 && hexDigits(s, i + 3, 2, v)) {
      appendUtf8(out, v), i += 4;
    } else if ((s.compare(i, 4, "\\X2\\") == 0 || s.compare(i, 4, "\\X4\\") == 0) &&
               s.find("\\X0\\", i + 4) != std::string::npos) {
      const std::size_t width = s[i + 2] == '2' ? 4 : 8, end = s.find("\\X0\\", i + 4);
      std::string decoded;
      bool ok = (end - i - 4) % width == 0;
      for (std::size_t j = i + 4; ok && j < end; j += width) {
        ok = hexDigits(s, j, width, v);
        if (ok && width == 4 && v >= 0xD800 && v < 0xDC00 && j + 2 * width <= end) {  // a UTF-16 surrogate pair
          unsigned long low = 0;
          ok = hexDigits(s, j + width, width, low);
          v = 0x10000 + ((v - 0xD800) << 10) + (low - 0xDC00), j += width;
        }
        if (ok) appendUtf8(decoded, v);
      }
      if (!ok) {
        out += s[i];
        continue;
      }
      out += decoded, i = end + 3;
    } else if (s.compare(i, 2, "\\\\") == 0) {
      out += '\\', ++i;
    } else {
      out += s[i];
    }
  }
  return out;
}

}  // namespace emnav::assets
