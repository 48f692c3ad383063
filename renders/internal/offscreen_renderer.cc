#include "renders/internal/offscreen_renderer.h"

#include <GL/osmesa.h>

#include <cmath>
#include <numbers>
#include <string>
#include <tuple>
#include <vector>

#include "base/check.h"
#include "base/error.h"

namespace faultbench::renders::internal {

namespace {

constexpr int kCylinderSides = 32;
constexpr int kMaxSide = 8192;  // px; OSMesa's own limit is larger

void set_colour(const Colour& c) { glColor3ub(c.r, c.g, c.b); }

// A unit cube centred on the origin, one normal a face.
void draw_unit_cube() {
  static const float kFaces[6][3] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                     {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
  glBegin(GL_QUADS);
  for (const auto& n : kFaces) {
    // Two axes spanning the face, ordered so that the corners run counter-clockwise seen
    // from outside.
    const Eigen::Vector3f normal(n[0], n[1], n[2]);
    const Eigen::Vector3f u = normal.unitOrthogonal();
    const Eigen::Vector3f v = normal.cross(u);
    glNormal3f(n[0], n[1], n[2]);
    for (const auto& [a, b] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
      const Eigen::Vector3f p = 0.5f * (normal + a * u + b * v);
      glVertex3f(p.x(), p.y(), p.z());
    }
  }
  glEnd();
}

// A cylinder of radius 1 and length 1 along z, centred on the origin, with its two caps.
void draw_unit_cylinder() {
  auto corner = [](int i) {
    const double a = 2 * std::numbers::pi * i / kCylinderSides;
    return std::pair{static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a))};
  };
  glBegin(GL_QUAD_STRIP);
  for (int i = 0; i <= kCylinderSides; ++i) {
    const auto [c, s] = corner(i);
    glNormal3f(c, s, 0);
    glVertex3f(c, s, 0.5f);
    glVertex3f(c, s, -0.5f);
  }
  glEnd();
  for (const float z : {0.5f, -0.5f}) {
    glBegin(GL_TRIANGLE_FAN);
    glNormal3f(0, 0, z > 0 ? 1.0f : -1.0f);
    glVertex3f(0, 0, z);
    for (int i = 0; i <= kCylinderSides; ++i) {
      const auto [c, s] = corner(z > 0 ? i : kCylinderSides - i);
      glVertex3f(c, s, z);
    }
    glEnd();
  }
}

void draw_solid(const Solid& solid) {
  glPushMatrix();
  glMultMatrixd(solid.X_WS.matrix().data());  // Eigen is column-major, as OpenGL
  glScaled(solid.kind == Solid::Kind::kCylinder ? solid.size.x() / 2 : solid.size.x(),
           solid.kind == Solid::Kind::kCylinder ? solid.size.y() / 2 : solid.size.y(),
           solid.size.z());
  set_colour(solid.colour);
  if (solid.kind == Solid::Kind::kBox) {
    draw_unit_cube();
  } else {
    draw_unit_cylinder();
  }
  glPopMatrix();
}

void draw_lines(const Lines& lines) {
  GLenum mode = GL_LINES;
  switch (lines.kind) {
    case Lines::Kind::kStrip:
      mode = GL_LINE_STRIP;
      break;
    case Lines::Kind::kLoop:
      mode = GL_LINE_LOOP;
      break;
    case Lines::Kind::kSegments:
      mode = GL_LINES;
      break;
    case Lines::Kind::kPoints:
      mode = GL_POINTS;
      break;
  }
  glLineWidth(lines.width_px);
  glPointSize(lines.width_px);
  set_colour(lines.colour);
  glBegin(mode);
  for (const Eigen::Vector3d& p : lines.points) glVertex3d(p.x(), p.y(), p.z());
  glEnd();
}

// A key light from above and a little to the side, so that tops keep their colour within a
// few levels, and a weak fill light from the other side, so that no face is ambient alone:
// ambient 0.33, key 0.55, fill 0.3.
void set_up_lighting() {
  const GLfloat key[4] = {0.3f, 0.2f, 1.0f, 0.0f};  // world frame, towards the light
  const GLfloat fill[4] = {-0.4f, -0.6f, 0.3f, 0.0f};
  const GLfloat ambient[4] = {0.33f, 0.33f, 0.33f, 1.0f};
  const GLfloat key_diffuse[4] = {0.55f, 0.55f, 0.55f, 1.0f};
  const GLfloat fill_diffuse[4] = {0.3f, 0.3f, 0.3f, 1.0f};
  const GLfloat none[4] = {0, 0, 0, 1};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
  // Set after the view: fixed in the world.
  for (const auto& [light, direction, diffuse] :
       {std::tuple{GL_LIGHT0, key, key_diffuse}, std::tuple{GL_LIGHT1, fill, fill_diffuse}}) {
    glLightfv(light, GL_POSITION, direction);
    glLightfv(light, GL_AMBIENT, none);
    glLightfv(light, GL_DIFFUSE, diffuse);
    glLightfv(light, GL_SPECULAR, none);
    glEnable(light);
  }
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glEnable(GL_NORMALIZE);  // the solids are scaled unit shapes
}

}  // namespace

struct OffscreenRenderer::Context {
  OSMesaContext gl = nullptr;
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
};

OffscreenRenderer::OffscreenRenderer(int width, int height)
    : context_(std::make_unique<Context>()) {
  if (width <= 0 || height <= 0 || width > kMaxSide || height > kMaxSide) {
    throw base::InputError("render size " + std::to_string(width) + "x" + std::to_string(height) +
                           " is out of range");
  }
  const int attributes[] = {
      OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
  context_->gl = OSMesaCreateContextAttribs(attributes, nullptr);
  if (context_->gl == nullptr) throw base::InputError("OSMesa could not create a GL context");
  context_->width = width;
  context_->height = height;
  context_->rgba.resize(static_cast<std::size_t>(width) * height * 4);
}

OffscreenRenderer::~OffscreenRenderer() {
  if (!context_ || !context_->gl) return;
  // Released first, or OSMesa keeps the framebuffer it made for our buffer.
  if (OSMesaGetCurrentContext() == context_->gl) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(context_->gl);
}

int OffscreenRenderer::width() const { return context_->width; }
int OffscreenRenderer::height() const { return context_->height; }

Image OffscreenRenderer::render(const Scene& scene, const Camera& camera) {
  Context& c = *context_;
  FB_CHECK(camera.width == c.width && camera.height == c.height);
  if (!OSMesaMakeCurrent(c.gl, c.rgba.data(), GL_UNSIGNED_BYTE, c.width, c.height)) {
    throw base::InputError("OSMesa could not make its GL context current");
  }
  OSMesaPixelStore(OSMESA_Y_UP, 0);  // the first row in the buffer is the top one
  glViewport(0, 0, c.width, c.height);
  glClearColor(scene.background.r / 255.0f, scene.background.g / 255.0f,
               scene.background.b / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(camera.projection.data());
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(camera.view.data());

  set_up_lighting();
  glEnable(GL_LIGHTING);
  for (const Solid& s : scene.solids) draw_solid(s);
  glDisable(GL_LIGHTING);
  for (const Lines& l : scene.lines) draw_lines(l);
  glFinish();

  Image out;
  out.width = c.width;
  out.height = c.height;
  out.rgb.resize(static_cast<std::size_t>(c.width) * c.height * 3);
  for (std::size_t i = 0, j = 0; i < c.rgba.size(); i += 4, j += 3) {
    out.rgb[j] = c.rgba[i];
    out.rgb[j + 1] = c.rgba[i + 1];
    out.rgb[j + 2] = c.rgba[i + 2];
  }
  return out;
}

}  // namespace faultbench::renders::internal
