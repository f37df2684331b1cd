#include "agent/train/adam_update.h"

#include "agent/train/adam_kernel.h"

#include <cmath>
#include <stdexcept>

namespace emnav::agent {

namespace {

float* floats(const torch::Tensor& t, const char* what) {
  if (t.scalar_type() != torch::kFloat || !t.is_contiguous())
    throw std::invalid_argument(std::string("AdamUpdate: ") + what + " is not contiguous float");
  return t.data_ptr<float>();
}

}  // namespace

AdamUpdate::AdamUpdate(torch::optim::Adam& adam, const std::vector<std::vector<torch::Tensor>>& replicas,
                       double max_grad_norm, int parts)
    : part_sums_(std::size_t(std::max(parts, 1)), 0.0), terms_(int(1 + replicas.size())), max_norm_(max_grad_norm) {
  torch::NoGradGuard no_grad;
  std::size_t index = 0;  // over every group's parameters
  std::vector<std::int64_t> numels;
  for (auto& group : adam.param_groups()) {
    const auto& o = static_cast<const torch::optim::AdamOptions&>(group.options());
    if (o.amsgrad()) throw std::invalid_argument("AdamUpdate: amsgrad is not supported");
    for (auto& p : group.params()) {
      const std::size_t i = index++;
      std::vector<const float*> others;
      for (const auto& r : replicas) {
        if (i >= r.size()) throw std::invalid_argument("AdamUpdate: a replica has fewer parameters");
        const auto& g = r[i].grad();
        if (g.defined()) others.push_back(floats(g, "a replica's gradient"));
      }
      const bool own = p.grad().defined();
      if (!own && others.empty()) continue;  // no gradient anywhere: Adam skips it
      if (!own) p.mutable_grad() = torch::empty_like(p);
      // Adam's state, as torch::optim::Adam::step() makes and keys it.
      auto& slot = adam.state()[c10::guts::to_string(p.unsafeGetTensorImpl())];
      if (!slot) {
        auto s = std::make_unique<torch::optim::AdamParamState>();
        s->step(0);
        s->exp_avg(torch::zeros_like(p, torch::MemoryFormat::Preserve));
        s->exp_avg_sq(torch::zeros_like(p, torch::MemoryFormat::Preserve));
        slot = std::move(s);
      }
      auto& state = static_cast<torch::optim::AdamParamState&>(*slot);
      state.step(state.step() + 1);
      const auto [beta1, beta2] = o.betas();
      Param t;
      t.param = floats(p, "a parameter");
      t.grad = floats(p.grad(), "a gradient");
      t.replica_grads = std::move(others);
      t.grad_counts = own;
      t.exp_avg = floats(state.exp_avg(), "exp_avg");
      t.exp_avg_sq = floats(state.exp_avg_sq(), "exp_avg_sq");
      t.step_size = o.lr() / (1 - std::pow(beta1, double(state.step())));
      t.bias_correction2_sqrt = std::sqrt(1 - std::pow(beta2, double(state.step())));
      t.beta1 = beta1, t.beta2 = beta2, t.eps = o.eps(), t.weight_decay = o.weight_decay();
      params_.push_back(std::move(t));
      numels.push_back(p.numel());
    }
  }
  for (const auto& r : replicas)
    if (r.size() != index) throw std::invalid_argument("AdamUpdate: a replica has more parameters");
  // Equal parts of the parameters' concatenated elements, cut at multiples of 64.
  std::int64_t total = 0;
  for (const auto n : numels) total += n;
  const std::int64_t P = std::int64_t(part_sums_.size());
  std::vector<std::int64_t> bound(std::size_t(P + 1), total);
  for (std::int64_t k = 0; k < P; ++k) bound[std::size_t(k)] = std::min(total, (k * total / P + 63) / 64 * 64);
  bound[0] = 0;
  slices_.assign(std::size_t(P), {});
  std::int64_t offset = 0;
  for (std::size_t t = 0; t < numels.size(); ++t) {
    for (std::size_t k = 0; k < std::size_t(P); ++k) {
      const std::int64_t begin = std::max(offset, bound[k]), end = std::min(offset + numels[t], bound[k + 1]);
      if (begin < end) slices_[k].push_back({t, begin - offset, end - offset});
    }
    offset += numels[t];
  }
}

void AdamUpdate::reduce(int part) {
  double sum = 0;
  for (const Slice& s : slices_[std::size_t(part)]) {
    const Param& t = params_[s.t];
    float* g = t.grad;
    if (terms_ > 1) {
      // The mean over the learner and its replicas: the defined terms' sum, in their order,
      // divided by the count of all of them.
      const float n = float(terms_);
      if (!t.grad_counts)
        for (std::int64_t i = s.begin; i < s.end; ++i) g[i] = 0.0f;
      for (const float* r : t.replica_grads)
        for (std::int64_t i = s.begin; i < s.end; ++i) g[i] += r[i];
      for (std::int64_t i = s.begin; i < s.end; ++i) g[i] /= n;
    }
    double part_sum = 0;
    for (std::int64_t i = s.begin; i < s.end; ++i) part_sum += double(g[i]) * double(g[i]);
    sum += part_sum;
  }
  part_sums_[std::size_t(part)] = sum;
}

double AdamUpdate::gradNorm() const {
  double total = 0;
  for (const double s : part_sums_) total += s;  // in part order, whatever thread ran them
  return std::sqrt(total);
}

void AdamUpdate::apply(int part) {
  // clip_grad_norm_'s coefficient: max_norm / (norm + 1e-6), applied when below 1.
  const double coef = max_norm_ > 0 ? max_norm_ / (gradNorm() + 1e-6) : 1.0;
  const float c = coef < 1.0 ? float(coef) : 1.0f;
  for (const Slice& s : slices_[std::size_t(part)]) {
    const Param& t = params_[s.t];
    float *p = t.param, *g = t.grad, *m = t.exp_avg, *v = t.exp_avg_sq;
    const float b1 = float(t.beta1), b2 = float(t.beta2), one_b1 = float(1 - t.beta1), one_b2 = float(1 - t.beta2);
    const float eps = float(t.eps), wd = float(t.weight_decay), bc2 = float(t.bias_correction2_sqrt);
    const float step = float(-t.step_size);
    adamElements(p + s.begin, g + s.begin, m + s.begin, v + s.begin, s.end - s.begin, c, b1, b2, one_b1, one_b2, eps,
                 wd, bc2, step);
  }
}

void AdamUpdate::run() {
  for (int p = 0; p < parts(); ++p) reduce(p);
  for (int p = 0; p < parts(); ++p) apply(p);
}

}  // namespace emnav::agent
