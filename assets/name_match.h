// Matching the names people give things (rooms, furniture) to emnav's types, in English and
// German: case, digits and punctuation are ignored ("Master Bedroom 2", "Waschbecken-1"),
// and a type matches by the whole name, else by a word or up to four adjacent words, else by the
// end of a word (German compounds: "Kinderschlafzimmer" -> "schlafzimmer"; Chinese "主卧室" ->
// "卧室"), the longest ending of at least 3 bytes first.
#pragma once

#include <string>
#include <vector>

namespace emnav::assets {

// Lower case for ASCII, Latin-1 capitals (UTF-8 Ä É Ñ ...) and Cyrillic capitals; digits and
// punctuation other than '-' become single spaces (other scripts, such as Chinese, have no case
// and are kept).
std::string foldName(const std::string& s);

// The index of the row whose names match `name` as above, or -1. `names_of(i)` gives row i's
// lower-case names.
int matchName(const std::string& name, std::size_t rows, const std::vector<const char*>& (*names_of)(std::size_t));

}  // namespace emnav::assets
