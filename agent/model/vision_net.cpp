#include "agent/model/vision_net.h"

#include "agent/formats/checkpoint_file.h"
#include "assets/core/atomic_file.h"
#include "assets/core/error.h"

#include <filesystem>
#include <sstream>

namespace emnav::agent {

namespace {

constexpr int kChannels[] = {16, 32, 64, 128};

// Output size of a 3x3, stride-2, padding-1 convolution.
int halved(int n) { return (n - 1) / 2 + 1; }

}  // namespace

// Four stride-2 3x3 conv + BN + ReLU layers (64x48 -> 4x3 cells of 128 channels, ~3 M
// multiply-adds per view), flattened so the projection keeps where things are in the view
// (the depth head and the agent's attention both care), then a linear projection + ReLU.
VisionNetImpl::VisionNetImpl(const VisionNetConfig& config) : config_(config) {
  if (config_.width < 16 || config_.height < 16 || config_.feature_dim <= 0 || config_.depth_rows <= 0 ||
      config_.depth_cols <= 0)
    throw Error("vision net", "bad config " + toJson(config_).dump());
  trunk_ = torch::nn::Sequential();
  int in = 3, w = config_.width, h = config_.height;
  for (int c : kChannels) {
    trunk_->push_back(torch::nn::Conv2d(torch::nn::Conv2dOptions(in, c, 3).stride(2).padding(1).bias(false)));
    trunk_->push_back(torch::nn::BatchNorm2d(c));
    trunk_->push_back(torch::nn::ReLU());
    in = c;
    w = halved(w);
    h = halved(h);
  }
  register_module("trunk", trunk_);
  project_ = register_module("project", torch::nn::Linear(in * w * h, config_.feature_dim));
  // Heads of size >= 1 so that an untrained config (no label names yet) still builds.
  room_head_ =
      register_module("room_head", torch::nn::Linear(config_.feature_dim, std::max(1, config_.num_room_types)));
  object_head_ =
      register_module("object_head", torch::nn::Linear(config_.feature_dim, std::max(1, config_.num_categories)));
  depth_head_ =
      register_module("depth_head", torch::nn::Linear(config_.feature_dim, config_.depth_rows * config_.depth_cols));
  // Registered last so that the other layers start from the same draws as without it.
  view_room_head_ =
      register_module("view_room_head", torch::nn::Linear(config_.feature_dim, std::max(1, config_.num_room_types)));
}

torch::Tensor VisionNetImpl::features(const torch::Tensor& images) {
  TORCH_CHECK(
      images.dim() == 4 && images.size(1) == 3 && images.size(2) == config_.height && images.size(3) == config_.width,
      "VisionNet expects [N, 3, ", config_.height, ", ", config_.width, "], got ", images.sizes());
  return torch::relu(project_->forward(trunk_->forward(images).flatten(1)));
}

VisionOutput VisionNetImpl::forward(const torch::Tensor& images) {
  VisionOutput out;
  out.features = features(images);
  out.room_logits = room_head_->forward(out.features);
  out.object_logits = object_head_->forward(out.features);
  out.depth = depth_head_->forward(out.features);
  out.view_room_logits = view_room_head_->forward(out.features);
  return out;
}

torch::Tensor VisionNetImpl::toInput(const torch::Tensor& bytes_nhwc) {
  TORCH_CHECK(bytes_nhwc.dim() == 4 && bytes_nhwc.size(3) == 3, "toInput expects [N, H, W, 3] bytes, got ",
              bytes_nhwc.sizes());
  return bytes_nhwc.permute({0, 3, 1, 2}).to(torch::kFloat32).div_(255.0f).contiguous();
}

void saveVisionNet(VisionNet& net, const std::filesystem::path& path) {
  try {
    torch::serialize::OutputArchive archive;
    archive.write("emnav_vision_config", c10::IValue(toJson(net->config()).dump()));
    net->save(archive);
    std::ostringstream bytes;
    archive.save_to(bytes);
    writeFileAtomic(path, sealTorchArchive(bytes.str()));  // a reader never sees half a model
  } catch (const c10::Error& e) {
    throw Error(path.string(), std::string("cannot write vision model: ") + e.what_without_backtrace());
  } catch (const std::filesystem::filesystem_error& e) {
    throw Error(path.string(), std::string("cannot write vision model: ") + e.what());
  }
}

VisionNet loadVisionNet(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw Error(path.string(), "no such file (vision model)");
  checkTorchArchive(path, "vision model");
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(path.string());
  } catch (const c10::Error& e) {
    throw Error(path.string(), std::string("not a torch archive: ") + e.what_without_backtrace());
  } catch (const std::exception& e) {  // torch::jit::ErrorReport (a damaged entry name), ...
    throw Error(path.string(), std::string("not a torch archive: ") + e.what());
  }
  c10::IValue config;
  if (!archive.try_read("emnav_vision_config", config) || !config.isString())
    throw Error(path.string(), "not an emnav vision model (no config entry)");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(config.toStringRef());
  } catch (const nlohmann::json::exception& e) {
    throw Error(path.string(), std::string("config entry: ") + e.what());
  }
  VisionNet net(visionNetConfigFromJson(j, path.string() + ": config"));
  try {
    net->load(archive);
  } catch (const c10::Error& e) {
    throw Error(path.string(), std::string("parameters do not match the config: ") + e.what_without_backtrace());
  }
  net->eval();
  return net;
}

}  // namespace emnav::agent
