// GLU 1.3 tessellator objects: the call sequence, properties and callbacks. The geometry is
// in tess_geometry.cpp.
//
// Call sequences follow GLU 1.3's recovery: a call made in the wrong state reports the
// missing call (GLU_TESS_MISSING_BEGIN_POLYGON and so on) and then behaves as if it had been
// made; a missing gluTessEndPolygon discards the polygon begun.
#include <GL/glu.h>

#include <cmath>
#include <new>
#include <utility>
#include <vector>

#include "glu/glu_p.hpp"
#include "glu/tess_p.hpp"

namespace {

using rastrum::glu_tess::InputVertex;

enum class State { kDormant, kInPolygon, kInContour };

using BeginFn = void(GLAPIENTRY*)(GLenum);
using BeginDataFn = void(GLAPIENTRY*)(GLenum, void*);
using VertexFn = void(GLAPIENTRY*)(void*);
using VertexDataFn = void(GLAPIENTRY*)(void*, void*);
using EndFn = void(GLAPIENTRY*)(void);
using EndDataFn = void(GLAPIENTRY*)(void*);
using EdgeFlagFn = void(GLAPIENTRY*)(GLboolean);
using EdgeFlagDataFn = void(GLAPIENTRY*)(GLboolean, void*);
using ErrorFn = void(GLAPIENTRY*)(GLenum);
using ErrorDataFn = void(GLAPIENTRY*)(GLenum, void*);
using CombineFn = void(GLAPIENTRY*)(GLdouble[3], void* [4], GLfloat[4], void**);
using CombineDataFn = void(GLAPIENTRY*)(GLdouble[3], void* [4], GLfloat[4], void**, void*);

}  // namespace

struct GLUtesselator {
  State state = State::kDormant;
  GLenum winding_rule = GLU_TESS_WINDING_ODD;
  bool boundary_only = false;
  double tolerance = 0;
  double normal[3] = {0, 0, 0};
  void* polygon_data = nullptr;
  std::vector<std::vector<InputVertex>> contours;

  BeginFn begin = nullptr;
  BeginDataFn begin_data = nullptr;
  VertexFn vertex = nullptr;
  VertexDataFn vertex_data = nullptr;
  EndFn end = nullptr;
  EndDataFn end_data = nullptr;
  EdgeFlagFn edge_flag = nullptr;
  EdgeFlagDataFn edge_flag_data = nullptr;
  ErrorFn error = nullptr;
  ErrorDataFn error_data = nullptr;
  CombineFn combine = nullptr;
  CombineDataFn combine_data = nullptr;
};

namespace {

// The _DATA form of a callback, when set, is the one called.
void report(GLUtesselator* tess, GLenum error) {
  if (tess->error_data) {
    tess->error_data(error, tess->polygon_data);
  } else if (tess->error) {
    tess->error(error);
  }
}

class CallbackSink final : public rastrum::glu_tess::Sink {
 public:
  explicit CallbackSink(GLUtesselator* tess) : tess_(tess) {}

  void* combine(const double xyz[3], void* const data[4], const float weights[4]) override {
    if (!tess_->combine && !tess_->combine_data) return nullptr;
    GLdouble coords[3] = {xyz[0], xyz[1], xyz[2]};
    void* in[4] = {data[0], data[1], data[2], data[3]};
    GLfloat w[4] = {weights[0], weights[1], weights[2], weights[3]};
    void* out = nullptr;
    if (tess_->combine_data) {
      tess_->combine_data(coords, in, w, &out, tess_->polygon_data);
    } else {
      tess_->combine(coords, in, w, &out);
    }
    return out;
  }
  void begin(GLenum type) override {
    if (tess_->begin_data) {
      tess_->begin_data(type, tess_->polygon_data);
    } else if (tess_->begin) {
      tess_->begin(type);
    }
  }
  void edge_flag(bool boundary) override {
    const GLboolean flag = boundary ? GL_TRUE : GL_FALSE;
    if (tess_->edge_flag_data) {
      tess_->edge_flag_data(flag, tess_->polygon_data);
    } else if (tess_->edge_flag) {
      tess_->edge_flag(flag);
    }
  }
  void vertex(void* data) override {
    if (tess_->vertex_data) {
      tess_->vertex_data(data, tess_->polygon_data);
    } else if (tess_->vertex) {
      tess_->vertex(data);
    }
  }
  void end() override {
    if (tess_->end_data) {
      tess_->end_data(tess_->polygon_data);
    } else if (tess_->end) {
      tess_->end();
    }
  }

 private:
  GLUtesselator* tess_;
};

void begin_polygon(GLUtesselator* tess, void* data) {
  tess->state = State::kInPolygon;
  tess->polygon_data = data;
  tess->contours.clear();
}

void begin_contour(GLUtesselator* tess) {
  tess->state = State::kInContour;
  tess->contours.emplace_back();
}

// Brings the object into `target`, reporting each call that is missing on the way.
void go_to(GLUtesselator* tess, State target) {
  while (tess->state != target) {
    if (tess->state < target) {
      if (tess->state == State::kDormant) {
        report(tess, GLU_TESS_MISSING_BEGIN_POLYGON);
        begin_polygon(tess, nullptr);
      } else {
        report(tess, GLU_TESS_MISSING_BEGIN_CONTOUR);
        begin_contour(tess);
      }
    } else if (tess->state == State::kInContour) {
      report(tess, GLU_TESS_MISSING_END_CONTOUR);
      tess->state = State::kInPolygon;
    } else {
      report(tess, GLU_TESS_MISSING_END_POLYGON);
      tess->contours.clear();
      tess->state = State::kDormant;
    }
  }
}

}  // namespace

extern "C" {

RASTRUM_GLU_EXPORT GLUtesselator* GLAPIENTRY gluNewTess(void) {
  return new (std::nothrow) GLUtesselator();
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluDeleteTess(GLUtesselator* tess) {
  if (!tess) return;
  go_to(tess, State::kDormant);
  delete tess;
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluTessBeginPolygon(GLUtesselator* tess, GLvoid* data) {
  if (!tess) return;
  go_to(tess, State::kDormant);
  begin_polygon(tess, data);
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluTessBeginContour(GLUtesselator* tess) {
  if (!tess) return;
  go_to(tess, State::kInPolygon);
  begin_contour(tess);
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluTessVertex(GLUtesselator* tess, GLdouble* location,
                                                 GLvoid* data) {
  if (!tess) return;
  go_to(tess, State::kInContour);
  if (!location) return;
  InputVertex vertex{{location[0], location[1], location[2]}, data};
  bool bad = false;
  for (double& c : vertex.xyz) {
    if (std::isnan(c)) {
      bad = true;
    } else if (c > GLU_TESS_MAX_COORD || c < -GLU_TESS_MAX_COORD) {
      // Clamped, as classic GLU does, so that every product stays finite.
      c = c > 0 ? GLU_TESS_MAX_COORD : -GLU_TESS_MAX_COORD;
      bad = true;
    }
  }
  if (bad) report(tess, GLU_TESS_COORD_TOO_LARGE);
  // A vertex without a position has no place in the polygon: it is left out.
  if (std::isnan(vertex.xyz[0]) || std::isnan(vertex.xyz[1]) || std::isnan(vertex.xyz[2])) return;
  tess->contours.back().push_back(vertex);
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluTessEndContour(GLUtesselator* tess) {
  if (!tess) return;
  go_to(tess, State::kInContour);
  tess->state = State::kInPolygon;
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluTessEndPolygon(GLUtesselator* tess) {
  if (!tess) return;
  go_to(tess, State::kInPolygon);
  tess->state = State::kDormant;
  rastrum::glu_tess::Options options;
  options.winding_rule = tess->winding_rule;
  options.boundary_only = tess->boundary_only;
  options.edge_flags = tess->edge_flag || tess->edge_flag_data;
  for (int k = 0; k < 3; ++k)
    options.normal[k] = tess->normal[k];
  CallbackSink sink(tess);
  std::vector<std::vector<InputVertex>> contours = std::move(tess->contours);
  tess->contours.clear();
  try {
    if (rastrum::glu_tess::tessellate(contours, options, sink) ==
        rastrum::glu_tess::Status::kNeedCombine)
      report(tess, GLU_TESS_NEED_COMBINE_CALLBACK);
  } catch (const std::bad_alloc&) {
    report(tess, GLU_OUT_OF_MEMORY);
  }
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluTessCallback(GLUtesselator* tess, GLenum which,
                                                   _GLUfuncptr fn) {
  if (!tess) return;
  switch (which) {
    case GLU_TESS_BEGIN:
      tess->begin = reinterpret_cast<BeginFn>(fn);
      break;
    case GLU_TESS_BEGIN_DATA:
      tess->begin_data = reinterpret_cast<BeginDataFn>(fn);
      break;
    case GLU_TESS_VERTEX:
      tess->vertex = reinterpret_cast<VertexFn>(fn);
      break;
    case GLU_TESS_VERTEX_DATA:
      tess->vertex_data = reinterpret_cast<VertexDataFn>(fn);
      break;
    case GLU_TESS_END:
      tess->end = reinterpret_cast<EndFn>(fn);
      break;
    case GLU_TESS_END_DATA:
      tess->end_data = reinterpret_cast<EndDataFn>(fn);
      break;
    case GLU_TESS_EDGE_FLAG:
      tess->edge_flag = reinterpret_cast<EdgeFlagFn>(fn);
      break;
    case GLU_TESS_EDGE_FLAG_DATA:
      tess->edge_flag_data = reinterpret_cast<EdgeFlagDataFn>(fn);
      break;
    case GLU_TESS_ERROR:
      tess->error = reinterpret_cast<ErrorFn>(fn);
      break;
    case GLU_TESS_ERROR_DATA:
      tess->error_data = reinterpret_cast<ErrorDataFn>(fn);
      break;
    case GLU_TESS_COMBINE:
      tess->combine = reinterpret_cast<CombineFn>(fn);
      break;
    case GLU_TESS_COMBINE_DATA:
      tess->combine_data = reinterpret_cast<CombineDataFn>(fn);
      break;
    default:
      report(tess, GLU_INVALID_ENUM);
      break;
  }
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluTessProperty(GLUtesselator* tess, GLenum which,
                                                   GLdouble value) {
  if (!tess) return;
  switch (which) {
    case GLU_TESS_WINDING_RULE: {
      const GLenum rule = static_cast<GLenum>(value);
      if (value != static_cast<double>(rule) ||
          (rule != GLU_TESS_WINDING_ODD && rule != GLU_TESS_WINDING_NONZERO &&
           rule != GLU_TESS_WINDING_POSITIVE && rule != GLU_TESS_WINDING_NEGATIVE &&
           rule != GLU_TESS_WINDING_ABS_GEQ_TWO)) {
        report(tess, GLU_INVALID_VALUE);
        return;
      }
      tess->winding_rule = rule;
      return;
    }
    case GLU_TESS_BOUNDARY_ONLY:
      tess->boundary_only = value != 0;
      return;
    case GLU_TESS_TOLERANCE:
      if (!(value >= 0 && value <= 1)) {
        report(tess, GLU_INVALID_VALUE);
        return;
      }
      tess->tolerance = value;
      return;
    default:
      report(tess, GLU_INVALID_ENUM);
      return;
  }
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluGetTessProperty(GLUtesselator* tess, GLenum which,
                                                      GLdouble* value) {
  if (!tess || !value) return;
  switch (which) {
    case GLU_TESS_WINDING_RULE:
      *value = tess->winding_rule;
      return;
    case GLU_TESS_BOUNDARY_ONLY:
      *value = tess->boundary_only ? GL_TRUE : GL_FALSE;
      return;
    case GLU_TESS_TOLERANCE:
      *value = tess->tolerance;
      return;
    default:
      *value = 0.0;
      report(tess, GLU_INVALID_ENUM);
      return;
  }
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluTessNormal(GLUtesselator* tess, GLdouble x, GLdouble y,
                                                 GLdouble z) {
  if (!tess) return;
  // A normal that is not finite cannot choose a plane: the polygon's own is used instead.
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) x = y = z = 0;
  tess->normal[0] = x;
  tess->normal[1] = y;
  tess->normal[2] = z;
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluBeginPolygon(GLUtesselator* tess) {
  gluTessBeginPolygon(tess, nullptr);
  gluTessBeginContour(tess);
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluNextContour(GLUtesselator* tess, GLenum /*type*/) {
  gluTessEndContour(tess);
  gluTessBeginContour(tess);
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluEndPolygon(GLUtesselator* tess) {
  gluTessEndContour(tess);
  gluTessEndPolygon(tess);
}

}  // extern "C"
