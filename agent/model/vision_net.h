// The view CNN (torch module) that replaces the paper's ImageNet ResNet: no weights can be
// downloaded, so emnav pre-trains it on its own renders with labels the renderer gives for
// free (vision_features.h). The trunk maps one RGB view to a feature vector; the four heads
// exist only for pre-training. The same module runs inside the policy for --finetune-vision.
#pragma once

#include "agent/formats/vision_config.h"

#include <torch/torch.h>

namespace emnav::agent {

struct VisionOutput {
  torch::Tensor features;          // [N, feature_dim]
  torch::Tensor room_logits;       // [N, num_room_types]
  torch::Tensor object_logits;     // [N, num_categories] (multi-label, sigmoid)
  torch::Tensor view_room_logits;  // [N, num_room_types] room types seen (multi-label, sigmoid)
  torch::Tensor depth;             // [N, depth_rows * depth_cols] coarse log-depth
};

class VisionNetImpl : public torch::nn::Module {
 public:
  explicit VisionNetImpl(const VisionNetConfig& config);
  const VisionNetConfig& config() const { return config_; }
  // images: [N, 3, height, width] float in [0, 1]. The feature the agent sees.
  torch::Tensor features(const torch::Tensor& images);
  // Trunk and heads, for pre-training.
  VisionOutput forward(const torch::Tensor& images);
  // uint8 HWC views ([N, H, W, 3], as rendered) to the float NCHW input of features().
  static torch::Tensor toInput(const torch::Tensor& bytes_nhwc);

 private:
  VisionNetConfig config_;
  // implementation's layers (vision_net.cpp)
  torch::nn::Sequential trunk_{nullptr};
  torch::nn::Linear project_{nullptr}, room_head_{nullptr}, object_head_{nullptr}, depth_head_{nullptr},
      view_room_head_{nullptr};
};
TORCH_MODULE(VisionNet);

// torch archive holding the config JSON and the parameters; throws emnav::Error naming the file.
void saveVisionNet(VisionNet& net, const std::filesystem::path& path);
VisionNet loadVisionNet(const std::filesystem::path& path);

}  // namespace emnav::agent
