#include "render/scene_renderer.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>

#include "render/triangle_mesh.h"

namespace wmr {
namespace {

// Heights of the ground layers [m]; they are drawn in order without depth testing,
// so these only matter for how they sit under the robot in perspective.
constexpr double kTrailHeight = 0.004;

void gl_colour(Rgb8 c) { glColor3ub(c[0], c[1], c[2]); }

unsigned compile_mesh(const TriangleMesh& mesh) {
  const unsigned list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, mesh.positions.data());
  glNormalPointer(GL_FLOAT, 0, mesh.normals.data());
  if (mesh.textured()) {
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, 0, mesh.texcoords.data());
  }
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(mesh.corner_count()));
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glEndList();
  return list;
}

// A GL texture of `image`: repeating (as Collada and OBJ texture coordinates may),
// trilinear over generated mipmaps so that a distant texture does not shimmer.
unsigned upload_texture(const TextureImage& image) {
  unsigned texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               image.rgba.data());
  glBindTexture(GL_TEXTURE_2D, 0);
  return texture;
}

// A line strip on the plane z = `z` through the (x, y) pairs `xy`.
void draw_polyline(const std::vector<float>& xy, double z) {
  if (xy.size() < 4) return;
  glPushMatrix();
  glTranslated(0, 0, z);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, xy.data());
  glDrawArrays(GL_LINE_STRIP, 0, static_cast<GLsizei>(xy.size() / 2));
  glDisableClientState(GL_VERTEX_ARRAY);
  glPopMatrix();
}

std::string format(const char* pattern, double a, double b = 0.0) {
  char text[96];
  std::snprintf(text, sizeof text, pattern, a, b);
  return text;
}

}  // namespace

Rgb8 friction_tint(double mu) {
  const double s = std::clamp(mu / 1.2, 0.0, 1.0);
  const auto mix = [s](double ice, double grip) {
    return static_cast<std::uint8_t>(std::lround(ice + (grip - ice) * s));
  };
  return {mix(150, 140), mix(205, 105), mix(245, 70)};
}

SceneRenderer::SceneRenderer(const Scenario& scenario, std::unique_ptr<OffscreenGlContext> context)
    : SceneRenderer(scenario, std::move(context), RobotVisuals(scenario.robot)) {}

SceneRenderer::SceneRenderer(const Scenario& scenario, std::unique_ptr<OffscreenGlContext> context,
                             RobotVisuals robot)
    : scenario_(scenario),
      context_(std::move(context)),
      robot_(std::move(robot)),
      view_(wmr::view_scale(scenario.robot.track_width, robot_.rest_bounds())),
      text_(std::max(11, context_->height() / 30)) {
  // The reference path over the whole run, and the ground it covers.
  const std::unique_ptr<ReferenceTrajectory> reference =
      make_reference_trajectory(scenario.trajectory);
  std::vector<float> path;
  const double step = std::min(0.02, scenario.duration / 4000);
  GroundBounds b{scenario.initial_pose.x, scenario.initial_pose.x, scenario.initial_pose.y,
                 scenario.initial_pose.y};
  for (double t = 0.0;; t += step) {
    const double clamped = std::min(t, scenario.duration);
    const Pose2 p = reference->sample(clamped).pose;
    path.push_back(static_cast<float>(p.x));
    path.push_back(static_cast<float>(p.y));
    b = {std::min(b.x_min, p.x), std::max(b.x_max, p.x), std::min(b.y_min, p.y),
         std::max(b.y_max, p.y)};
    if (clamped >= scenario.duration) break;
  }
  const double margin = view_.ground_margin();  // a robot footprint beyond the path
  path_bounds_ = {b.x_min - margin, b.x_max + margin, b.y_min - margin, b.y_max + margin};

  context_->make_current();
  glEnable(GL_LIGHT0);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
  // A key light and a weaker fill from the opposite side, so no face goes black.
  const GLfloat ambient[] = {0.38f, 0.38f, 0.40f, 1.0f};
  const GLfloat key[] = {0.62f, 0.62f, 0.60f, 1.0f};
  const GLfloat fill[] = {0.28f, 0.28f, 0.30f, 1.0f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, key);
  glEnable(GL_LIGHT1);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, fill);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glShadeModel(GL_SMOOTH);
  glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);

  // Texture colour times the lighting; one GL texture per image, shared by its parts.
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  std::map<const TextureImage*, unsigned> uploaded;
  for (const VisualPart& part : robot_.parts()) {
    part_lists_.push_back(compile_mesh(part.mesh));
    unsigned texture = 0;
    if (part.texture) {
      auto [found, added] = uploaded.emplace(part.texture.get(), 0u);
      if (added) found->second = upload_texture(*part.texture);
      texture = found->second;
    }
    part_textures_.push_back(texture);
  }
  marker_list_ = compile_mesh(make_sphere_mesh(view_.marker_radius(), 16, 8));
  world_ = world_shapes(scenario.physics);
  if (world_.obstacles.corner_count() > 0) obstacle_list_ = compile_mesh(world_.obstacles);
  if (world_.surface.corner_count() > 0) surface_list_ = compile_mesh(world_.surface);

  // Ground layers, back to front: plane, patches, grid, reference path.
  const double x0 = std::floor(path_bounds_.x_min) - 10, x1 = std::ceil(path_bounds_.x_max) + 10;
  const double y0 = std::floor(path_bounds_.y_min) - 10, y1 = std::ceil(path_bounds_.y_max) + 10;
  ground_list_ = glGenLists(1);
  glNewList(ground_list_, GL_COMPILE);
  gl_colour(SceneColours::kGround);
  glBegin(GL_QUADS);
  glVertex3d(x0 - 100, y0 - 100, 0);
  glVertex3d(x1 + 100, y0 - 100, 0);
  glVertex3d(x1 + 100, y1 + 100, 0);
  glVertex3d(x0 - 100, y1 + 100, 0);
  glEnd();
  for (const FrictionPatch& patch : scenario.physics.friction_patches) {
    gl_colour(friction_tint(patch.friction));
    // Clip patches to the drawn ground so an "everywhere" patch stays finite.
    const double px0 = std::max(patch.x_min, x0 - 100), px1 = std::min(patch.x_max, x1 + 100);
    const double py0 = std::max(patch.y_min, y0 - 100), py1 = std::min(patch.y_max, y1 + 100);
    glBegin(GL_QUADS);
    glVertex3d(px0, py0, 0);
    glVertex3d(px1, py0, 0);
    glVertex3d(px1, py1, 0);
    glVertex3d(px0, py1, 0);
    glEnd();
  }
  gl_colour(SceneColours::kGrid);
  glLineWidth(1.0f);
  glBegin(GL_LINES);
  for (double x = x0; x <= x1; x += 1.0) {
    glVertex3d(x, y0, 0);
    glVertex3d(x, y1, 0);
  }
  for (double y = y0; y <= y1; y += 1.0) {
    glVertex3d(x0, y, 0);
    glVertex3d(x1, y, 0);
  }
  glEnd();
  // Dashes stay crisp and saturated without smoothing (which thins stippled lines).
  glDisable(GL_LINE_SMOOTH);
  glDisable(GL_BLEND);
  gl_colour(SceneColours::kReference);
  glLineWidth(view_.reference_path_width(scenario.render.camera));
  glEnable(GL_LINE_STIPPLE);
  glLineStipple(3, 0x3F3F);
  draw_polyline(path, kTrailHeight);
  glDisable(GL_LINE_STIPPLE);
  glEndList();
}

SceneRenderer::~SceneRenderer() = default;

CameraView SceneRenderer::camera(const FrameState& state) const {
  const double aspect = static_cast<double>(context_->width()) / context_->height();
  switch (scenario_.render.camera) {
    case CameraMode::kTop: {
      // Room above and below the path for the status panel and the legend.
      GroundBounds framed = path_bounds_;
      const double span =
          std::max(framed.y_max - framed.y_min, (framed.x_max - framed.x_min) / aspect);
      framed.y_max += 0.25 * span;
      framed.y_min -= 0.25 * span;
      return top_camera(framed, aspect);
    }
    case CameraMode::kFixed:
      return fixed_camera(scenario_.render.camera_position, scenario_.render.camera_target, aspect);
    case CameraMode::kFollow:
      break;
  }
  return follow_camera(state.pose, aspect, view_.ratio);
}

const RgbImage& SceneRenderer::render(const FrameState& state, const GroundTrail& truth,
                                      const GroundTrail& odometry) {
  render(state, truth, odometry, image_);
  return image_;
}

void SceneRenderer::render(const FrameState& state, const GroundTrail& truth,
                           const GroundTrail& odometry, RgbImage& image) {
  const CameraView view = camera(state);
  glViewport(0, 0, context_->width(), context_->height());
  const auto sky = SceneColours::kSky;
  glClearColor(sky[0] / 255.0f, sky[1] / 255.0f, sky[2] / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(view.projection.data());
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(view.view.data());
  // A directional light from above, behind-left of the default views, in world axes.
  const GLfloat key_direction[] = {-0.35f, -0.45f, 1.0f, 0.0f};
  const GLfloat fill_direction[] = {0.5f, 0.6f, 0.3f, 0.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, key_direction);
  glLightfv(GL_LIGHT1, GL_POSITION, fill_direction);

  // A heightfield first, lit and pushed back a little in depth: the level ground's layers
  // then show where it is flat and hide where it rises.
  if (surface_list_ != 0) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
    glEnable(GL_LIGHTING);
    gl_colour(SceneColours::kGround);
    glCallList(surface_list_);
    glDisable(GL_LIGHTING);
    glDisable(GL_POLYGON_OFFSET_FILL);
  }
  // The ground and everything on it, painted in order (no depth fighting at z = 0), draped
  // over a slope.
  glPushMatrix();
  glMultMatrixd(world_.drape.data());
  if (surface_list_ == 0) glDisable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
  glEnable(GL_BLEND);
  glEnable(GL_LINE_SMOOTH);
  glCallList(ground_list_);
  glDisable(GL_LINE_SMOOTH);
  glDisable(GL_BLEND);
  // Odometry thinner and on top: where it coincides with the truth, both still show.
  glLineWidth(view_.truth_trail_width(scenario_.render.camera));
  gl_colour(SceneColours::kTruth);
  draw_polyline(truth.points(), kTrailHeight);
  glLineWidth(view_.odometry_trail_width(scenario_.render.camera));
  gl_colour(SceneColours::kOdometry);
  draw_polyline(odometry.points(), kTrailHeight);

  // Solid things, depth tested and lit.
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  gl_colour(SceneColours::kReference);
  glBegin(GL_LINES);
  glVertex3d(state.reference.x, state.reference.y, 0.0);
  glVertex3d(state.reference.x, state.reference.y, view_.marker_height());
  glEnd();
  glEnable(GL_LIGHTING);
  glPushMatrix();
  glTranslated(state.reference.x, state.reference.y, view_.marker_height());
  glCallList(marker_list_);
  glPopMatrix();
  glPopMatrix();  // the drape
  if (obstacle_list_ != 0) {
    gl_colour(SceneColours::kObstacle);
    glCallList(obstacle_list_);
  }

  // On shaped ground the robot stands as the physics left it: its height, pitch and roll.
  const std::vector<Eigen::Isometry3d> links =
      world_.shaped
          ? robot_.link_poses(Eigen::Vector3d(state.pose.x, state.pose.y, state.z),
                              rotation_from_rpy(state.roll, state.pitch, state.pose.theta),
                              state.wheel_angle_l, state.wheel_angle_r)
          : robot_.link_poses(state.pose, state.wheel_angle_l, state.wheel_angle_r);
  for (std::size_t i = 0; i < robot_.parts().size(); ++i) {
    const VisualPart& part = robot_.parts()[i];
    const Eigen::Matrix4d pose =
        (links[static_cast<std::size_t>(part.link)] * part.link_to_visual).matrix();
    glPushMatrix();
    glMultMatrixd(pose.data());
    if (part_textures_[i] != 0) {
      glColor4f(1.0f, 1.0f, 1.0f, 1.0f);  // lit white, modulated by the texture
      glBindTexture(GL_TEXTURE_2D, part_textures_[i]);
      glEnable(GL_TEXTURE_2D);
    } else {
      glColor4fv(part.colour.data());
    }
    glCallList(part_lists_[i]);
    glDisable(GL_TEXTURE_2D);
    glPopMatrix();
  }
  glDisable(GL_LIGHTING);

  context_->read_rgb(image);
  draw_overlay(state, image);
}

void SceneRenderer::draw_overlay(const FrameState& state, RgbImage& image) {
  const int pad = std::max(4, text_.line_height() / 3);
  const int line = text_.line_height();
  const Rgb8 panel{255, 255, 255};
  const Rgb8 ink{20, 20, 20};

  // Status, top left.
  const std::string lines[] = {format("t = %.2f s", state.t),
                               scenario_.controller.type + ", " + to_string(scenario_.mode),
                               format("position error %.3f m", state.position_error),
                               format("v %+.2f m/s  w %+.2f rad/s", state.v, state.w)};
  int width = 0;
  for (const std::string& l : lines) width = std::max(width, text_.text_width(l));
  fill_rect(image, pad, pad, width + 2 * pad, 4 * line + 2 * pad, panel, 0.8);
  for (int i = 0; i < 4; ++i) {
    text_.draw(image, 2 * pad, 2 * pad + i * line, lines[static_cast<std::size_t>(i)], ink);
  }

  // Legend, bottom left: a swatch and a name per colour.
  struct Entry {
    Rgb8 colour;
    std::string name;
    bool block;  // filled square (areas) instead of a line (paths)
  };
  std::vector<Entry> entries{{SceneColours::kReference, "reference", false},
                             {SceneColours::kTruth, "true path", false},
                             {SceneColours::kOdometry, "odometry", false}};
  std::vector<double> mus;
  for (const FrictionPatch& patch : scenario_.physics.friction_patches) {
    if (std::find(mus.begin(), mus.end(), patch.friction) != mus.end() || mus.size() >= 3) continue;
    mus.push_back(patch.friction);
    entries.push_back(
        {friction_tint(patch.friction), format("patch mu %.2f", patch.friction), true});
  }
  const int swatch = 2 * line;
  width = 0;
  for (const Entry& e : entries) width = std::max(width, text_.text_width(e.name));
  const int rows = static_cast<int>(entries.size());
  const int top = image.height - pad - (rows * line + 2 * pad);
  fill_rect(image, pad, top, width + swatch + 4 * pad, rows * line + 2 * pad, panel, 0.8);
  for (int i = 0; i < rows; ++i) {
    const Entry& e = entries[static_cast<std::size_t>(i)];
    const int y = top + pad + i * line;
    if (e.block) {
      fill_rect(image, 2 * pad, y + line / 5, swatch, line * 3 / 5, e.colour, 1.0);
    } else {
      fill_rect(image, 2 * pad, y + line / 2 - 2, swatch, 4, e.colour, 1.0);
    }
    text_.draw(image, 3 * pad + swatch, y, e.name, ink);
  }
}

}  // namespace wmr
