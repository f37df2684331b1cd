// The message of the emnav::Error a call throws, for tests that check what a bad input is told
// ("(no error)" when the call returns).
#pragma once

#include "assets/core/error.h"

#include <functional>
#include <string>

namespace emnav::test {

inline std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace emnav::test
