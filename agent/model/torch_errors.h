// LibTorch reports a damaged archive, a wrong record, a peer that is gone, a timeout or a
// refused connection as c10::Error or another std::exception (torch::jit::ErrorReport, c10d's
// std::runtime_error), with a backtrace or a TorchScript excerpt: guarded() turns them into
// emnav::Error, `what`: `prefix` and the message's first line.
#pragma once

#include "assets/core/error.h"

#include <c10/util/Exception.h>

#include <string>

namespace emnav::agent {

inline std::string firstLine(const std::string& m) { return m.substr(0, m.find('\n')); }

template <class F>
auto guarded(const std::string& what, F f, const std::string& prefix = "") {
  try {
    return f();
  } catch (const Error&) {
    throw;
  } catch (const c10::Error& e) {
    throw Error(what, prefix + firstLine(e.what_without_backtrace()));
  } catch (const std::exception& e) {
    throw Error(what, prefix + firstLine(e.what()));
  }
}

}  // namespace emnav::agent
