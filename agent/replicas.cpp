#include "agent/replicas.h"

namespace emnav::agent {

void copyParameters(RcmModel& from, RcmModel& to) {
  torch::NoGradGuard no_grad;
  auto src = from->named_parameters();
  for (auto& p : to->named_parameters()) p.value().copy_(src[p.key()]);
}

void averageGradients(RcmModel& master, const std::vector<RcmModel*>& replicas) {
  auto params = master->parameters();
  for (RcmModel* r : replicas) {
    auto other = (*r)->parameters();
    for (std::size_t i = 0; i < params.size(); ++i) {
      const auto& g = other[i].grad();
      if (!g.defined()) continue;
      auto& mg = params[i].mutable_grad();
      if (mg.defined())
        mg.add_(g);
      else
        mg = g.clone();
    }
  }
  const double n = double(1 + replicas.size());
  for (auto& p : params)
    if (p.grad().defined()) p.mutable_grad().div_(n);
}

}  // namespace emnav::agent
