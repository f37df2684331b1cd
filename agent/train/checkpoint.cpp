#include "agent/train/checkpoint.h"

#include "agent/formats/checkpoint_file.h"
#include "agent/model/torch_errors.h"
#include "assets/core/atomic_file.h"
#include "assets/core/error.h"

#include <ATen/CPUGeneratorImpl.h>

#include <sstream>

namespace emnav::agent {
namespace {

const char* kStringKeys = "meta_keys";

torch::Tensor torchRngState() {
  auto gen = at::detail::getDefaultCPUGenerator();
  std::lock_guard<std::mutex> lock(gen.mutex());
  return gen.get_state();
}

void setTorchRngState(const torch::Tensor& state) {
  auto gen = at::detail::getDefaultCPUGenerator();
  std::lock_guard<std::mutex> lock(gen.mutex());
  gen.set_state(state);
}

// The archive, its container checked first (checkpoint_file.h).
void openArchive(torch::serialize::InputArchive& in, const std::filesystem::path& path) {
  checkTorchArchive(path, "checkpoint");
  // torch::jit::ErrorReport for a damaged entry name, c10::Error for the rest.
  guarded(
      path.string(), [&] { in.load_from(path.string()); }, "cannot read checkpoint: ");
}

CheckpointMeta readModel(torch::serialize::InputArchive& in, RcmModel& model, const std::string& file) {
  torch::NoGradGuard no_grad;
  for (auto& p : model->named_parameters()) {
    torch::Tensor t;
    if (!in.try_read("model/" + p.key(), t))
      throw Error(file, "checkpoint has no parameter '" + p.key() + "' (different model configuration?)");
    if (!t.sizes().equals(p.value().sizes()))
      throw Error(file, "parameter '" + p.key() + "' has a different shape in the checkpoint");
    p.value().copy_(t);
  }
  CheckpointMeta meta;
  c10::IValue v;
  in.read("iteration", v);
  meta.iteration = v.toInt();
  in.read(kStringKeys, v);
  for (const auto& key : v.toListRef()) {
    c10::IValue s;
    in.read("meta/" + key.toStringRef(), s);
    meta.strings[key.toStringRef()] = s.toStringRef();
  }
  return meta;
}

}  // namespace

void saveCheckpoint(const std::filesystem::path& path, RcmModel& model, torch::optim::Optimizer& optimizer,
                    const CheckpointMeta& meta) {
  torch::serialize::OutputArchive out;
  for (const auto& p : model->named_parameters()) out.write("model/" + p.key(), p.value());
  torch::serialize::OutputArchive opt;
  optimizer.save(opt);
  out.write("optimizer", opt);
  out.write("torch_rng", torchRngState());
  out.write("iteration", c10::IValue(meta.iteration));
  c10::List<std::string> keys;
  for (const auto& [k, s] : meta.strings) {
    keys.push_back(k);
    out.write("meta/" + k, c10::IValue(s));
  }
  out.write(kStringKeys, c10::IValue(keys));
  std::ostringstream bytes;
  out.save_to(bytes);
  writeFileAtomic(path, sealTorchArchive(bytes.str()));
}

CheckpointMeta loadCheckpoint(const std::filesystem::path& path, RcmModel& model, torch::optim::Optimizer& optimizer) {
  torch::serialize::InputArchive in;
  openArchive(in, path);
  return guarded(
      path.string(),
      [&] {
        auto meta = readModel(in, model, path.string());
        torch::serialize::InputArchive opt;
        in.read("optimizer", opt);
        optimizer.load(opt);
        torch::Tensor rng;
        in.read("torch_rng", rng);
        setTorchRngState(rng);
        return meta;
      },
      "not an emnav checkpoint: ");
}

CheckpointMeta loadCheckpointParameters(const std::filesystem::path& path, RcmModel& model) {
  torch::serialize::InputArchive in;
  openArchive(in, path);
  return guarded(
      path.string(), [&] { return readModel(in, model, path.string()); }, "not an emnav checkpoint: ");
}

}  // namespace emnav::agent
