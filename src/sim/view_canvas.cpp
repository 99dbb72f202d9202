#include "gazelab/sim/view_canvas.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "gazelab/sim/egl_context.hpp"

namespace gazelab {

struct ViewCanvas::Gl {
  std::unique_ptr<EglContext> egl;  // without a world: the canvas's own context
  mjModel* own_model = nullptr;     // without a world: an empty model, for the renderer's fonts
  mjvScene scene;
  mjvCamera camera;
  mjvOption option;
  mjrContext context;
  std::unique_ptr<mjvFigure> figure = std::make_unique<mjvFigure>();
  std::vector<unsigned char> pixels;
};

namespace {

// A model with nothing in it: what mjr_makeContext needs for its fonts when there is no world.
mjModel* empty_model() {
  static const char kXml[] = "<mujoco/>";
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  mj_makeEmptyFileVFS(&vfs, "empty.xml", sizeof(kXml));
  std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, "empty.xml")], kXml, sizeof(kXml));
  char error[500] = "";
  mjModel* m = mj_loadXML("empty.xml", &vfs, error, sizeof(error));
  mj_deleteVFS(&vfs);
  if (!m) throw std::runtime_error(std::string("the viewer's empty model: ") + error);
  return m;
}

}  // namespace

ViewCanvas::ViewCanvas(World* world, int width, int height)
    : world_(world), width_(width), height_(height), gl_(std::make_unique<Gl>()) {
  if (!world_) {
    gl_->egl = std::make_unique<EglContext>();
    gl_->own_model = empty_model();
  }
  mjModel* m = world_ ? world_->model() : gl_->own_model;
  mjv_defaultScene(&gl_->scene);
  mjv_defaultCamera(&gl_->camera);
  mjv_defaultOption(&gl_->option);
  mjr_defaultContext(&gl_->context);
  if (world_) {
    mjv_makeScene(m, &gl_->scene, 2000);
    mjv_defaultFreeCamera(m, &gl_->camera);
  }
  // The canvas's buffer is the window's size, not the cameras': the model's offwidth x offheight is raised for
  // this context alone (it is a rendering setting; physics never reads it) and put back.
  const int w0 = m->vis.global.offwidth, h0 = m->vis.global.offheight;
  m->vis.global.offwidth = std::max(w0, width_);
  m->vis.global.offheight = std::max(h0, height_);
  mjr_makeContext(m, &gl_->context, mjFONTSCALE_100);
  m->vis.global.offwidth = w0;
  m->vis.global.offheight = h0;
  mjr_setBuffer(mjFB_OFFSCREEN, &gl_->context);
  if (gl_->context.currentBuffer != mjFB_OFFSCREEN) throw std::runtime_error("no off-screen framebuffer for the view");
  // As for the head's cameras: shadows, reflections and the skybox cost most of a frame on a software renderer.
  gl_->scene.flags[mjRND_SHADOW] = 0;
  gl_->scene.flags[mjRND_REFLECTION] = 0;
  gl_->scene.flags[mjRND_SKYBOX] = 0;
}

ViewCanvas::~ViewCanvas() {
  mjr_freeContext(&gl_->context);
  mjv_freeScene(&gl_->scene);
  if (gl_->own_model) mj_deleteModel(gl_->own_model);
}

void ViewCanvas::begin() {
  if (gl_->egl) gl_->egl->make_current();
  mjr_setBuffer(mjFB_OFFSCREEN, &gl_->context);
  mjr_rectangle(mjrRect{0, 0, width_, height_}, 0.12f, 0.12f, 0.14f, 1.0f);
}

namespace {
mjrRect gl_rect(const cv::Rect& r, int height) { return mjrRect{r.x, height - r.y - r.height, r.width, r.height}; }
}  // namespace

void ViewCanvas::scene(const cv::Rect& r) {
  if (!world_) throw std::logic_error("ViewCanvas::scene without a world");
  mjv_updateScene(world_->model(), world_->data(), &gl_->option, nullptr, &gl_->camera, mjCAT_ALL, &gl_->scene);
  mjr_render(gl_rect(r, height_), &gl_->scene, &gl_->context);
}

void ViewCanvas::frame_view(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d d = target - eye;
  const Eigen::Vector3d mid = 0.6 * eye + 0.4 * target;  // nearer the head, which is the larger
  gl_->camera.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) gl_->camera.lookat[i] = mid[i];
  gl_->camera.azimuth = std::atan2(d.y(), d.x()) * 180.0 / M_PI - 40.0;
  gl_->camera.elevation = -20.0;
  gl_->camera.distance = std::max(0.8, 1.5 * d.norm());
}

void ViewCanvas::move_camera(CameraMove how, double dx, double dy) {
  if (!world_) return;
  static constexpr int kAction[] = {mjMOUSE_ROTATE_V, mjMOUSE_ROTATE_H, mjMOUSE_MOVE_V, mjMOUSE_MOVE_H, mjMOUSE_ZOOM};
  mjv_moveCamera(world_->model(), kAction[static_cast<int>(how)], dx, dy, &gl_->scene, &gl_->camera);
}

cv::Rect ViewCanvas::image(const cv::Rect& r, const cv::Mat& image) {
  if (image.empty() || r.width <= 0 || r.height <= 0) return {};
  const double scale = std::min(static_cast<double>(r.width) / image.cols, static_cast<double>(r.height) / image.rows);
  const int w = std::max(1, static_cast<int>(image.cols * scale)),
            h = std::max(1, static_cast<int>(image.rows * scale));
  const cv::Rect placed(r.x + (r.width - w) / 2, r.y + (r.height - h) / 2, w, h);
  cv::Mat scaled, rgb, flipped;
  cv::resize(image, scaled, {w, h}, 0, 0, scale < 1.0 ? cv::INTER_AREA : cv::INTER_NEAREST);
  cv::cvtColor(scaled, rgb, scaled.channels() == 1 ? cv::COLOR_GRAY2RGB : cv::COLOR_BGR2RGB);
  cv::flip(rgb, flipped, 0);  // GL rows run bottom-up
  if (!flipped.isContinuous()) flipped = flipped.clone();
  mjr_drawPixels(flipped.data, nullptr, gl_rect(placed, height_), &gl_->context);
  return placed;
}

void ViewCanvas::plot(const cv::Rect& r, const Plot& plot) {
  mjvFigure& f = *gl_->figure;
  mjv_defaultFigure(&f);
  f.flg_legend = 1;
  f.flg_extend = 1;
  f.figurergba[3] = 0.5f;
  f.gridsize[0] = 5;
  f.gridsize[1] = 5;
  std::strncpy(f.title, plot.title.c_str(), sizeof(f.title) - 1);
  std::strncpy(f.xlabel, plot.xlabel.c_str(), sizeof(f.xlabel) - 1);
  std::strncpy(f.xformat, "%.1f", sizeof(f.xformat) - 1);
  std::strncpy(f.yformat, "%.1f", sizeof(f.yformat) - 1);
  std::strncpy(f.minwidth, "-000.0", sizeof(f.minwidth) - 1);
  // Each line its own colour: hues evenly around the circle.
  const int n = std::min<int>(plot.lines.size(), mjMAXLINE);
  for (int i = 0; i < n; ++i) {
    const PlotLine& line = plot.lines[i];
    std::strncpy(f.linename[i], line.name.c_str(), sizeof(f.linename[i]) - 1);
    cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(static_cast<int>(180.0 * i / std::max(n, 1)), 200, 255)), bgr;
    cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
    const auto c = bgr.at<cv::Vec3b>(0, 0);
    f.linergb[i][0] = c[2] / 255.0f;
    f.linergb[i][1] = c[1] / 255.0f;
    f.linergb[i][2] = c[0] / 255.0f;
    // At most mjMAXLINEPNT points a line: a longer history is thinned evenly, its last point kept.
    const size_t total = std::min(line.x.size(), line.y.size());
    const size_t stride = std::max<size_t>(1, (total + mjMAXLINEPNT - 1) / mjMAXLINEPNT);
    int k = 0;
    auto put = [&](size_t at) {  // a value that is not a number (no target in view) is a gap, not a zero
      if (!std::isfinite(line.y[at])) return;
      f.linedata[i][2 * k] = line.x[at];
      f.linedata[i][2 * k + 1] = line.y[at];
      ++k;
    };
    for (size_t j = 0; j < total && k < mjMAXLINEPNT; j += stride) put(j);
    if (total > 0 && (total - 1) % stride != 0) {
      if (k == mjMAXLINEPNT) --k;
      put(total - 1);
    }
    f.linepnt[i] = k;
  }
  if (plot.cursor) {
    f.flg_selection = 1;
    f.selection = static_cast<float>(*plot.cursor);
  }
  mjr_figure(gl_rect(r, height_), &f, &gl_->context);
}

void ViewCanvas::text(const cv::Rect& r, const std::string& titles, const std::string& values, Corner corner) {
  static constexpr int kGrid[] = {mjGRID_TOPLEFT, mjGRID_TOPRIGHT, mjGRID_BOTTOMLEFT, mjGRID_BOTTOMRIGHT};
  mjr_overlay(mjFONT_NORMAL, kGrid[static_cast<int>(corner)], gl_rect(r, height_), titles.c_str(),
              values.empty() ? nullptr : values.c_str(), &gl_->context);
}

void ViewCanvas::bar(const cv::Rect& r, double fraction) {
  const mjrRect all = gl_rect(r, height_);
  mjr_rectangle(all, 0.3f, 0.3f, 0.33f, 1.0f);
  mjrRect done = all;
  done.width = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * all.width);
  mjr_rectangle(done, 0.35f, 0.6f, 0.9f, 1.0f);
}

cv::Mat ViewCanvas::read() {
  gl_->pixels.resize(static_cast<size_t>(width_) * height_ * 3);
  mjr_readPixels(gl_->pixels.data(), nullptr, mjrRect{0, 0, width_, height_}, &gl_->context);
  const cv::Mat rgb(height_, width_, CV_8UC3, gl_->pixels.data());
  cv::Mat flipped, bgr;
  cv::flip(rgb, flipped, 0);
  cv::cvtColor(flipped, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

}  // namespace gazelab
