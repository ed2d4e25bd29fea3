#include "render/osmesa/gl_draw.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "render/text/bitmap_font.h"

// Constants only: every function is called through GlFunctions.
#include <GL/gl.h>

namespace gengrasp::render::osmesa_internal {
namespace {

struct Rgba {
  float r, g, b, a;
};

Rgba rgba(const Color& c, float alpha) { return {c.r, c.g, c.b, alpha}; }

std::vector<Rgba> rgba_of(const std::vector<Color>& colors, float alpha) {
  std::vector<Rgba> out;
  out.reserve(colors.size());
  for (const Color& c : colors) out.push_back(rgba(c, alpha));
  return out;
}

bool translucent(float opacity) { return opacity < 1.0f; }

void load_matrix(const GlFunctions& gl, unsigned int mode, const Eigen::Matrix4d& M) {
  gl.MatrixMode(mode);
  gl.LoadMatrixd(M.data());  // Eigen is column-major, as OpenGL expects
}

// A headlight: the light's position is given while the modelview is identity,
// so it stays fixed to the camera.
void setup_lighting(const GlFunctions& gl, const Lighting& l) {
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  const Eigen::Vector3f d = l.direction_eye.normalized();
  const float position[4] = {d.x(), d.y(), d.z(), 0.0f};
  const float ambient[4] = {l.ambient, l.ambient, l.ambient, 1.0f};
  const float diffuse[4] = {l.diffuse, l.diffuse, l.diffuse, 1.0f};
  const float zero[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  gl.Lightfv(GL_LIGHT0, GL_POSITION, position);
  gl.Lightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  gl.Lightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  gl.Lightfv(GL_LIGHT0, GL_SPECULAR, zero);
  gl.LightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
  gl.LightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);  // open meshes lit from inside too
  gl.Enable(GL_LIGHT0);
  gl.ColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  gl.Enable(GL_COLOR_MATERIAL);
  gl.Materialfv(GL_FRONT_AND_BACK, GL_SPECULAR, zero);
  gl.Materialfv(GL_FRONT_AND_BACK, GL_EMISSION, zero);
  gl.ShadeModel(GL_SMOOTH);
}

void draw_triangle_arrays(const GlFunctions& gl, const Eigen::Vector3f* p, const Eigen::Vector3f* n,
                          const Rgba* c, const void* indices, int index_count, int vertex_count) {
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.EnableClientState(GL_NORMAL_ARRAY);
  gl.EnableClientState(GL_COLOR_ARRAY);
  gl.VertexPointer(3, GL_FLOAT, 0, p);
  gl.NormalPointer(GL_FLOAT, 0, n);
  gl.ColorPointer(4, GL_FLOAT, 0, c);
  if (indices)
    gl.DrawElements(GL_TRIANGLES, index_count, GL_UNSIGNED_INT, indices);
  else
    gl.DrawArrays(GL_TRIANGLES, 0, vertex_count);
  gl.DisableClientState(GL_NORMAL_ARRAY);
}

void draw_opaque_meshes(const GlFunctions& gl, const DrawList& list) {
  for (const DrawMesh& m : list.meshes) {
    if (translucent(m.opacity) || m.triangles.empty()) continue;
    const std::vector<Rgba> colors = rgba_of(m.colors, 1.0f);
    draw_triangle_arrays(gl, m.p_W.data(), m.n_W.data(), colors.data(), m.triangles.data(),
                         static_cast<int>(m.triangles.size() * 3), 0);
  }
}

// Every translucent triangle of every mesh, farthest from the eye first.
// reference: painter's algorithm; ties keep scene order, so it is deterministic.
void draw_translucent_meshes(const GlFunctions& gl, const DrawList& list, const Eigen::Matrix4d& V) {
  struct Item {
    float depth;
    std::uint32_t mesh, triangle;
  };
  std::vector<Item> items;
  const Eigen::Vector3f vz = V.block<1, 3>(2, 0).transpose().cast<float>();
  const float vz0 = static_cast<float>(V(2, 3));
  for (std::size_t i = 0; i < list.meshes.size(); ++i) {
    const DrawMesh& m = list.meshes[i];
    if (!translucent(m.opacity) || m.opacity <= 0.0f) continue;
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
      const auto& tri = m.triangles[t];
      const Eigen::Vector3f c = (m.p_W[tri[0]] + m.p_W[tri[1]] + m.p_W[tri[2]]) / 3.0f;
      items.push_back({-(vz.dot(c) + vz0), static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(t)});
    }
  }
  if (items.empty()) return;
  std::stable_sort(items.begin(), items.end(),
                   [](const Item& a, const Item& b) { return a.depth > b.depth; });
  std::vector<Eigen::Vector3f> p, n;
  std::vector<Rgba> c;
  p.reserve(items.size() * 3);
  n.reserve(items.size() * 3);
  c.reserve(items.size() * 3);
  for (const Item& it : items) {
    const DrawMesh& m = list.meshes[it.mesh];
    for (std::uint32_t v : m.triangles[it.triangle]) {
      p.push_back(m.p_W[v]);
      n.push_back(m.n_W[v]);
      c.push_back(rgba(m.colors[v], m.opacity));
    }
  }
  draw_triangle_arrays(gl, p.data(), n.data(), c.data(), nullptr, 0, static_cast<int>(p.size()));
}

// Points in runs of equal size (glPointSize cannot change inside a draw call).
void draw_points(const GlFunctions& gl, const DrawList& list, int scale, bool translucent_pass) {
  for (const DrawPoints& s : list.points) {
    if (translucent(s.opacity) != translucent_pass || s.p_W.empty()) continue;
    const std::vector<Rgba> colors = rgba_of(s.colors, s.opacity);
    gl.EnableClientState(GL_VERTEX_ARRAY);
    gl.EnableClientState(GL_COLOR_ARRAY);
    gl.VertexPointer(3, GL_FLOAT, 0, s.p_W.data());
    gl.ColorPointer(4, GL_FLOAT, 0, colors.data());
    std::size_t first = 0;
    while (first < s.p_W.size()) {
      std::size_t last = first + 1;
      while (last < s.p_W.size() && s.sizes[last] == s.sizes[first]) ++last;
      gl.PointSize(std::max(1.0f, s.sizes[first] * static_cast<float>(scale)));
      gl.DrawArrays(GL_POINTS, static_cast<int>(first), static_cast<int>(last - first));
      first = last;
    }
  }
}

void draw_lines(const GlFunctions& gl, const DrawList& list, int scale, bool translucent_pass) {
  for (const DrawLines& l : list.lines) {
    if (translucent(l.opacity) != translucent_pass || l.p_W.empty()) continue;
    std::vector<Rgba> colors;
    colors.reserve(l.p_W.size());
    for (const Color& c : l.colors) colors.insert(colors.end(), 2, rgba(c, l.opacity));
    gl.EnableClientState(GL_VERTEX_ARRAY);
    gl.EnableClientState(GL_COLOR_ARRAY);
    gl.VertexPointer(3, GL_FLOAT, 0, l.p_W.data());
    gl.ColorPointer(4, GL_FLOAT, 0, colors.data());
    gl.LineWidth(std::max(1.0f, l.width * static_cast<float>(scale)));
    gl.DrawArrays(GL_LINES, 0, static_cast<int>(l.p_W.size()));
  }
}

// Appends two triangles covering the pixel rectangle [x0, x1] x [y0, y1].
void add_rect(float x0, float y0, float x1, float y1, const Rgba& c,
              std::vector<Eigen::Vector3f>& p, std::vector<Rgba>& colors) {
  for (const auto& v : {Eigen::Vector3f(x0, y0, 0), Eigen::Vector3f(x1, y0, 0),
                        Eigen::Vector3f(x1, y1, 0), Eigen::Vector3f(x0, y0, 0),
                        Eigen::Vector3f(x1, y1, 0), Eigen::Vector3f(x0, y1, 0)}) {
    p.push_back(v);
    colors.push_back(c);
  }
}

// Labels in pixel coordinates of the render target (y down), on top of everything.
void draw_texts(const GlFunctions& gl, const DrawList& list, const Camera& camera,
                const Color& background, int scale) {
  if (list.texts.empty()) return;
  const double W = camera.width * scale, H = camera.height * scale;
  Eigen::Matrix4d ortho = Eigen::Matrix4d::Identity();
  ortho(0, 0) = 2.0 / W;
  ortho(0, 3) = -1.0;
  ortho(1, 1) = -2.0 / H;
  ortho(1, 3) = 1.0;
  load_matrix(gl, GL_PROJECTION, ortho);
  load_matrix(gl, GL_MODELVIEW, Eigen::Matrix4d::Identity());
  std::vector<Eigen::Vector3f> p;
  std::vector<Rgba> colors;
  for (const DrawText& t : list.texts) {
    const Eigen::Vector3d px = project_to_pixel(camera, t.p_W.cast<double>());
    if (!(px.z() > 0.0)) continue;  // behind the camera
    const int k = text_scale(t.label.pixel_height) * scale;
    const int width = text_width(t.label.text) * k;
    int x0 = static_cast<int>(std::lround(px.x() * scale)) + t.label.offset_x * scale;
    if (t.label.anchor == TextAnchor::kCenter) x0 -= width / 2;
    if (t.label.anchor == TextAnchor::kRight) x0 -= width + 2 * t.label.offset_x * scale;
    const int baseline = static_cast<int>(std::lround(px.y() * scale)) - t.label.offset_y * scale;
    const std::vector<TextCell> cells = layout_text(t.label.text);
    // The halo first (cells grown by one output pixel), then the glyphs over it.
    for (int pass = t.label.halo ? 0 : 1; pass < 2; ++pass) {
      const Rgba c = pass == 0 ? rgba(background, 1.0f) : rgba(t.label.color, 1.0f);
      const float grow = pass == 0 ? static_cast<float>(scale) : 0.0f;
      for (const TextCell& cell : cells) {
        const float x = static_cast<float>(x0 + cell.x * k);
        const float y = static_cast<float>(baseline - (cell.y + 1) * k);
        add_rect(x - grow, y - grow, x + k + grow, y + k + grow, c, p, colors);
      }
    }
  }
  if (p.empty()) return;
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.EnableClientState(GL_COLOR_ARRAY);
  gl.VertexPointer(3, GL_FLOAT, 0, p.data());
  gl.ColorPointer(4, GL_FLOAT, 0, colors.data());
  gl.DrawArrays(GL_TRIANGLES, 0, static_cast<int>(p.size()));
}

}  // namespace

void draw_gl(const GlFunctions& gl, const DrawList& list, const Color& background,
             const Camera& camera, const GlDrawParams& params) {
  const int s = std::max(params.scale, 1);
  gl.Viewport(0, 0, camera.width * s, camera.height * s);
  gl.ClearColor(background.r, background.g, background.b, 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LEQUAL);
  gl.DepthMask(GL_TRUE);
  gl.Disable(GL_BLEND);
  gl.Disable(GL_CULL_FACE);
  gl.Disable(GL_DITHER);  // dithering would make pixels depend on position noise

  const auto [near_clip, far_clip] = clip_range(camera, bounds(list));
  const Eigen::Matrix4d V = view_matrix(camera);
  setup_lighting(gl, params.lighting);
  load_matrix(gl, GL_PROJECTION, projection_matrix(camera, near_clip, far_clip));
  load_matrix(gl, GL_MODELVIEW, V);

  // Opaque: lit meshes, then unlit points and lines.
  gl.Enable(GL_LIGHTING);
  draw_opaque_meshes(gl, list);
  gl.Disable(GL_LIGHTING);
  draw_points(gl, list, s, false);
  draw_lines(gl, list, s, false);

  // Translucent: blended over the opaque depth buffer, writing no depth.
  gl.Enable(GL_BLEND);
  gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl.DepthMask(GL_FALSE);
  draw_points(gl, list, s, true);
  draw_lines(gl, list, s, true);
  gl.Enable(GL_LIGHTING);
  draw_translucent_meshes(gl, list, V);
  gl.Disable(GL_LIGHTING);
  gl.Disable(GL_BLEND);
  gl.DepthMask(GL_TRUE);

  gl.Disable(GL_DEPTH_TEST);
  draw_texts(gl, list, camera, background, s);
  gl.DisableClientState(GL_VERTEX_ARRAY);
  gl.DisableClientState(GL_COLOR_ARRAY);
  gl.Finish();
  if (const unsigned int e = gl.GetError(); e != GL_NO_ERROR) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", e);
    throw std::runtime_error(std::string("OpenGL error ") + code + " while rendering");
  }
}

}  // namespace gengrasp::render::osmesa_internal
