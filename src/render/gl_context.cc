#include "render/gl_context.h"

#include <GL/osmesa.h>

#include "render/image.h"

namespace ahcsim {

namespace {
constexpr int kPlaceholderSize_px = 16;
}

GlContext::GlContext() : placeholder_(4 * kPlaceholderSize_px * kPlaceholderSize_px) {
  // RGBA, 24-bit depth, 8-bit stencil (MuJoCo's shadows and reflections need both).
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!context_) throw RenderError("OSMesa: cannot create an OpenGL context");
  MakeCurrent();
}

GlContext::~GlContext() {
  OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

void GlContext::MakeCurrent() {
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), placeholder_.data(),
                         GL_UNSIGNED_BYTE, kPlaceholderSize_px, kPlaceholderSize_px))
    throw RenderError("OSMesa: cannot make the OpenGL context current");
}

}  // namespace ahcsim
