// One off-screen OSMesa (Mesa llvmpipe) OpenGL core-profile context.
//
// OSMesa binds a context to the calling thread (MakeCurrent), so a context is used by one
// thread at a time: GlContext::Bind makes it current for a scope and releases it after, so
// that a pool of contexts can be handed between threads. Contexts created with `share` see
// the same buffers and textures (uploaded once), but have their own programs, vertex arrays
// and framebuffers (those are not shared in GL, and uniforms are per program).
#pragma once

#include <memory>
#include <string>
#include <vector>

struct osmesa_context;

namespace emnav::render {

struct GlContextConfig {
  int major = 4, minor = 5;  // core profile; EMNAV_OSMESA_GL_VERSION=M.m overrides (tests)
  // llvmpipe rasteriser threads (LP_NUM_THREADS), read by Mesa when the first context of the
  // process is made; later values are ignored. A user's LP_NUM_THREADS wins.
  int raster_threads = 0;
};

class GlContext {
 public:
  // Throws emnav::Error (one line, suggesting --renderer embree) when OSMesa cannot make a
  // context of the requested version.
  static std::unique_ptr<GlContext> create(const GlContextConfig& cfg, const GlContext* share = nullptr);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes the context current in this thread for the scope; the thread has no current
  // context afterwards.
  class Bind {
   public:
    explicit Bind(GlContext& c);
    ~Bind();
    Bind(const Bind&) = delete;
    Bind& operator=(const Bind&) = delete;
  };

  const std::string& version() const { return version_; }  // GL_VERSION, e.g. "4.5 (Core Profile) Mesa 22.3.6"
  const std::string& gpu() const { return renderer_; }     // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"

 private:
  GlContext() = default;
  osmesa_context* ctx_ = nullptr;
  // OSMesa needs a default buffer (we render to FBOs). OSMesa shares its framebuffer object
  // between contexts whose buffers have the same size, so each context gets its own width.
  int dummy_width_ = 1;
  std::vector<unsigned char> dummy_;
  std::string version_, renderer_;
};

// An OpenGL entry point that libOSMesa does not export by name (e.g. glClipControl), or null.
void* glProc(const char* name);

// The problem part of every "OSMesa cannot render" error: "<what>; use --renderer embree".
std::string osmesaFailure(const std::string& what);

}  // namespace emnav::render
