#include "render/canvas.hpp"

#define GL_GLEXT_PROTOTYPES 1  // glBlendFuncSeparate (GL 1.4), exported by libOSMesa
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "core/error.hpp"
#include "render/font.hpp"

namespace gyro::render {
namespace {

struct ContextDeleter {
  void operator()(osmesa_context* c) const { OSMesaDestroyContext(c); }
};

/// The one context, made on first use (Mesa compiles its pipeline once per context; a context per
/// frame would pay that every time). RGBA with a 24-bit depth buffer for the 3-D views.
OSMesaContext shared_context() {
  static std::unique_ptr<osmesa_context, ContextDeleter> ctx(
      OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr));
  if (!ctx)
    throw core::ConfigError("OSMesa could not create an off-screen GL context (is libosmesa6 installed?)");
  return ctx.get();
}

void set_colour(Rgba c) { glColor4ub(c.r, c.g, c.b, c.a); }

const Canvas* g_active = nullptr;  // the canvas the context is bound to now

}  // namespace

Canvas::Canvas(int width, int height, Rgba background)
    : width_(width), height_(height), buffer_(std::size_t(width) * height * 4) {
  if (width <= 0 || height <= 0 || width > 8192 || height > 8192)
    throw core::ConfigError("image size " + std::to_string(width) + "x" + std::to_string(height) +
                            " out of range (1…8192 pixels each way)");
  activate();
  glClearColor(background.r / 255.f, background.g / 255.f, background.b / 255.f, background.a / 255.f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

Canvas::~Canvas() {
  if (g_active == this) g_active = nullptr;
}

void Canvas::activate() const {
  if (g_active == this) return;
  if (!OSMesaMakeCurrent(shared_context(), buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw core::ConfigError("OSMesa could not bind the image buffer");
  g_active = this;
  glViewport(0, 0, width_, height_);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, width_, height_, 0, -1, 1);  // y down, pixel units
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
  glEnable(GL_BLEND);
  // colour: source over; alpha: an opaque background stays opaque under antialiased edges and text
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_LINE_SMOOTH);
  glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
}

void Canvas::textured_quad(double x, double y, int w, int h, const std::vector<std::uint8_t>& rgba) {
  activate();
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
  glBegin(GL_QUADS);  // texture row 0 is the image's top row, drawn at y
  glTexCoord2f(0, 0);
  glVertex2d(x, y);
  glTexCoord2f(1, 0);
  glVertex2d(x + w, y);
  glTexCoord2f(1, 1);
  glVertex2d(x + w, y + h);
  glTexCoord2f(0, 1);
  glVertex2d(x, y + h);
  glEnd();
  glDisable(GL_TEXTURE_2D);
  glDeleteTextures(1, &tex);
}

void Canvas::blit(int x, int y, const Image& img) { textured_quad(x, y, img.width, img.height, img.rgba); }

void Canvas::fill_rect(double x0, double y0, double x1, double y1, Rgba c) {
  activate();
  set_colour(c);
  glBegin(GL_QUADS);
  glVertex2d(x0, y0);
  glVertex2d(x1, y0);
  glVertex2d(x1, y1);
  glVertex2d(x0, y1);
  glEnd();
}

void Canvas::fill_polygon(const std::vector<Point2>& pts, Rgba c) {
  activate();
  set_colour(c);
  glBegin(GL_POLYGON);
  for (const Point2& p : pts) glVertex2d(p.x, p.y);
  glEnd();
}

void Canvas::lines(const std::vector<Point2>& endpoints, Rgba c, double width) {
  activate();
  set_colour(c);
  glLineWidth(float(width));
  glBegin(GL_LINES);
  for (const Point2& p : endpoints) glVertex2d(p.x, p.y);
  glEnd();
}

void Canvas::polyline(const std::vector<Point2>& pts, Rgba c, double width, bool closed) {
  activate();
  set_colour(c);
  glLineWidth(float(width));
  glBegin(closed ? GL_LINE_LOOP : GL_LINE_STRIP);
  for (const Point2& p : pts) glVertex2d(p.x, p.y);
  glEnd();
}

void Canvas::rect_outline(double x0, double y0, double x1, double y1, Rgba c, double width) {
  polyline({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, c, width, true);
}

void Canvas::begin_3d(const Camera3D& cam) {
  activate();
  using V = Eigen::Vector3d;
  const V eye(cam.eye[0], cam.eye[1], cam.eye[2]), target(cam.target[0], cam.target[1], cam.target[2]);
  const V f = (target - eye).normalized();
  const V s = f.cross(V(cam.up[0], cam.up[1], cam.up[2])).normalized();
  const V u = s.cross(f);
  // glFrustum for the vertical field of view; the model-view matrix of gluLookAt, column-major
  const double top = cam.near_m * std::tan(0.5 * cam.fov_y_deg * std::numbers::pi / 180.0);
  const double right = top * double(width_) / double(height_);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-right, right, -top, top, cam.near_m, cam.far_m);
  glMatrixMode(GL_MODELVIEW);
  const double m[16] = {s.x(), u.x(), -f.x(), 0, s.y(),       u.y(),       -f.y(),     0,
                        s.z(), u.z(), -f.z(), 0, -s.dot(eye), -u.dot(eye), f.dot(eye), 1};
  glLoadMatrixd(m);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glClear(GL_DEPTH_BUFFER_BIT);
  glDisable(GL_LINE_SMOOTH);  // smooth lines blend and ignore depth order
  glEnable(GL_NORMALIZE);
  glShadeModel(GL_SMOOTH);
  // the light, fixed in eye space: up and to the left of the viewer
  glPushMatrix();
  glLoadIdentity();
  const float dir[4] = {-0.4f, 0.6f, 0.7f, 0.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, dir);
  glPopMatrix();
  const float white[4] = {0.75f, 0.75f, 0.75f, 1.0f}, ambient[4] = {0.35f, 0.35f, 0.35f, 1.0f};
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glEnable(GL_LIGHT0);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
}

void Canvas::mesh(const Mesh& m, Rgba c) {
  if (m.positions.empty()) return;
  glEnable(GL_LIGHTING);
  set_colour(c);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, m.positions.data());
  glNormalPointer(GL_FLOAT, 0, m.normals.data());
  glDrawArrays(GL_TRIANGLES, 0, GLsizei(m.positions.size()));
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisable(GL_LIGHTING);
}

void Canvas::lines_3d(const std::vector<std::array<float, 3>>& endpoints, Rgba c, double width) {
  if (endpoints.empty()) return;
  set_colour(c);
  glLineWidth(float(width));
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, endpoints.data());
  glDrawArrays(GL_LINES, 0, GLsizei(endpoints.size()));
  glDisableClientState(GL_VERTEX_ARRAY);
}

void Canvas::end_3d() {
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
  glDisable(GL_COLOR_MATERIAL);
  glEnable(GL_LINE_SMOOTH);
  g_active = nullptr;  // activate() sets the pixel projection again
  activate();
}

void Canvas::clip(int x0, int y0, int x1, int y1) {
  activate();
  glEnable(GL_SCISSOR_TEST);
  glScissor(x0, height_ - y1, x1 - x0, y1 - y0);  // GL counts rows from the bottom
}

void Canvas::unclip() {
  activate();
  glDisable(GL_SCISSOR_TEST);
}

namespace {
std::vector<std::uint8_t> tinted(const TextBitmap& b, Rgba c) {
  std::vector<std::uint8_t> rgba(std::size_t(b.width) * b.height * 4);
  for (std::size_t p = 0; p < b.alpha.size(); ++p) {
    rgba[4 * p] = c.r, rgba[4 * p + 1] = c.g, rgba[4 * p + 2] = c.b;
    rgba[4 * p + 3] = std::uint8_t(b.alpha[p] * c.a / 255);
  }
  return rgba;
}
}  // namespace

void Canvas::text(double x, double y, const std::string& utf8, int pixel_size, Rgba c, Align align) {
  const TextBitmap b = default_font().render(utf8, pixel_size);
  if (b.width == 0) return;
  const double left = align == Align::Left ? x : align == Align::Centre ? x - 0.5 * b.width : x - b.width;
  textured_quad(std::round(left), std::round(y) - b.baseline, b.width, b.height, tinted(b, c));
}

void Canvas::text_vertical(double x, double y, const std::string& utf8, int pixel_size, Rgba c) {
  const TextBitmap b = default_font().render(utf8, pixel_size);
  if (b.width == 0) return;
  // rotate the bitmap a quarter turn anticlockwise: column u of the text becomes row (w − 1 − u)
  TextBitmap r;
  r.width = b.height, r.height = b.width;
  r.alpha.resize(b.alpha.size());
  for (int v = 0; v < b.height; ++v)
    for (int u = 0; u < b.width; ++u)
      r.alpha[std::size_t(b.width - 1 - u) * r.width + v] = b.alpha[std::size_t(v) * b.width + u];
  textured_quad(std::round(x - 0.5 * r.width), std::round(y - 0.5 * r.height), r.width, r.height,
                tinted(r, c));
}

int Canvas::text_width(const std::string& utf8, int pixel_size) {
  return default_font().render(utf8, pixel_size).width;
}

Image Canvas::image() const {
  activate();
  glFinish();
  Image img(width_, height_);
  const std::size_t row = std::size_t(width_) * 4;
  for (int y = 0; y < height_; ++y)  // GL's row 0 is the bottom one
    std::copy_n(buffer_.data() + std::size_t(height_ - 1 - y) * row, row,
                img.rgba.data() + std::size_t(y) * row);
  return img;
}

}  // namespace gyro::render
