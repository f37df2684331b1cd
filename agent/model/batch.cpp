#include "agent/model/batch.h"

#include "agent/formats/vocabulary.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <stdexcept>

namespace emnav::agent {

TextBatch collateText(const std::vector<const Episode*>& episodes) {
  const int64_t B = int64_t(episodes.size());
  int64_t L = 1;
  for (const auto* e : episodes) L = std::max<int64_t>(L, int64_t(e->tokens.size()));
  TextBatch t;
  t.tokens = torch::zeros({B, L}, torch::kLong);
  t.lengths = torch::empty({B}, torch::kLong);
  t.tasks = torch::empty({B}, torch::kLong);
  t.houses = torch::empty({B}, torch::kLong);
  auto tok = t.tokens.accessor<int64_t, 2>();
  for (int64_t b = 0; b < B; ++b) {
    const auto& e = *episodes[b];
    for (size_t i = 0; i < e.tokens.size(); ++i) tok[b][i] = e.tokens[i];
    if (e.tokens.empty()) tok[b][0] = Vocabulary::kUnk;
    t.lengths[b] = std::max<int64_t>(1, int64_t(e.tokens.size()));
    t.tasks[b] = int64_t(e.task);
    t.houses[b] = int64_t(e.house);
  }
  return t;
}

namespace {

void collateImages(const std::vector<const Observation*>& obs, int64_t K, ObservationBatch& r) {
  const int64_t B = int64_t(obs.size());
  std::vector<const Observation*> distinct;
  std::map<const std::uint8_t*, int64_t> row_of;
  r.image_rows = torch::empty({B}, torch::kLong);
  r.candidate_views = torch::full({B, K}, -1, torch::kLong);
  int64_t* rows = r.image_rows.data_ptr<int64_t>();
  int64_t* cv = r.candidate_views.data_ptr<int64_t>();
  int W = 0, H = 0;
  for (int64_t b = 0; b < B; ++b) {
    const Observation* o = obs[b];
    if (!o) continue;
    if (!o->images || o->image_width <= 0 || o->image_height <= 0)
      throw std::invalid_argument("observation at '" + o->viewpoint +
                                  "': no view images (finetune_vision needs GraphTaskSet::images)");
    if (o->candidate_views.size() != size_t(o->num_candidates))
      throw std::invalid_argument("observation at '" + o->viewpoint + "': candidate_views size differs from K");
    if (distinct.empty()) W = o->image_width, H = o->image_height;
    if (o->image_width != W || o->image_height != H)
      throw std::invalid_argument("observation at '" + o->viewpoint + "': view images of different sizes");
    auto [it, fresh] = row_of.emplace(o->images.get(), int64_t(distinct.size()));
    if (fresh) distinct.push_back(o);
    rows[b] = it->second;
    for (int k = 0; k < o->num_candidates; ++k) {
      const int v = o->candidate_views[k];
      if (v < 0 || v >= kNumViews)
        throw std::invalid_argument("observation at '" + o->viewpoint + "': candidate view out of range");
      cv[b * K + k] = v;
    }
  }
  const int64_t U = int64_t(distinct.size());
  for (int64_t b = 0; b < B; ++b)
    if (!obs[b]) rows[b] = U;
  const size_t bytes = size_t(kNumViews) * H * W * 3;
  r.images = torch::empty({U, kNumViews, H, W, 3}, torch::kUInt8);
  std::uint8_t* dst = r.images.data_ptr<std::uint8_t>();
  for (int64_t u = 0; u < U; ++u) std::memcpy(dst + u * bytes, distinct[u]->images.get(), bytes);
}

}  // namespace

ObservationBatch collateObservations(const std::vector<const Observation*>& obs, int F, bool with_images) {
  const int64_t B = int64_t(obs.size());
  int64_t K = 1;
  for (const auto* o : obs)
    if (o) K = std::max<int64_t>(K, o->num_candidates);
  ObservationBatch r;
  r.views = torch::empty({B, kNumViews, F});  // every row written below: copied, or zero when finished
  r.candidates = torch::zeros({B, K, F});
  r.mask = torch::zeros({B, K}, torch::kBool);
  r.teacher = torch::full({B}, -1, torch::kLong);
  float* views = r.views.data_ptr<float>();
  float* cands = r.candidates.data_ptr<float>();
  bool* mask = r.mask.data_ptr<bool>();
  int64_t* teacher = r.teacher.data_ptr<int64_t>();
  for (int64_t b = 0; b < B; ++b) {
    const Observation* o = obs[b];
    if (!o) {
      std::memset(views + b * kNumViews * F, 0, sizeof(float) * kNumViews * F);
      mask[b * K] = true;
      continue;
    }
    if (o->feature_dim != F || !o->views || o->num_candidates < 1 ||
        o->candidates.size() != size_t(o->num_candidates) * F ||
        (!o->navigable.empty() && o->navigable.size() != size_t(o->num_candidates)))
      throw std::invalid_argument("observation at '" + o->viewpoint + "': inconsistent feature or candidate sizes");
    std::memcpy(views + b * kNumViews * F, o->views.get(), sizeof(float) * kNumViews * F);
    std::memcpy(cands + b * K * F, o->candidates.data(), sizeof(float) * o->candidates.size());
    for (int k = 0; k < o->num_candidates; ++k) mask[b * K + k] = o->navigable.empty() || o->navigable[k];
    mask[b * K] = true;  // stop is always allowed
    teacher[b] = o->teacher_action;
  }
  if (with_images) collateImages(obs, K, r);
  return r;
}

}  // namespace emnav::agent
