// The learner's optimiser step, fused: the data-parallel replicas' gradients averaged into the
// learner's, clipped by their global L2 norm, and Adam's update, in two passes over the
// parameters instead of about a dozen LibTorch ops a tensor (torch's clip_grad_norm_ and
// optim::Adam). It keeps torch::optim::Adam's arithmetic and its state (step, exp_avg,
// exp_avg_sq), so the optimiser's save and load, and the checkpoints, are unchanged. Each pass
// splits the elements into equal parts, so that the workers' threads run it together.
#pragma once

#include <torch/torch.h>

#include <vector>

namespace emnav::agent {

class AdamUpdate {
 public:
  // `params`: the optimiser's parameters, in its groups' order; `replicas`: other lists of
  // tensors of the same shapes whose gradients are averaged in (an undefined one counts as
  // zero; a parameter no list has a gradient for keeps none, and Adam skips it). Makes the
  // missing gradient and Adam state tensors and counts the step, so run it on one thread.
  // `max_grad_norm` <= 0: no clipping. amsgrad is not supported (std::invalid_argument).
  AdamUpdate(torch::optim::Adam& adam, const std::vector<std::vector<torch::Tensor>>& replicas, double max_grad_norm,
             int parts);

  // Pass 1 of part p: the mean gradient of its elements, and their squares' sum.
  void reduce(int part);
  // Pass 2 of part p, after every part's reduce(): scales its gradients as clip_grad_norm_
  // does, then updates its parameters and Adam's moments.
  void apply(int part);
  // Both passes of every part, on this thread.
  void run();

  int parts() const { return int(part_sums_.size()); }
  // The gradients' global norm before clipping (after every reduce()).
  double gradNorm() const;

 private:
  struct Param {  // one parameter's pointers, all contiguous float of `numel`
    float* param;
    float* grad;
    std::vector<const float*> replica_grads;  // the defined ones
    bool grad_counts;                         // the learner's own gradient is one of the terms
    float* exp_avg;
    float* exp_avg_sq;
    double step_size, bias_correction2_sqrt, beta1, beta2, eps, weight_decay;
  };
  struct Slice {  // elements [begin, end) of params_[t]
    std::size_t t;
    std::int64_t begin, end;
  };

  std::vector<Param> params_;
  std::vector<std::vector<Slice>> slices_;  // by part
  std::vector<double> part_sums_;
  int terms_;  // 1 + replicas
  double max_norm_;
};

}  // namespace emnav::agent
