#include "render/gl_context.h"

#include "assets/core/error.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <malloc.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <mutex>

namespace emnav::render {
namespace {

// Process-wide settings that must precede the first context (Mesa reads LP_NUM_THREADS when
// it creates its one llvmpipe screen). A once_flag, not state: it only guards this setup.
void setupProcessOnce(int raster_threads) {
  static std::once_flag once;
  std::call_once(once, [raster_threads] {
    // llvmpipe allocates and frees multi-MB buffers per draw; with glibc's default
    // thresholds each one is an mmap/munmap plus page faults (2-6x slower, measured).
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
    if (!std::getenv("LP_NUM_THREADS"))
      setenv("LP_NUM_THREADS", std::to_string(raster_threads < 0 ? 0 : raster_threads).c_str(), 0);
  });
}

// OSMesa keeps a global, unlocked list of default framebuffers that MakeCurrent searches
// and extends, and creation is not documented as thread-safe: serialise both.
std::recursive_mutex& osmesaMutex() {
  static std::recursive_mutex m;
  return m;
}

}  // namespace

void* glProc(const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); }

std::string osmesaFailure(const std::string& what) { return what + "; use --renderer embree"; }

std::unique_ptr<GlContext> GlContext::create(const GlContextConfig& cfg_in, const GlContext* share) {
  GlContextConfig cfg = cfg_in;
  if (const char* v = std::getenv("EMNAV_OSMESA_GL_VERSION")) {
    int ma = 0, mi = 0;
    if (std::sscanf(v, "%d.%d", &ma, &mi) == 2) cfg.major = ma, cfg.minor = mi;
  }
  setupProcessOnce(cfg.raster_threads);
  std::lock_guard<std::recursive_mutex> lock(osmesaMutex());
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         0,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         cfg.major,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         cfg.minor,
                         0};
  static std::atomic<int> serial{0};  // distinct default-buffer widths, see the header
  std::unique_ptr<GlContext> c(new GlContext());
  c->dummy_width_ = 1 + serial.fetch_add(1) % 4096;
  c->dummy_.assign(std::size_t(c->dummy_width_) * 4, 0);
  c->ctx_ = OSMesaCreateContextAttribs(attribs, share ? share->ctx_ : nullptr);
  if (!c->ctx_)
    throw Error("--renderer osmesa",
                osmesaFailure("no OpenGL " + std::to_string(cfg.major) + "." + std::to_string(cfg.minor) +
                              " core-profile context from OSMesa/llvmpipe"));
  if (!OSMesaMakeCurrent(c->ctx_, c->dummy_.data(), GL_UNSIGNED_BYTE, c->dummy_width_, 1))
    throw Error("--renderer osmesa", osmesaFailure("cannot make the OSMesa context current"));
  const auto str = [](GLenum e) {
    const GLubyte* s = glGetString(e);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  c->version_ = str(GL_VERSION);
  c->renderer_ = str(GL_RENDERER);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  return c;
}

GlContext::~GlContext() {
  std::lock_guard<std::recursive_mutex> lock(osmesaMutex());
  if (ctx_) OSMesaDestroyContext(ctx_);
}

GlContext::Bind::Bind(GlContext& c) {
  std::lock_guard<std::recursive_mutex> lock(osmesaMutex());
  if (!OSMesaMakeCurrent(c.ctx_, c.dummy_.data(), GL_UNSIGNED_BYTE, c.dummy_width_, 1))
    throw Error("--renderer osmesa", osmesaFailure("cannot make the OSMesa context current"));
}

GlContext::Bind::~Bind() {
  std::lock_guard<std::recursive_mutex> lock(osmesaMutex());
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
}

}  // namespace emnav::render
