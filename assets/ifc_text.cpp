#include "assets/ifc_text.h"

#include <cctype>
#include <fstream>
#include <sstream>
#include <vector>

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

// A STEP string argument ('...') decoded; "" for $ or anything else.
std::string stringArg(const std::vector<std::string>& args, std::size_t i) {
  if (i >= args.size() || args[i].size() < 2 || args[i].front() != '\'' || args[i].back() != '\'') return "";
  return decodeIfcString(args[i].substr(1, args[i].size() - 2));
}

}  // namespace

std::string decodeIfcString(const std::string& s) {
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

std::map<std::string, IfcSpace> readIfcSpaces(const std::filesystem::path& file) {
  std::map<std::string, IfcSpace> spaces;
  std::ifstream in(file, std::ios::binary);
  if (!in) return spaces;
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  if (text.compare(0, 13, "ISO-10303-21;") != 0) return spaces;
  // IfcSpace(GlobalId, OwnerHistory, Name, Description, ObjectType, ObjectPlacement,
  //          Representation, LongName, CompositionType, InteriorOrExteriorSpace, ...)
  for (std::size_t at = text.find("IFCSPACE("); at != std::string::npos; at = text.find("IFCSPACE(", at + 9)) {
    const std::vector<std::string> args = arguments(text, at + 8);
    const std::string guid = stringArg(args, 0);
    if (guid.empty()) continue;
    IfcSpace s;
    s.name = stringArg(args, 2);
    s.long_name = stringArg(args, 7);
    s.external = args.size() > 9 && args[9] == ".EXTERNAL.";
    spaces[guid] = s;
  }
  return spaces;
}

}  // namespace emnav::assets
