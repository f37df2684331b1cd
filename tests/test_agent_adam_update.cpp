// The fused optimiser step (agent/train/adam_update.h) against what it replaced, torch's
// clip_grad_norm_ and optim::Adam, on the same state; and the worker threads that run it.
#include "agent/train/adam_update.h"
#include "agent/train/worker_threads.h"

#include <gtest/gtest.h>

#include <atomic>
#include <set>
#include <stdexcept>
#include <thread>

using namespace emnav::agent;

namespace {

std::vector<torch::Tensor> params(int seed) {
  torch::manual_seed(seed);
  std::vector<torch::Tensor> out;
  for (const std::int64_t n : {1000, 37, 3 * 4096, 65}) out.push_back(torch::randn({n}).requires_grad_());
  return out;
}

void setGrads(std::vector<torch::Tensor>& ps, int seed, double scale) {
  torch::manual_seed(seed);
  for (auto& p : ps) p.mutable_grad() = torch::randn_like(p) * scale;
}

double maxDiff(const std::vector<torch::Tensor>& a, const std::vector<torch::Tensor>& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, (a[i] - b[i]).abs().max().item<double>());
  return d;
}

torch::optim::AdamOptions options(double weight_decay) {
  return torch::optim::AdamOptions(1e-2).betas({0.8, 0.99}).eps(1e-6).weight_decay(weight_decay);
}

}  // namespace

TEST(AdamUpdate, EqualsTorchClippingAndAdamOnTheirState) {
  for (const double weight_decay : {0.0, 0.05})
    for (const double max_norm : {0.0, 1.0, 1e6})  // off, clipping every step, never clipping
      for (const int parts : {1, 3}) {
        auto want = params(1), got = params(1);
        torch::optim::Adam ref(want, options(weight_decay)), fused(got, options(weight_decay));
        for (int step = 0; step < 5; ++step) {
          setGrads(want, 10 + step, 0.1 * (step + 1)), setGrads(got, 10 + step, 0.1 * (step + 1));
          if (max_norm > 0) torch::nn::utils::clip_grad_norm_(want, max_norm);
          ref.step();
          AdamUpdate update(fused, {}, max_norm, parts);
          if (parts == 1) {
            update.run();
          } else {
            for (int p = parts - 1; p >= 0; --p) update.reduce(p);  // any order
            for (int p = 0; p < parts; ++p) update.apply(p);
          }
        }
        SCOPED_TRACE(testing::Message() << "weight decay " << weight_decay << ", max norm " << max_norm << ", " << parts
                                        << " parts");
        EXPECT_LT(maxDiff(got, want), 1e-6);
        std::vector<torch::Tensor> gw, gg;
        for (std::size_t i = 0; i < got.size(); ++i) gw.push_back(want[i].grad()), gg.push_back(got[i].grad());
        EXPECT_LT(maxDiff(gg, gw), 1e-6);  // clipped in place, as clip_grad_norm_ leaves them
        // The state is torch's own: torch's next step from it is the fused path's next step.
        setGrads(want, 99, 0.3), setGrads(got, 99, 0.3);
        ref.step(), fused.step();
        EXPECT_LT(maxDiff(got, want), 1e-6);
        const auto& s = static_cast<torch::optim::AdamParamState&>(
            *fused.state().at(c10::guts::to_string(got[0].unsafeGetTensorImpl())));
        EXPECT_EQ(s.step(), 6);
        EXPECT_GT(maxDiff(got, params(1)), 1e-3);  // it did move
      }
}

TEST(AdamUpdate, AveragesReplicasAndSkipsWhatNoneReached) {
  auto master = params(1), replica = params(2), want = params(1);
  setGrads(master, 3, 1.0), setGrads(replica, 4, 1.0);
  master[1].mutable_grad() = torch::Tensor();  // only the replica reached it
  master[2].mutable_grad() = torch::Tensor();  // nobody did
  replica[2].mutable_grad() = torch::Tensor();
  replica[3].mutable_grad() = torch::Tensor();  // only the master did
  std::vector<torch::Tensor> mean;
  for (std::size_t i = 0; i < 4; ++i) {
    torch::Tensor sum = torch::zeros_like(master[i]);
    if (master[i].grad().defined()) sum += master[i].grad();
    if (replica[i].grad().defined()) sum += replica[i].grad();
    mean.push_back(sum / 2);
  }
  torch::optim::Adam adam(master, options(0));
  AdamUpdate update(adam, {replica}, 0.0, 2);
  update.run();
  EXPECT_FALSE(master[2].grad().defined());
  EXPECT_TRUE(torch::equal(master[2], want[2]));  // no gradient, no step, no state
  EXPECT_EQ(adam.state().count(c10::guts::to_string(master[2].unsafeGetTensorImpl())), 0u);
  double norm = 0;
  for (const std::size_t i : {0, 1, 3}) {
    EXPECT_TRUE(torch::allclose(master[i].grad(), mean[i], 1e-6, 1e-7)) << i;
    EXPECT_GT((master[i] - want[i]).abs().min().item<double>(), 0.0) << i;  // every element moved
    norm += mean[i].pow(2).sum().item<double>();
  }
  EXPECT_NEAR(update.gradNorm(), std::sqrt(norm), 1e-4 * std::sqrt(norm));

  std::vector<torch::Tensor> short_list(replica.begin(), replica.begin() + 2);
  EXPECT_THROW(AdamUpdate(adam, {short_list}, 0.0, 1), std::invalid_argument);
  torch::optim::Adam ams(master, options(0).amsgrad(true));
  EXPECT_THROW(AdamUpdate(ams, {}, 0.0, 1), std::invalid_argument);
}

TEST(AdamUpdate, PartsCoverEveryElementOnce) {
  // Any part count, even more than the elements of a tensor or 64-element blocks, gives the
  // serial result (the norm's parts are added in order, so at most its last bit differs).
  auto want = params(5);
  setGrads(want, 6, 1.0);
  torch::optim::Adam a(want, options(0.01));
  AdamUpdate(a, {}, 2.0, 1).run();
  for (const int parts : {2, 7, 64, 500}) {
    auto got = params(5);
    setGrads(got, 6, 1.0);
    torch::optim::Adam b(got, options(0.01));
    AdamUpdate(b, {}, 2.0, parts).run();
    EXPECT_LT(maxDiff(got, want), 1e-7) << parts;
  }
}

TEST(WorkerThreads, RunsEachTaskOnItsOwnLastingThread) {
  WorkerThreads threads(3, 1);
  EXPECT_EQ(threads.size(), 3);
  std::vector<std::thread::id> first(3), second(3);
  threads.run(3, [&](int w) { first[std::size_t(w)] = std::this_thread::get_id(); });
  threads.run(3, [&](int w) { second[std::size_t(w)] = std::this_thread::get_id(); });
  EXPECT_EQ(first[0], std::this_thread::get_id());  // task 0 on the caller
  EXPECT_EQ(std::set<std::thread::id>(first.begin(), first.end()).size(), 3u);
  EXPECT_EQ(first, second);  // the same threads every time

  std::atomic<int> ran{0};
  threads.run(2, [&](int w) { ran += 1 << w; });  // fewer tasks than threads
  EXPECT_EQ(ran.load(), 3);
  // More tasks than threads is a bug in the caller: an EMNAV_CHECK (exit 3), not bad input.
  EXPECT_EXIT(threads.run(4, [](int) {}), ::testing::ExitedWithCode(3), "more tasks than threads");

  // Every task ends before the first task's (by index) exception is rethrown; the threads
  // stay usable.
  std::atomic<int> ended{0};
  try {
    threads.run(3, [&](int w) {
      ++ended;
      if (w >= 1) throw std::runtime_error("task " + std::to_string(w));
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "task 1");
  }
  EXPECT_EQ(ended.load(), 3);
  ran = 0;
  threads.run(3, [&](int w) { ran += 1 << w; });
  EXPECT_EQ(ran.load(), 7);
}
