#include "agent/train/process_group.h"

#include "agent/model/torch_errors.h"

#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>

namespace emnav::agent {

struct ProcessGroup::Impl {
  c10::intrusive_ptr<c10d::Store> store;
  c10::intrusive_ptr<c10d::ProcessGroupGloo> gloo;
  std::int64_t gathers = 0;  // names each gather's keys; the same on every process
};

namespace {

std::string where(const JobEnvironment& env) {
  return "training job (rank " + std::to_string(env.rank) + " of " + std::to_string(env.world_size) + ", " +
         env.master_addr + ":" + std::to_string(env.master_port) + ")";
}

}  // namespace

ProcessGroup::ProcessGroup(const JobEnvironment& env, std::chrono::seconds timeout)
    : impl_(std::make_unique<Impl>()), rank_(env.rank), size_(env.world_size) {
  const std::string w = where(env);
  guarded(w, [&] {
    c10d::TCPStoreOptions o;
    o.port = std::uint16_t(env.master_port);
    o.isServer = env.rank == 0;
    o.numWorkers = std::size_t(env.world_size);
    o.timeout = timeout;
    impl_->store = c10::make_intrusive<c10d::TCPStore>(env.master_addr, o);
    auto options = c10d::ProcessGroupGloo::Options::create(timeout);
    options->devices.push_back(env.interface.empty() ? c10d::ProcessGroupGloo::createDefaultDevice()
                                                     : c10d::ProcessGroupGloo::createDeviceForInterface(env.interface));
    impl_->gloo = c10::make_intrusive<c10d::ProcessGroupGloo>(impl_->store, env.rank, env.world_size, options);
    return 0;
  });
}

ProcessGroup::~ProcessGroup() = default;

void ProcessGroup::allreduceSum(std::vector<torch::Tensor>& tensors) {
  if (tensors.empty()) return;
  guarded("training job: allreduce", [&] {
    // One flat buffer: one collective per step instead of one per parameter.
    auto flat = torch::cat([&] {
      std::vector<torch::Tensor> parts;
      for (const auto& t : tensors) parts.push_back(t.reshape(-1));
      return parts;
    }());
    std::vector<torch::Tensor> bufs{flat};
    impl_->gloo->allreduce(bufs)->wait();
    std::int64_t at = 0;
    for (auto& t : tensors) {
      t.copy_(flat.narrow(0, at, t.numel()).view_as(t));
      at += t.numel();
    }
    return 0;
  });
}

std::vector<std::string> ProcessGroup::allgatherStrings(const std::string& mine) {
  const std::string prefix = "emnav/gather/" + std::to_string(impl_->gathers++) + "/";
  return guarded("training job: gather", [&] {
    impl_->store->set(prefix + std::to_string(rank_), std::vector<std::uint8_t>(mine.begin(), mine.end()));
    std::vector<std::string> out;
    for (int r = 0; r < size_; ++r) {
      const auto v = impl_->store->get(prefix + std::to_string(r));
      out.emplace_back(v.begin(), v.end());
    }
    barrier();  // everyone has read every key: each removes its own
    impl_->store->deleteKey(prefix + std::to_string(rank_));
    return out;
  });
}

void ProcessGroup::barrier() {
  guarded("training job: barrier", [&] {
    impl_->gloo->barrier()->wait();
    return 0;
  });
}

}  // namespace emnav::agent
