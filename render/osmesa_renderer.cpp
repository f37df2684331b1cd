#include "render/osmesa_renderer.h"

#include "assets/core/error.h"
#include "render/gl_context.h"
#include "render/parallel.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <exception>
#include <mutex>
#include <numeric>
#include <thread>

namespace emnav::render {
namespace {

using assets::Aabb;
using assets::Scene;

// Near plane in metres. With reversed-z float depth its value does not affect precision.
constexpr float kNear = 0.01f;

struct Vertex {
  float pos[3];
  float uv[2];
  std::int32_t tri;  // scene triangle index, flat
  float light[3];    // baked light (Scene::light), 1 when the scene has none
};

struct Cluster {
  Aabb box;
  GLint first = 0;  // first vertex
  GLsizei count = 0;
};

struct Group {
  int texture = -1;  // scene texture index or -1
  std::vector<Cluster> clusters;
};

// CPU-side layout of the upload: vertices grouped by texture, clustered by Morton order.
struct Layout {
  std::vector<Vertex> vertices;
  std::vector<float> tri_data;  // per triangle: normal.xyz, 0, albedo.rgb, 0
  std::vector<Group> groups;
};

std::uint32_t spread10(std::uint32_t v) {
  v &= 1023u;
  v = (v | (v << 16)) & 0x030000FFu;
  v = (v | (v << 8)) & 0x0300F00Fu;
  v = (v | (v << 4)) & 0x030C30C3u;
  v = (v | (v << 2)) & 0x09249249u;
  return v;
}

Layout buildLayout(const Scene& s, int cluster_size) {
  Layout L;
  const std::size_t n = s.triangles.size();
  L.tri_data.resize(n * 8);
  std::vector<int> tex(n);
  std::vector<std::uint32_t> morton(n);
  const Aabb b = s.bounds();
  const assets::Vec3 ext = b.size().cwiseMax(assets::Vec3::Constant(1e-6f));
  for (std::size_t i = 0; i < n; ++i) {
    const assets::Vec3 nrm = s.faceNormal(i);
    const auto& m = s.materials[std::size_t(s.triangle_material[i])];
    float* d = &L.tri_data[8 * i];
    d[0] = nrm.x(), d[1] = nrm.y(), d[2] = nrm.z(), d[3] = 0.0f;
    d[4] = m.diffuse.x(), d[5] = m.diffuse.y(), d[6] = m.diffuse.z(), d[7] = 0.0f;
    tex[i] = m.texture;
    const auto& t = s.triangles[i];
    const assets::Vec3 c = (s.positions[t[0]] + s.positions[t[1]] + s.positions[t[2]]) / 3.0f;
    const assets::Vec3 q = ((c - b.min).cwiseQuotient(ext) * 1023.0f).cwiseMax(assets::Vec3::Zero());
    morton[i] =
        spread10(std::uint32_t(q.x())) | (spread10(std::uint32_t(q.y())) << 1) | (spread10(std::uint32_t(q.z())) << 2);
  }
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t c) {
    return tex[a] != tex[c] ? tex[a] < tex[c] : (morton[a] != morton[c] ? morton[a] < morton[c] : a < c);
  });
  L.vertices.reserve(3 * n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t i = order[k];
    if (L.groups.empty() || L.groups.back().texture != tex[i]) L.groups.push_back(Group{tex[i], {}});
    auto& cl = L.groups.back().clusters;
    if (cl.empty() || cl.back().count >= 3 * cluster_size) cl.push_back(Cluster{Aabb(), GLint(L.vertices.size()), 0});
    const auto& t = s.triangles[i];
    for (int c = 0; c < 3; ++c) {
      const auto& p = s.positions[std::size_t(t[c])];
      const auto& uv = s.uvs.empty() ? assets::Vec2(0, 0) : s.uvs[std::size_t(t[c])];
      const assets::Vec3 li = s.light.empty() ? assets::Vec3::Ones() : s.light[std::size_t(t[c])];
      L.vertices.push_back(Vertex{{p.x(), p.y(), p.z()}, {uv.x(), uv.y()}, std::int32_t(i), {li.x(), li.y(), li.z()}});
      cl.back().box.extend(p);
    }
    cl.back().count += 3;
  }
  return L;
}

// Program variants: TEXTURED carries uv, LIT the baked light (for scenes that have it); the
// plain one has a single flat varying (the triangle index), which keeps llvmpipe's per-vertex
// records small.
const char* kVertexShader = R"(
layout(location = 0) in vec3 a_pos;
layout(location = 2) in int a_tri;
#if TEXTURED
layout(location = 1) in vec2 a_uv;
out vec2 v_uv;
#endif
#if LIT
layout(location = 3) in vec3 a_light;
out vec3 v_light;
#endif
uniform mat4 u_proj;  // camera-relative world -> clip
uniform vec3 u_cam;
flat out int v_tri;
void main() {
  v_tri = a_tri;
#if TEXTURED
  v_uv = a_uv;
#endif
#if LIT
  v_light = a_light;
#endif
  gl_Position = u_proj * vec4(a_pos - u_cam, 1.0);
}
)";

// The light model of renderer.h, with the geometric face normal and the pixel centre's ray
// (camera.h pixelRay: dir = base + x * dx + y * dy at gl_FragCoord, y already flipped).
const char* kFragmentShader = R"(
uniform samplerBuffer u_tris;  // 2 texels per triangle: normal, albedo
uniform vec3 u_ray0, u_ray_dx, u_ray_dy;
uniform float u_ambient;
#if TEXTURED
uniform sampler2D u_tex;
in vec2 v_uv;
#endif
#if LIT
in vec3 v_light;
#endif
flat in int v_tri;
layout(location = 0) out vec4 o_rgb;
layout(location = 1) out int o_tri;
void main() {
  vec3 n = texelFetch(u_tris, 2 * v_tri).xyz;
  vec3 albedo = texelFetch(u_tris, 2 * v_tri + 1).rgb;
#if TEXTURED
  albedo *= texture(u_tex, vec2(v_uv.x, 1.0 - v_uv.y)).rgb;
#endif
#if LIT
  o_rgb = vec4(clamp(albedo * v_light, 0.0, 1.0), 1.0);
#else
  vec3 dir = u_ray0 + gl_FragCoord.x * u_ray_dx + gl_FragCoord.y * u_ray_dy;
  float lambert = abs(dot(n, normalize(dir)));
  o_rgb = vec4(clamp(albedo * (u_ambient + (1.0 - u_ambient) * lambert), 0.0, 1.0), 1.0);
#endif
  o_tri = v_tri + 1;
}
)";

GLuint compile(GLenum type, const char* src, bool textured, bool lit) {
  const GLuint s = glCreateShader(type);
  const char* parts[3] = {
      textured ? "#version 330 core\n#define TEXTURED 1\n" : "#version 330 core\n#define TEXTURED 0\n",
      lit ? "#define LIT 1\n" : "#define LIT 0\n", src};
  glShaderSource(s, 3, parts, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw Error("--renderer osmesa", osmesaFailure(std::string("shader does not compile: ") + log));
  }
  return s;
}

// A view's frustum as inward half-spaces dot(n, p) >= d, for culling cluster boxes.
struct Frustum {
  std::array<Vec3, 5> n;
  std::array<float, 5> d;
  bool overlaps(const Aabb& b) const {
    for (int i = 0; i < 5; ++i) {
      const Vec3 p(n[i].x() >= 0 ? b.max.x() : b.min.x(), n[i].y() >= 0 ? b.max.y() : b.min.y(),
                   n[i].z() >= 0 ? b.max.z() : b.min.z());
      if (n[i].dot(p) < d[i]) return false;
    }
    return true;
  }
};

class OsmesaRenderer final : public Renderer {
 public:
  OsmesaRenderer(assets::ScenePtr scene, const OsmesaConfig& cfg) : scene_(std::move(scene)), cfg_(cfg) {
    if (cfg_.threads <= 0) cfg_.threads = int(std::max(1u, std::thread::hardware_concurrency()));
    if (cfg_.cluster_size <= 0) cfg_.cluster_size = 64;
    layout_ = buildLayout(*scene_, cfg_.cluster_size);
    free_.push_back(newSlot());  // fail here, at construction, if OSMesa cannot work
  }

  ~OsmesaRenderer() override {
    // Secondary contexts first; the shared objects go with the last context.
    for (auto it = slots_.rbegin(); it != slots_.rend(); ++it) it->reset();
  }

  std::string name() const override { return "osmesa"; }
  const Scene& scene() const override { return *scene_; }

  void render(const CameraPose& pose, const Intrinsics& k, const RenderOptions& opt, Frame& out) const override {
    checkSize(k);
    Slot* s = acquire();
    try {
      GlContext::Bind bind(*s->ctx);
      draw(*s, pose, k, opt, out);
    } catch (...) {
      release(s);
      throw;
    }
    release(s);
    if (opt.outputs & kSemantic) resolveSemantics(*scene_, out);
  }

  void renderViews(const std::vector<CameraPose>& poses, const Intrinsics& k, const RenderOptions& opt,
                   std::vector<Frame>& out) const override {
    checkSize(k);
    out.resize(poses.size());
    const int workers = std::max(1, std::min<int>(cfg_.threads, int(poses.size())));
    std::vector<std::exception_ptr> errors(static_cast<std::size_t>(workers));
    parallelFor(std::size_t(workers), workers, [&](std::size_t w, int) {
      try {
        Slot* s = acquire();
        try {
          GlContext::Bind bind(*s->ctx);
          const std::size_t begin = poses.size() * w / std::size_t(workers);
          const std::size_t end = poses.size() * (w + 1) / std::size_t(workers);
          for (std::size_t v = begin; v < end; ++v) draw(*s, poses[v], k, opt, out[v]);
        } catch (...) {
          release(s);
          throw;
        }
        release(s);
      } catch (...) {
        errors[w] = std::current_exception();
      }
    });
    for (auto& e : errors)
      if (e) std::rethrow_exception(e);
    if (opt.outputs & kSemantic)
      for (auto& f : out) resolveSemantics(*scene_, f);
  }

 private:
  // One context and its unshared objects.
  struct Program {
    GLuint id = 0;
    GLint u_proj = -1, u_cam = -1, u_ray0 = -1, u_ray_dx = -1, u_ray_dy = -1;
  };
  struct Slot {
    std::unique_ptr<GlContext> ctx;
    Program prog[2];  // plain, textured
    GLuint vao = 0, fbo = 0;
    GLuint rb[3] = {0, 0, 0};  // RGBA8, R32I, DEPTH32F
    int fb_w = 0, fb_h = 0;
  };

  static Program makeProgram(bool textured, bool lit) {
    const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader, textured, lit);
    const GLuint fs = compile(GL_FRAGMENT_SHADER, kFragmentShader, textured, lit);
    Program p;
    p.id = glCreateProgram();
    glAttachShader(p.id, vs);
    glAttachShader(p.id, fs);
    glLinkProgram(p.id);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(p.id, GL_LINK_STATUS, &ok);
    if (!ok) throw Error("--renderer osmesa", osmesaFailure("shader program does not link"));
    glUseProgram(p.id);
    p.u_proj = glGetUniformLocation(p.id, "u_proj");
    p.u_cam = glGetUniformLocation(p.id, "u_cam");
    p.u_ray0 = glGetUniformLocation(p.id, "u_ray0");
    p.u_ray_dx = glGetUniformLocation(p.id, "u_ray_dx");
    p.u_ray_dy = glGetUniformLocation(p.id, "u_ray_dy");
    glUniform1i(glGetUniformLocation(p.id, "u_tris"), 1);
    if (textured) glUniform1i(glGetUniformLocation(p.id, "u_tex"), 0);
    glUniform1f(glGetUniformLocation(p.id, "u_ambient"), kAmbient);
    return p;
  }

  Slot* acquire() const {
    {
      std::lock_guard<std::mutex> lock(pool_mutex_);
      if (!free_.empty()) {
        Slot* s = free_.back();
        free_.pop_back();
        return s;
      }
    }
    return newSlot();
  }
  void release(Slot* s) const {
    std::lock_guard<std::mutex> lock(pool_mutex_);
    free_.push_back(s);
  }

  // Makes a context (sharing the first one's buffers and textures) and its objects; the first
  // context also uploads the scene.
  Slot* newSlot() const {
    std::unique_lock<std::mutex> lock(pool_mutex_);
    const GlContext* share = slots_.empty() ? nullptr : slots_.front()->ctx.get();
    const bool first = share == nullptr;
    lock.unlock();  // creating a context takes a while; the first one is made by the constructor
    auto slot = std::make_unique<Slot>();
    GlContextConfig gc;
    gc.raster_threads = cfg_.raster_threads;
    slot->ctx = GlContext::create(gc, share);
    {
      GlContext::Bind bind(*slot->ctx);
      if (first) upload();
      Slot& s = *slot;
      const bool lit = !scene_->light.empty();
      s.prog[0] = makeProgram(false, lit);
      s.prog[1] = makeProgram(true, lit);
      glGenVertexArrays(1, &s.vao);
      glBindVertexArray(s.vao);
      glBindBuffer(GL_ARRAY_BUFFER, vbo_);
      glEnableVertexAttribArray(0);
      glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, pos)));
      glEnableVertexAttribArray(1);
      glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, uv)));
      glEnableVertexAttribArray(2);
      glVertexAttribIPointer(2, 1, GL_INT, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, tri)));
      glEnableVertexAttribArray(3);
      glVertexAttribPointer(3, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, light)));
      glActiveTexture(GL_TEXTURE1);
      glBindTexture(GL_TEXTURE_BUFFER, tri_tex_);
      glActiveTexture(GL_TEXTURE0);
      // Reversed z: window depth = near / z-depth, cleared to 0 (= nothing hit).
      auto clip_control = reinterpret_cast<PFNGLCLIPCONTROLPROC>(glProc("glClipControl"));
      if (!clip_control)
        throw Error("--renderer osmesa", osmesaFailure("no glClipControl (OpenGL 4.5) in this OSMesa"));
      clip_control(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
      glEnable(GL_DEPTH_TEST);
      glDepthFunc(GL_GREATER);
      glDisable(GL_CULL_FACE);
      glDisable(GL_DITHER);
      glGenFramebuffers(1, &s.fbo);
      glGenRenderbuffers(3, s.rb);
      checkGl("setting up a context");
    }
    Slot* raw = slot.get();
    lock.lock();
    slots_.push_back(std::move(slot));
    return raw;
  }

  // Called with the first context current; the objects are shared with later contexts.
  void upload() const {
    GLint max_tbo = 0;
    glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &max_tbo);
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size_);
    GLint vp[2] = {0, 0};
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, vp);
    max_size_ = std::min({max_size_, vp[0], vp[1]});
    if (double(layout_.tri_data.size()) / 4.0 > double(max_tbo))
      throw Error("--renderer osmesa", osmesaFailure("the scene's " + std::to_string(scene_->triangles.size()) +
                                                     " triangles exceed this OSMesa's buffer-texture limit"));
    glGenBuffers(1, &vbo_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(layout_.vertices.size() * sizeof(Vertex)), layout_.vertices.data(),
                 GL_STATIC_DRAW);
    glGenBuffers(1, &tri_buf_);
    glBindBuffer(GL_TEXTURE_BUFFER, tri_buf_);
    glBufferData(GL_TEXTURE_BUFFER, GLsizeiptr(layout_.tri_data.size() * sizeof(float)), layout_.tri_data.data(),
                 GL_STATIC_DRAW);
    glGenTextures(1, &tri_tex_);
    glBindTexture(GL_TEXTURE_BUFFER, tri_tex_);
    glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, tri_buf_);
    glBindTexture(GL_TEXTURE_BUFFER, 0);
    textures_.assign(scene_->textures.size(), 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (const Group& g : layout_.groups) {
      if (g.texture < 0 || textures_[std::size_t(g.texture)]) continue;
      const assets::Texture& t = scene_->textures[std::size_t(g.texture)];
      if (t.width <= 0 || t.height <= 0 || (t.channels != 3 && t.channels != 4) ||
          t.texels.size() < std::size_t(t.width) * t.height * t.channels)
        throw Error(t.source, "texture is not 3- or 4-channel 8-bit with its stated size");
      GLuint id = 0;
      glGenTextures(1, &id);
      glBindTexture(GL_TEXTURE_2D, id);
      // Rows are uploaded top row first, so t = 1 - v samples as the Embree backend does.
      glTexImage2D(GL_TEXTURE_2D, 0, t.channels == 4 ? GL_RGBA8 : GL_RGB8, t.width, t.height, 0,
                   t.channels == 4 ? GL_RGBA : GL_RGB, GL_UNSIGNED_BYTE, t.texels.data());
      glGenerateMipmap(GL_TEXTURE_2D);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
      textures_[std::size_t(g.texture)] = id;
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    checkGl("uploading the scene");
    glFinish();  // later contexts use these objects
  }

  static void checkGl(const std::string& what) {
    const GLenum e = glGetError();
    if (e == GL_OUT_OF_MEMORY) throw Error("--renderer osmesa", osmesaFailure("out of memory " + what));
    if (e != GL_NO_ERROR) throw Error("--renderer osmesa", osmesaFailure("GL error " + std::to_string(e) + " " + what));
  }

  void checkSize(const Intrinsics& k) const {
    if (k.width <= 0 || k.height <= 0 || k.width > max_size_ || k.height > max_size_)
      throw Error("--renderer osmesa",
                  osmesaFailure("cannot rasterise " + std::to_string(k.width) + "x" + std::to_string(k.height) +
                                " views (this OSMesa's limit is " + std::to_string(max_size_) + " pixels a side)"));
  }

  // Keeps an output image's buffer when its size already fits (renderViews callers pass the
  // same frames again; fresh pages cost a fault each).
  template <typename T>
  static void reuse(Image<T>& img, const Intrinsics& k, int channels, bool wanted) {
    if (!wanted) {
      img = Image<T>();
    } else if (img.width != k.width || img.height != k.height || img.channels != channels ||
               img.data.size() != std::size_t(k.width) * k.height * channels) {
      img = Image<T>(k.width, k.height, channels);
    }
  }

  static void ensureFramebuffer(Slot& s, int w, int h) {
    if (s.fb_w == w && s.fb_h == h) return;
    glBindFramebuffer(GL_FRAMEBUFFER, s.fbo);
    const GLenum formats[3] = {GL_RGBA8, GL_R32I, GL_DEPTH_COMPONENT32F};
    const GLenum points[3] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_DEPTH_ATTACHMENT};
    for (int i = 0; i < 3; ++i) {
      glBindRenderbuffer(GL_RENDERBUFFER, s.rb[i]);
      glRenderbufferStorage(GL_RENDERBUFFER, formats[i], w, h);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, points[i], GL_RENDERBUFFER, s.rb[i]);
    }
    const GLenum bufs[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    glDrawBuffers(2, bufs);
    s.fb_w = s.fb_h = 0;
    checkGl("allocating a " + std::to_string(w) + "x" + std::to_string(h) + " framebuffer");
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw Error("--renderer osmesa",
                  osmesaFailure("incomplete " + std::to_string(w) + "x" + std::to_string(h) + " framebuffer"));
    s.fb_w = w, s.fb_h = h;
  }

  // Renders one view with s current.
  void draw(Slot& s, const CameraPose& pose, const Intrinsics& k, const RenderOptions& opt, Frame& out) const {
    ensureFramebuffer(s, k.width, k.height);
    glBindFramebuffer(GL_FRAMEBUFFER, s.fbo);
    glViewport(0, 0, k.width, k.height);
    const GLfloat zero_f[4] = {0, 0, 0, 0};
    const GLint zero_i[4] = {0, 0, 0, 0};
    const GLfloat depth_clear = 0.0f;
    glClearBufferfv(GL_COLOR, 0, zero_f);
    glClearBufferiv(GL_COLOR, 1, zero_i);
    glClearBufferfv(GL_DEPTH, 0, &depth_clear);

    // Camera-relative projection matching pixelRay: x_ndc = (d.r) / (tx z), y flipped so that
    // GL row 0 is the image's top row, window depth = near / z (reversed, infinite far).
    const CameraFrame cf = CameraFrame::of(pose.heading, pose.elevation);
    const double ty = std::tan(double(k.vfov) * 0.5);
    const double tx = ty * double(k.width) / double(k.height);
    GLfloat m[16] = {};  // row-major, uploaded transposed
    for (int c = 0; c < 3; ++c) {
      m[0 + c] = GLfloat(double(cf.right[c]) / tx);
      m[4 + c] = GLfloat(-double(cf.up[c]) / ty);
      m[12 + c] = cf.forward[c];
    }
    m[11] = kNear;
    // Ray through window pixel (x, y): forward + sx right + sy up, sx = (2x/W - 1) tx,
    // sy = (1 - 2y/H) ty, as pixelRay (window y is the image row: the projection flips y).
    const Vec3 ray0 = cf.forward - float(tx) * cf.right + float(ty) * cf.up;
    const Vec3 ray_dx = float(2.0 * tx / k.width) * cf.right, ray_dy = float(-2.0 * ty / k.height) * cf.up;
    for (const Program& p : s.prog) {
      glUseProgram(p.id);
      glUniformMatrix4fv(p.u_proj, 1, GL_TRUE, m);
      glUniform3f(p.u_cam, pose.position.x(), pose.position.y(), pose.position.z());
      glUniform3f(p.u_ray0, ray0.x(), ray0.y(), ray0.z());
      glUniform3f(p.u_ray_dx, ray_dx.x(), ray_dx.y(), ray_dx.z());
      glUniform3f(p.u_ray_dy, ray_dy.x(), ray_dy.y(), ray_dy.z());
    }
    glBindVertexArray(s.vao);

    Frustum fr;
    const Vec3 c = pose.position;
    const Vec3 planes[5] = {float(tx) * cf.forward - cf.right, float(tx) * cf.forward + cf.right,
                            float(ty) * cf.forward - cf.up, float(ty) * cf.forward + cf.up, cf.forward};
    for (int i = 0; i < 5; ++i) {
      // Widened a little so that float rounding never drops a box that touches the edge.
      fr.n[i] = planes[i];
      fr.d[i] = planes[i].dot(c) + (i == 4 ? kNear * 0.5f : 0.0f) - 1e-3f * planes[i].norm();
    }
    // Visible clusters nearest first, so that llvmpipe's early depth test rejects most hidden
    // fragments before shading. One sub-draw per cluster: llvmpipe's clipping path costs
    // grow with the vertex count of a draw, so small draws are faster than merged ones.
    std::vector<std::pair<float, const Cluster*>> visible;
    std::vector<GLint> firsts;
    std::vector<GLsizei> counts;
    for (const Group& g : layout_.groups) {
      visible.clear();
      for (const Cluster& cl : g.clusters)
        if (fr.overlaps(cl.box))
          visible.emplace_back((c.cwiseMax(cl.box.min).cwiseMin(cl.box.max) - c).squaredNorm(), &cl);
      if (visible.empty()) continue;
      std::sort(visible.begin(), visible.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      firsts.clear();
      counts.clear();
      for (const auto& v : visible) firsts.push_back(v.second->first), counts.push_back(v.second->count);
      const bool textured = opt.textures && g.texture >= 0;
      glUseProgram(s.prog[textured ? 1 : 0].id);
      if (textured) glBindTexture(GL_TEXTURE_2D, textures_[std::size_t(g.texture)]);
      glMultiDrawArrays(GL_TRIANGLES, firsts.data(), counts.data(), GLsizei(firsts.size()));
    }

    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    reuse(out.rgb, k, 3, opt.outputs & kRGB);
    reuse(out.depth, k, 1, opt.outputs & kDepth);
    reuse(out.triangle, k, 1, opt.outputs & kSemantic);
    if (!(opt.outputs & kSemantic)) out.object = out.category = out.region = ImageI();
    if (opt.outputs & kRGB) {
      glReadBuffer(GL_COLOR_ATTACHMENT0);
      glReadPixels(0, 0, k.width, k.height, GL_RGB, GL_UNSIGNED_BYTE, out.rgb.data.data());
    }
    if (opt.outputs & kSemantic) {
      glReadBuffer(GL_COLOR_ATTACHMENT1);
      glReadPixels(0, 0, k.width, k.height, GL_RED_INTEGER, GL_INT, out.triangle.data.data());
    }
    if (opt.outputs & kDepth) {
      glReadPixels(0, 0, k.width, k.height, GL_DEPTH_COMPONENT, GL_FLOAT, out.depth.data.data());
      for (float& d : out.depth.data) d = d > 0.0f ? kNear / d : 0.0f;
    }
    checkGl("rendering a view");
  }

  assets::ScenePtr scene_;
  OsmesaConfig cfg_;
  Layout layout_;
  // GL names valid in every context of the pool (shared objects), set by upload().
  mutable GLuint vbo_ = 0, tri_buf_ = 0, tri_tex_ = 0;
  mutable std::vector<GLuint> textures_;
  mutable GLint max_size_ = 0;
  // The context pool. Slots are never freed before the renderer.
  mutable std::mutex pool_mutex_;
  mutable std::vector<std::unique_ptr<Slot>> slots_;
  mutable std::vector<Slot*> free_;
};

}  // namespace

std::unique_ptr<Renderer> makeOsmesaRenderer(assets::ScenePtr scene, const OsmesaConfig& cfg) {
  if (!scene) throw Error("osmesa", "no scene");
  return std::make_unique<OsmesaRenderer>(std::move(scene), cfg);
}

std::unique_ptr<Renderer> makeOsmesaRenderer(assets::ScenePtr scene, int threads) {
  OsmesaConfig cfg;
  cfg.threads = threads;
  return makeOsmesaRenderer(std::move(scene), cfg);
}

}  // namespace emnav::render
