#include "agent/train/replicas.h"

#include "assets/core/check.h"

namespace emnav::agent {

void shareParameters(RcmModel& from, RcmModel& to) {
  torch::NoGradGuard no_grad;
  auto src = from->named_parameters();
  for (auto& p : to->named_parameters()) {
    const torch::Tensor* s = src.find(p.key());
    EMNAV_CHECK(s && s->sizes() == p.value().sizes(), "shareParameters: another model configuration (" + p.key() + ")");
    if (p.value().data_ptr() != s->data_ptr()) p.value().set_data(s->detach());
  }
}

}  // namespace emnav::agent
