// Display lists and vertex arrays.
#include <algorithm>
#include <cstring>

#include "gl/state_p.hpp"

namespace rastrum::gl {

// ---- Display lists ----------------------------------------------------------------------

GLuint Context::GenLists(GLsizei range) {
  State& s = *state_;
  if (s.refuse_inside_begin_end()) return 0;
  if (range < 0) {
    s.set_error(GL_INVALID_VALUE);
    return 0;
  }
  if (range == 0) return 0;
  // The first run of `range` unused names; names are reserved by an empty list.
  GLuint start = 1;
  for (;;) {
    if (std::uint64_t(start) + std::uint64_t(range) > 0xFFFFFFFFull) {
      s.set_error(GL_OUT_OF_MEMORY);
      return 0;
    }
    GLuint used = 0;
    for (GLuint k = 0; k < GLuint(range); ++k) {
      if (s.lists.count(start + k) != 0) {
        used = start + k;
        break;
      }
    }
    if (used == 0) break;
    start = used + 1;
  }
  for (GLuint k = 0; k < GLuint(range); ++k)
    s.lists[start + k] = {};
  return start;
}

void Context::NewList(GLuint list, GLenum mode) {
  State& s = *state_;
  if (s.refuse_inside_begin_end()) return;
  if (list == 0) return s.set_error(GL_INVALID_VALUE);
  if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE) return s.set_error(GL_INVALID_ENUM);
  if (s.compiling_list != 0) return s.set_error(GL_INVALID_OPERATION);
  s.compiling_list = list;
  s.list_mode = mode;
  s.compiling_ops.clear();
}

void Context::EndList() {
  State& s = *state_;
  if (s.refuse_inside_begin_end()) return;
  if (s.compiling_list == 0) return s.set_error(GL_INVALID_OPERATION);
  s.lists[s.compiling_list] = std::move(s.compiling_ops);
  s.compiling_ops.clear();
  s.compiling_list = 0;
}

void Context::CallList(GLuint list) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.CallList(list); })) return;
  if (s.replay_depth >= kMaxListNesting) return;  // GL: deeper calls are ignored
  auto it = s.lists.find(list);
  if (it == s.lists.end() || it->second.empty()) return;
  // Lists are not changed while one executes (glNewList, glEndList and glDeleteLists are
  // never compiled into lists), so the reference stays valid.
  const std::vector<ListOp>& ops = it->second;
  ++s.replay_depth;
  for (const ListOp& op : ops)
    op(*this);
  --s.replay_depth;
}

void Context::CallLists(GLsizei n, GLenum type, const void* lists) {
  State& s = *state_;
  if (n < 0) {
    if (!s.recording()) s.set_error(GL_INVALID_VALUE);
    return;
  }
  std::vector<GLuint> offsets(static_cast<std::size_t>(n));
  const auto* bytes = static_cast<const GLubyte*>(lists);
  for (GLsizei i = 0; i < n; ++i) {
    GLuint v = 0;
    switch (type) {
      case GL_BYTE:
        v = GLuint(GLint(static_cast<const GLbyte*>(lists)[i]));
        break;
      case GL_UNSIGNED_BYTE:
        v = bytes[i];
        break;
      case GL_SHORT:
        v = GLuint(GLint(static_cast<const GLshort*>(lists)[i]));
        break;
      case GL_UNSIGNED_SHORT:
        v = static_cast<const GLushort*>(lists)[i];
        break;
      case GL_INT:
        v = GLuint(static_cast<const GLint*>(lists)[i]);
        break;
      case GL_UNSIGNED_INT:
        v = static_cast<const GLuint*>(lists)[i];
        break;
      case GL_FLOAT:
        v = GLuint(static_cast<const GLfloat*>(lists)[i]);
        break;
      case GL_2_BYTES:
        v = GLuint(bytes[2 * i]) << 8 | bytes[2 * i + 1];
        break;
      case GL_3_BYTES:
        v = GLuint(bytes[3 * i]) << 16 | GLuint(bytes[3 * i + 1]) << 8 | bytes[3 * i + 2];
        break;
      case GL_4_BYTES:
        v = GLuint(bytes[4 * i]) << 24 | GLuint(bytes[4 * i + 1]) << 16 |
            GLuint(bytes[4 * i + 2]) << 8 | bytes[4 * i + 3];
        break;
      default:
        if (!s.recording()) s.set_error(GL_INVALID_ENUM);
        return;
    }
    offsets[std::size_t(i)] = v;
  }
  // The list base is added when the command executes, so lists keep offsets.
  if (record(s, [offsets](Context& c) {
        c.CallLists(GLsizei(offsets.size()), GL_UNSIGNED_INT, offsets.data());
      })) {
    return;
  }
  for (GLuint offset : offsets)
    CallList(s.server.list_base + offset);
}

void Context::DeleteLists(GLuint list, GLsizei range) {
  State& s = *state_;
  if (s.refuse_inside_begin_end()) return;
  if (range < 0) return s.set_error(GL_INVALID_VALUE);
  for (GLsizei k = 0; k < range; ++k)
    s.lists.erase(list + GLuint(k));
}

GLboolean Context::IsList(GLuint list) {
  State& s = *state_;
  if (s.refuse_inside_begin_end()) return GL_FALSE;
  return s.lists.count(list) != 0 ? GL_TRUE : GL_FALSE;
}

void Context::ListBase(GLuint base) {
  State& s = *state_;
  if (record(s, [=](Context& c) { c.ListBase(base); })) return;
  if (s.refuse_inside_begin_end()) return;
  s.server.list_base = base;
}

// ---- Vertex arrays ----------------------------------------------------------------------

namespace {

int type_size(GLenum type) {
  switch (type) {
    case GL_BYTE:
    case GL_UNSIGNED_BYTE:
      return 1;
    case GL_SHORT:
    case GL_UNSIGNED_SHORT:
      return 2;
    case GL_INT:
    case GL_UNSIGNED_INT:
    case GL_FLOAT:
      return 4;
    case GL_DOUBLE:
      return 8;
    default:
      return 0;
  }
}

std::size_t stride_of(const ClientArray& a) {
  return a.stride != 0 ? std::size_t(a.stride) : std::size_t(a.size * type_size(a.type));
}

// Component k of element i; `normalized` maps integers to [0, 1] or [-1, 1] as GL maps
// colours and normals (GL 1.5 table 2.9).
float fetch(const ClientArray& a, std::size_t i, int k, bool normalized) {
  const auto* base = static_cast<const unsigned char*>(a.pointer) + i * stride_of(a);
  const unsigned char* p = base + std::size_t(k * type_size(a.type));
  auto load = [p](auto v) {
    std::memcpy(&v, p, sizeof v);
    return v;
  };
  switch (a.type) {
    case GL_BYTE: {
      const double v = load(GLbyte{});
      return float(normalized ? (2 * v + 1) / 255.0 : v);
    }
    case GL_UNSIGNED_BYTE: {
      const double v = load(GLubyte{});
      return float(normalized ? v / 255.0 : v);
    }
    case GL_SHORT: {
      const double v = load(GLshort{});
      return float(normalized ? (2 * v + 1) / 65535.0 : v);
    }
    case GL_UNSIGNED_SHORT: {
      const double v = load(GLushort{});
      return float(normalized ? v / 65535.0 : v);
    }
    case GL_INT: {
      const double v = load(GLint{});
      return float(normalized ? (2 * v + 1) / 4294967295.0 : v);
    }
    case GL_UNSIGNED_INT: {
      const double v = load(GLuint{});
      return float(normalized ? v / 4294967295.0 : v);
    }
    case GL_FLOAT:
      return load(GLfloat{});
    case GL_DOUBLE:
      return float(load(GLdouble{}));
    default:
      return 0;
  }
}

bool valid_type(GLenum type, std::initializer_list<GLenum> allowed) {
  return std::find(allowed.begin(), allowed.end(), type) != allowed.end();
}

// A client array as the pipeline's float array, converting when it is not float.
render3d::FloatArray float_view(const ClientArray& a, std::size_t count, bool normalized,
                                std::vector<float>& storage) {
  if (a.type == GL_FLOAT) return {static_cast<const float*>(a.pointer), a.size, stride_of(a)};
  storage.resize(count * std::size_t(a.size));
  for (std::size_t i = 0; i < count; ++i) {
    for (int k = 0; k < a.size; ++k) {
      storage[i * std::size_t(a.size) + std::size_t(k)] = fetch(a, i, k, normalized);
    }
  }
  return {storage.data(), a.size, 0};
}

}  // namespace

void Context::VertexPointer(GLint size, GLenum type, GLsizei stride, const void* pointer) {
  State& s = *state_;
  if (size < 2 || size > 4 || stride < 0) return s.set_error(GL_INVALID_VALUE);
  if (!valid_type(type, {GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE})) {
    return s.set_error(GL_INVALID_ENUM);
  }
  s.client.vertex = {s.client.vertex.enabled, size, type, stride, pointer};
}

void Context::NormalPointer(GLenum type, GLsizei stride, const void* pointer) {
  State& s = *state_;
  if (stride < 0) return s.set_error(GL_INVALID_VALUE);
  if (!valid_type(type, {GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE})) {
    return s.set_error(GL_INVALID_ENUM);
  }
  s.client.normal = {s.client.normal.enabled, 3, type, stride, pointer};
}

void Context::ColorPointer(GLint size, GLenum type, GLsizei stride, const void* pointer) {
  State& s = *state_;
  if (size < 3 || size > 4 || stride < 0) return s.set_error(GL_INVALID_VALUE);
  if (!valid_type(type, {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT,
                         GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE})) {
    return s.set_error(GL_INVALID_ENUM);
  }
  s.client.color = {s.client.color.enabled, size, type, stride, pointer};
}

void Context::TexCoordPointer(GLint size, GLenum type, GLsizei stride, const void* pointer) {
  State& s = *state_;
  if (size < 1 || size > 4 || stride < 0) return s.set_error(GL_INVALID_VALUE);
  if (!valid_type(type, {GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE})) {
    return s.set_error(GL_INVALID_ENUM);
  }
  s.client.texcoord = {s.client.texcoord.enabled, size, type, stride, pointer};
}

void Context::EdgeFlagPointer(GLsizei stride, const void* pointer) {
  State& s = *state_;
  if (stride < 0) return s.set_error(GL_INVALID_VALUE);
  s.client.edge_flag = {s.client.edge_flag.enabled, 1, GL_UNSIGNED_BYTE, stride, pointer};
}

void Context::IndexPointer(GLenum type, GLsizei stride, const void* pointer) {
  State& s = *state_;
  if (stride < 0) return s.set_error(GL_INVALID_VALUE);
  if (!valid_type(type, {GL_UNSIGNED_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE})) {
    return s.set_error(GL_INVALID_ENUM);
  }
  // Colour-index mode is not supported; the array is state only.
  s.client.index = {s.client.index.enabled, 1, type, stride, pointer};
}

void Context::InterleavedArrays(GLenum format, GLsizei stride, const void* pointer) {
  State& s = *state_;
  if (stride < 0) return s.set_error(GL_INVALID_VALUE);
  // GL 1.5 table 2.5: which arrays are enabled, their sizes and offsets (in floats unless
  // the colour is four unsigned bytes, which take one float's space).
  struct Layout {
    GLenum format;
    bool et, ec, en;
    int st, sc, sv;
    GLenum tc;
    int pc, pn, pv, size;  // offsets and total size in bytes
  };
  constexpr int f = 4;
  static constexpr Layout kLayouts[] = {
      {GL_V2F, false, false, false, 0, 0, 2, 0, 0, 0, 0, 2 * f},
      {GL_V3F, false, false, false, 0, 0, 3, 0, 0, 0, 0, 3 * f},
      {GL_C4UB_V2F, false, true, false, 0, 4, 2, GL_UNSIGNED_BYTE, 0, 0, 1 * f, 3 * f},
      {GL_C4UB_V3F, false, true, false, 0, 4, 3, GL_UNSIGNED_BYTE, 0, 0, 1 * f, 4 * f},
      {GL_C3F_V3F, false, true, false, 0, 3, 3, GL_FLOAT, 0, 0, 3 * f, 6 * f},
      {GL_N3F_V3F, false, false, true, 0, 0, 3, 0, 0, 0, 3 * f, 6 * f},
      {GL_C4F_N3F_V3F, false, true, true, 0, 4, 3, GL_FLOAT, 0, 4 * f, 7 * f, 10 * f},
      {GL_T2F_V3F, true, false, false, 2, 0, 3, 0, 0, 0, 2 * f, 5 * f},
      {GL_T4F_V4F, true, false, false, 4, 0, 4, 0, 0, 0, 4 * f, 8 * f},
      {GL_T2F_C4UB_V3F, true, true, false, 2, 4, 3, GL_UNSIGNED_BYTE, 2 * f, 0, 3 * f, 6 * f},
      {GL_T2F_C3F_V3F, true, true, false, 2, 3, 3, GL_FLOAT, 2 * f, 0, 5 * f, 8 * f},
      {GL_T2F_N3F_V3F, true, false, true, 2, 0, 3, 0, 0, 2 * f, 5 * f, 8 * f},
      {GL_T2F_C4F_N3F_V3F, true, true, true, 2, 4, 3, GL_FLOAT, 2 * f, 6 * f, 9 * f, 12 * f},
      {GL_T4F_C4F_N3F_V4F, true, true, true, 4, 4, 4, GL_FLOAT, 4 * f, 8 * f, 11 * f, 15 * f},
  };
  const Layout* layout = nullptr;
  for (const Layout& l : kLayouts) {
    if (l.format == format) layout = &l;
  }
  if (layout == nullptr) return s.set_error(GL_INVALID_ENUM);
  const GLsizei step = stride != 0 ? stride : layout->size;
  const auto* base = static_cast<const unsigned char*>(pointer);
  ClientState& c = s.client;
  c.edge_flag.enabled = false;
  c.index.enabled = false;
  c.texcoord.enabled = layout->et;
  if (layout->et) c.texcoord = {true, layout->st, GL_FLOAT, step, base};
  c.color.enabled = layout->ec;
  if (layout->ec) c.color = {true, layout->sc, layout->tc, step, base + layout->pc};
  c.normal.enabled = layout->en;
  if (layout->en) c.normal = {true, 3, GL_FLOAT, step, base + layout->pn};
  c.vertex = {true, layout->sv, GL_FLOAT, step, base + layout->pv};
}

void Context::ArrayElement(GLint i) {
  State& s = *state_;
  if (i < 0) return;
  const ClientState& c = s.client;
  const auto at = std::size_t(i);
  // Dereferenced now, also while compiling: the calls below are what a list records.
  if (c.edge_flag.enabled && c.edge_flag.pointer != nullptr) {
    EdgeFlag(fetch(c.edge_flag, at, 0, false) != 0 ? GL_TRUE : GL_FALSE);
  }
  if (c.texcoord.enabled && c.texcoord.pointer != nullptr) {
    float t[4] = {0, 0, 0, 1};
    for (int k = 0; k < c.texcoord.size; ++k)
      t[k] = fetch(c.texcoord, at, k, false);
    TexCoord(t[0], t[1], t[2], t[3]);
  }
  if (c.color.enabled && c.color.pointer != nullptr) {
    float col[4] = {0, 0, 0, 1};
    for (int k = 0; k < c.color.size; ++k)
      col[k] = fetch(c.color, at, k, true);
    Color(col[0], col[1], col[2], col[3]);
  }
  if (c.normal.enabled && c.normal.pointer != nullptr) {
    Normal(fetch(c.normal, at, 0, true), fetch(c.normal, at, 1, true),
           fetch(c.normal, at, 2, true));
  }
  if (c.vertex.enabled && c.vertex.pointer != nullptr) {
    float v[4] = {0, 0, 0, 1};
    for (int k = 0; k < c.vertex.size; ++k)
      v[k] = fetch(c.vertex, at, k, false);
    Vertex(v[0], v[1], v[2], v[3]);
  }
}

namespace {

// Draws with the enabled client arrays directly (no display list is being compiled).
void draw_client_arrays(Context::State& s, render3d::Primitive mode, std::size_t vertices,
                        std::size_t first, std::size_t count,
                        std::span<const std::uint32_t> indices) {
  const ClientState& c = s.client;
  if (!c.vertex.enabled || c.vertex.pointer == nullptr) return;
  std::vector<float> pos, nor, col, tex;
  render3d::VertexArrays arrays;
  arrays.count = vertices;
  arrays.positions = float_view(c.vertex, vertices, false, pos);
  if (c.normal.enabled && c.normal.pointer != nullptr) {
    arrays.normals = float_view(c.normal, vertices, true, nor);
  }
  if (c.color.enabled && c.color.pointer != nullptr) {
    if (c.color.type == GL_UNSIGNED_BYTE) {
      arrays.colors8 = {static_cast<const std::uint8_t*>(c.color.pointer), c.color.size,
                        stride_of(c.color)};
    } else {
      arrays.colors = float_view(c.color, vertices, true, col);
    }
  }
  if (c.texcoord.enabled && c.texcoord.pointer != nullptr) {
    arrays.texcoords = float_view(c.texcoord, vertices, false, tex);
  }
  if (c.edge_flag.enabled && c.edge_flag.pointer != nullptr) {
    arrays.edge_flags = static_cast<const std::uint8_t*>(c.edge_flag.pointer);
    arrays.edge_flag_stride = std::size_t(c.edge_flag.stride);
  }
  render3d::DrawCall call;
  call.mode = mode;
  call.first = first;
  call.count = count;
  call.indices = indices;
  draw_arrays(s, arrays, call);
}

}  // namespace

void Context::DrawArrays(GLenum mode, GLint first, GLsizei count) {
  State& s = *state_;
  const auto primitive = primitive_from(mode);
  if (!primitive) return s.set_error(GL_INVALID_ENUM);
  if (first < 0 || count < 0) return s.set_error(GL_INVALID_VALUE);
  if (s.refuse_inside_begin_end()) return;
  if (s.recording()) {
    // Compiled as the immediate-mode calls it stands for, with the data read now.
    Begin(mode);
    for (GLsizei k = 0; k < count; ++k)
      ArrayElement(first + k);
    End();
    return;
  }
  if (count == 0) return;
  draw_client_arrays(s, *primitive, std::size_t(first) + std::size_t(count), std::size_t(first),
                     std::size_t(count), {});
}

void Context::DrawElements(GLenum mode, GLsizei count, GLenum type, const void* indices) {
  State& s = *state_;
  const auto primitive = primitive_from(mode);
  if (!primitive) return s.set_error(GL_INVALID_ENUM);
  if (type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT && type != GL_UNSIGNED_INT) {
    return s.set_error(GL_INVALID_ENUM);
  }
  if (count < 0) return s.set_error(GL_INVALID_VALUE);
  if (s.refuse_inside_begin_end()) return;
  const auto n = static_cast<std::size_t>(count);
  // Unsigned ints are used where they lie; narrower types are widened. Either way the
  // largest index bounds the vertices the draw reads, as Mesa finds it for client arrays.
  std::vector<std::uint32_t> widened;
  std::span<const std::uint32_t> index;
  if (type == GL_UNSIGNED_INT) {
    index = {static_cast<const GLuint*>(indices), n};
  } else {
    widened.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      widened[k] = type == GL_UNSIGNED_BYTE ? static_cast<const GLubyte*>(indices)[k]
                                            : static_cast<const GLushort*>(indices)[k];
    }
    index = widened;
  }
  std::uint32_t max_index = 0;
  for (const std::uint32_t v : index)
    max_index = std::max(max_index, v);
  if (s.recording()) {
    Begin(mode);
    for (const std::uint32_t v : index)
      ArrayElement(GLint(v));
    End();
    return;
  }
  if (n == 0) return;
  draw_client_arrays(s, *primitive, std::size_t(max_index) + 1, 0, n, index);
}

}  // namespace rastrum::gl
