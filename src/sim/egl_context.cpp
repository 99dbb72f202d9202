#include "gazelab/sim/egl_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdlib>
#include <stdexcept>
#include <vector>

namespace gazelab {
namespace {

std::string hex(EGLint code) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%04x", code);
  return buf;
}

// Creates a desktop-GL (compatibility profile) context on an initialised display; MuJoCo 2.2.2 needs desktop GL.
EGLContext create_context(EGLDisplay dpy, std::string& why) {
  const EGLint config_attribs[] = {EGL_RED_SIZE,
                                   8,
                                   EGL_GREEN_SIZE,
                                   8,
                                   EGL_BLUE_SIZE,
                                   8,
                                   EGL_ALPHA_SIZE,
                                   8,
                                   EGL_DEPTH_SIZE,
                                   24,
                                   EGL_STENCIL_SIZE,
                                   8,
                                   EGL_COLOR_BUFFER_TYPE,
                                   EGL_RGB_BUFFER,
                                   EGL_SURFACE_TYPE,
                                   EGL_PBUFFER_BIT,
                                   EGL_RENDERABLE_TYPE,
                                   EGL_OPENGL_BIT,
                                   EGL_NONE};
  EGLConfig config;
  EGLint count = 0;
  if (!eglChooseConfig(dpy, config_attribs, &config, 1, &count) || count < 1) {
    why = "no RGBA8/depth24/stencil8 desktop-GL config (" + hex(eglGetError()) + ")";
    return EGL_NO_CONTEXT;
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    why = "eglBindAPI(EGL_OPENGL_API) failed (" + hex(eglGetError()) + ")";
    return EGL_NO_CONTEXT;
  }
  EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, nullptr);
  if (ctx == EGL_NO_CONTEXT) why = "eglCreateContext failed (" + hex(eglGetError()) + ")";
  return ctx;
}

}  // namespace

EglContext::EglContext() {
  std::string tried;
  auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  auto platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));

  // GAZELAB_EGL=surfaceless skips device enumeration (to test the fallback, or where a device misbehaves).
  const char* mode = std::getenv("GAZELAB_EGL");
  const bool devices_wanted = !(mode && std::string(mode) == "surfaceless");
  if (!devices_wanted) {
    tried += " device enumeration skipped (GAZELAB_EGL=surfaceless);";
  } else if (query_devices && platform_display) {
    EGLint n = 0;
    std::vector<EGLDeviceEXT> devices(16);
    if (query_devices(static_cast<EGLint>(devices.size()), devices.data(), &n)) {
      for (EGLint i = 0; i < n && !context_; ++i) {
        EGLDisplay dpy = platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
        EGLint major = 0, minor = 0;
        if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, &major, &minor)) {
          tried += " device " + std::to_string(i) + ": eglInitialize failed (" + hex(eglGetError()) + ");";
          continue;
        }
        std::string why;
        EGLContext ctx = create_context(dpy, why);
        if (ctx == EGL_NO_CONTEXT) {
          tried += " device " + std::to_string(i) + ": " + why + ";";
          eglTerminate(dpy);
          continue;
        }
        display_ = dpy;
        context_ = ctx;
        const char* vendor = eglQueryString(dpy, EGL_VENDOR);
        description_ = "EGL device " + std::to_string(i) + " (" + (vendor ? vendor : "unknown vendor") + ")";
      }
    } else {
      tried += " eglQueryDevicesEXT failed;";
    }
  } else {
    tried += " no EGL device enumeration extension;";
  }

  if (!context_) {
    // Mesa's surfaceless platform needs no device and no window system.
    setenv("EGL_PLATFORM", "surfaceless", 0);
    EGLDisplay dpy = platform_display ? platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr)
                                      : eglGetDisplay(EGL_DEFAULT_DISPLAY);
    EGLint major = 0, minor = 0;
    if (dpy != EGL_NO_DISPLAY && eglInitialize(dpy, &major, &minor)) {
      std::string why;
      EGLContext ctx = create_context(dpy, why);
      if (ctx != EGL_NO_CONTEXT) {
        display_ = dpy;
        context_ = ctx;
        description_ = "EGL surfaceless platform";
      } else {
        tried += " surfaceless: " + why + ";";
        eglTerminate(dpy);
      }
    } else {
      tried += " surfaceless: eglInitialize failed (" + hex(eglGetError()) + ");";
    }
  }

  if (!context_) throw std::runtime_error("no headless OpenGL context:" + tried);
  make_current();
}

EglContext::~EglContext() {
  if (display_) {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_) eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }
}

void EglContext::make_current() {
  if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
    throw std::runtime_error("eglMakeCurrent failed (" + hex(eglGetError()) + ")");
  }
}

}  // namespace gazelab
