// Damaged checkpoints (agent/train/checkpoint.h, agent/formats/checkpoint_file.h): a checkpoint cut short
// anywhere, or with any one byte changed, either loads to exactly the saved parameters (the byte
// was in the seal's own text, which nothing reads) or fails with emnav's one-line error naming
// the file, and every such failure is emnav's own check, before LibTorch's reader sees the file.
// Before the seal, a changed entry name reached LibTorch, which threw torch::jit::ErrorReport,
// no c10::Error, and the load escaped as a multi-line exception.
#include "agent/formats/checkpoint_file.h"
#include "agent/formats/config.h"
#include "agent/model/model.h"
#include "agent/train/checkpoint.h"
#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "assets/core/exit_codes.h"

#include <gtest/gtest.h>

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/lsan_interface.h>
#endif

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace fs = std::filesystem;
using emnav::Error;
using namespace emnav::agent;

namespace {

ModelConfig tinyConfig() {
  ModelConfig c;
  c.vocab_size = 12, c.feature_dim = 8, c.embedding_dim = 4, c.encoder_hidden = 4, c.decoder_hidden = 8;
  c.attention_dim = 4, c.classifier_hidden = 4, c.num_houses = 2;
  return c;
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::vector<float> flat(RcmModel& m) {
  std::vector<float> out;
  for (const auto& p : m->parameters()) {
    auto t = p.detach().contiguous();
    out.insert(out.end(), t.data_ptr<float>(), t.data_ptr<float>() + t.numel());
  }
  return out;
}

struct Saved {
  fs::path dir, file;
  std::string bytes;
  std::vector<float> parameters;
};

const Saved& saved() {
  static const Saved s = [] {
    Saved s;
    s.dir = fs::temp_directory_path() / ("emnav_checkpoint_file_" + std::to_string(::getpid()));
    fs::remove_all(s.dir);
    fs::create_directories(s.dir);
    s.file = s.dir / "good.pt";
    torch::manual_seed(1);
    RcmModel model(tinyConfig());
    torch::optim::Adam opt(model->parameters(), 1e-3);
    CheckpointMeta meta;
    meta.iteration = 42;
    meta.strings["sampler"] = "3 7";
    saveCheckpoint(s.file, model, opt, meta);
    s.bytes = readAll(s.file);
    s.parameters = flat(model);
    return s;
  }();
  return s;
}

// What loading `bytes` does: "ok" with the saved parameters, "changed" when it loaded other
// values, or the emnav::Error's message; `checked` tells whether emnav's own check refused it.
struct Outcome {
  std::string result;
  bool checked = false;
};

Outcome load(const std::string& bytes, const std::string& name) {
  const fs::path file = saved().dir / name;
  emnav::writeFileAtomic(file, bytes);
  Outcome o;
  try {
    checkTorchArchive(file, "checkpoint");
  } catch (const Error&) {
    o.checked = true;
  }
  try {
    torch::manual_seed(9);  // other initial values, so that a load that reads nothing shows
    RcmModel model(tinyConfig());
    torch::optim::Adam opt(model->parameters(), 1e-3);
    const CheckpointMeta meta = loadCheckpoint(file, model, opt);
    o.result = flat(model) == saved().parameters && meta.iteration == 42 ? "ok" : "changed";
  } catch (const Error& e) {
    o.result = e.what();
  }
  fs::remove(file);
  return o;
}

void expectOneLineNaming(const std::string& message, const std::string& name) {
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_EQ(message.rfind((saved().dir / name).string() + ": ", 0), 0u) << message;
}

}  // namespace

TEST(CheckpointFile, GoodCheckpointPassesTheCheckAndLoads) {
  const Outcome o = load(saved().bytes, "copy.pt");
  EXPECT_FALSE(o.checked);
  EXPECT_EQ(o.result, "ok");
}

TEST(CheckpointFile, CutShortAnywhereIsOneLineErrorCaughtBeforeLibTorch) {
  const std::string& bytes = saved().bytes;
  for (int i = 0; i < 40; ++i) {
    const std::size_t keep = bytes.size() * i / 40;
    const Outcome o = load(bytes.substr(0, keep), "cut.pt");
    SCOPED_TRACE("kept " + std::to_string(keep) + " of " + std::to_string(bytes.size()) + " bytes");
    EXPECT_TRUE(o.checked);
    expectOneLineNaming(o.result, "cut.pt");
  }
}

TEST(CheckpointFile, AnyByteChangedLoadsTheSameOrIsOneLineError) {
  const std::string& bytes = saved().bytes;
  std::mt19937 rng(7);
  int refused = 0, same = 0;
  // 300 positions spread over the file, and the last 200 bytes (the zip's central directory and
  // its end record) one by one.
  std::vector<std::size_t> at;
  for (int i = 0; i < 300; ++i) at.push_back(bytes.size() * i / 300 + rng() % 7);
  for (std::size_t i = bytes.size() > 200 ? bytes.size() - 200 : 0; i < bytes.size(); ++i) at.push_back(i);
  for (const std::size_t i : at) {
    if (i >= bytes.size()) continue;
    std::string damaged = bytes;
    damaged[i] = char(damaged[i] ^ (1 + rng() % 255));
    const Outcome o = load(damaged, "flip.pt");
    SCOPED_TRACE("byte " + std::to_string(i));
    if (o.result == "ok") {
      ++same;
      continue;
    }
    ++refused;
    expectOneLineNaming(o.result, "flip.pt");
    EXPECT_TRUE(o.checked) << "refused only by LibTorch: " << o.result;
  }
  EXPECT_GT(refused, int(at.size()) * 9 / 10);
  EXPECT_GT(same, 0);  // the 12 bytes of "emnav crc32 ": the file then reads as one without a seal
}

// Checkpoints written before the seal (2026-12-18) still load, and their entries' CRCs still
// catch damaged data.
TEST(CheckpointFile, UnsealedCheckpointLoadsAndItsDataIsStillChecked) {
  std::string bytes = saved().bytes;
  ASSERT_EQ(bytes.compare(bytes.size() - 20, 12, "emnav crc32 "), 0);
  bytes.resize(bytes.size() - 20);
  bytes[bytes.size() - 2] = 0, bytes[bytes.size() - 1] = 0;  // the zip comment's length
  EXPECT_EQ(load(bytes, "old.pt").result, "ok");
  bytes[bytes.size() / 2] = char(bytes[bytes.size() / 2] ^ 0x40);  // inside a parameter's data
  const Outcome o = load(bytes, "old.pt");
  EXPECT_TRUE(o.checked);
  expectOneLineNaming(o.result, "old.pt");
  EXPECT_NE(o.result.find("damaged"), std::string::npos) << o.result;
  // The zip's directory (entry names) has no CRC: there LibTorch's own errors must still come
  // out as emnav's one line, whatever exception type it throws.
  bytes[bytes.size() / 2] = char(bytes[bytes.size() / 2] ^ 0x40);
  int refused_by_libtorch = 0;
  for (std::size_t i = bytes.size() - 400; i < bytes.size(); ++i) {
    std::string damaged = bytes;
    damaged[i] = char(damaged[i] ^ 0x21);
#if defined(__SANITIZE_ADDRESS__)
    // LibTorch's PyTorchStreamReader leaks miniz's reader state (4.6 KB, all of it allocated in
    // libtorch_cpu's miniz) when its constructor throws on a damaged archive (tools/test.sh
    // --sanitize, 2026-12-18): not emnav's, and what the seal keeps LibTorch from seeing.
    __lsan::ScopedDisabler libtorch_leaks_on_damaged_archives;
#endif
    const Outcome d = load(damaged, "old_flip.pt");
    SCOPED_TRACE("byte " + std::to_string(i));
    if (d.result == "ok") continue;
    expectOneLineNaming(d.result, "old_flip.pt");
    refused_by_libtorch += !d.checked;
  }
  EXPECT_GT(refused_by_libtorch, 0);  // what the seal now stops before LibTorch
}

TEST(CheckpointFile, OtherFilesAreOneLineErrors) {
  for (const auto& [name, bytes] : std::vector<std::pair<std::string, std::string>>{
           {"empty.pt", ""},
           {"text.pt", "{\"iteration\": 3}"},
           {"garbage.pt", std::string(4096, '\x9c')},
           {"zip_magic.pt", "PK\x03\x04" + std::string(100, '\0')},
       }) {
    const Outcome o = load(bytes, name);
    SCOPED_TRACE(name);
    EXPECT_TRUE(o.checked);
    expectOneLineNaming(o.result, name);
    EXPECT_NE(o.result.find("not an emnav checkpoint"), std::string::npos) << o.result;
  }
}

TEST(CheckpointFile, ArchiveOfAnotherModelIsOneLineError) {
  torch::manual_seed(1);
  ModelConfig wider = tinyConfig();
  wider.decoder_hidden = 16;
  RcmModel model(wider);
  torch::optim::Adam opt(model->parameters(), 1e-3);
  const fs::path file = saved().dir / "wider.pt";
  saveCheckpoint(file, model, opt, {});
  RcmModel other(tinyConfig());
  torch::optim::Adam other_opt(other->parameters(), 1e-3);
  const std::string message = [&] {
    try {
      loadCheckpoint(file, other, other_opt);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("(loaded)");
  }();
  expectOneLineNaming(message, "wider.pt");
  EXPECT_NE(message.find("different shape"), std::string::npos) << message;
}

// LibTorch's own errors never reach a user as bad input: the checkpoint readers above turn a
// bad file into emnav::Error (exit 1); a c10::Error that escapes is a bug in emnav (exit 3).
TEST(CheckpointFile, AnEscapedTorchErrorIsABugInEmnav) {
  std::FILE* f = std::tmpfile();
  const int code = emnav::runReportingErrors([] { (void)torch::zeros({2, 3}).view({4}); }, f);
  std::rewind(f);
  char buf[4096] = {};
  const std::size_t n = std::fread(buf, 1, sizeof buf - 1, f);
  std::fclose(f);
  EXPECT_EQ(code, 3);
  EXPECT_NE(std::string(buf, n).find("a bug in emnav"), std::string::npos);
}
