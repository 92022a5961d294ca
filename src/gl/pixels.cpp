#include "gl/pixels_p.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace rastrum::gl {

namespace {

struct TypeInfo {
  int bytes = 0;   // of one element (a whole group for packed types)
  int packed = 0;  // components in one packed element, 0 for plain types
  bool is_signed = false;
  bool is_float = false;
};

TypeInfo type_info(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE:
      return {1, 0, false, false};
    case GL_BYTE:
      return {1, 0, true, false};
    case GL_UNSIGNED_SHORT:
      return {2, 0, false, false};
    case GL_SHORT:
      return {2, 0, true, false};
    case GL_UNSIGNED_INT:
      return {4, 0, false, false};
    case GL_INT:
      return {4, 0, true, false};
    case GL_FLOAT:
      return {4, 0, false, true};
    case GL_UNSIGNED_BYTE_3_3_2:
    case GL_UNSIGNED_BYTE_2_3_3_REV:
      return {1, 3, false, false};
    case GL_UNSIGNED_SHORT_5_6_5:
    case GL_UNSIGNED_SHORT_5_6_5_REV:
      return {2, 3, false, false};
    case GL_UNSIGNED_SHORT_4_4_4_4:
    case GL_UNSIGNED_SHORT_4_4_4_4_REV:
    case GL_UNSIGNED_SHORT_5_5_5_1:
    case GL_UNSIGNED_SHORT_1_5_5_5_REV:
      return {2, 4, false, false};
    case GL_UNSIGNED_INT_8_8_8_8:
    case GL_UNSIGNED_INT_8_8_8_8_REV:
    case GL_UNSIGNED_INT_10_10_10_2:
    case GL_UNSIGNED_INT_2_10_10_10_REV:
      return {4, 4, false, false};
    default:
      return {};
  }
}

// Bit fields of a packed type, first component first: {shift, bits}.
struct Field {
  int shift, bits;
};
int packed_fields(GLenum type, Field (&f)[4]) {
  switch (type) {
    case GL_UNSIGNED_BYTE_3_3_2:
      f[0] = {5, 3}, f[1] = {2, 3}, f[2] = {0, 2};
      return 3;
    case GL_UNSIGNED_BYTE_2_3_3_REV:
      f[0] = {0, 3}, f[1] = {3, 3}, f[2] = {6, 2};
      return 3;
    case GL_UNSIGNED_SHORT_5_6_5:
      f[0] = {11, 5}, f[1] = {5, 6}, f[2] = {0, 5};
      return 3;
    case GL_UNSIGNED_SHORT_5_6_5_REV:
      f[0] = {0, 5}, f[1] = {5, 6}, f[2] = {11, 5};
      return 3;
    case GL_UNSIGNED_SHORT_4_4_4_4:
      f[0] = {12, 4}, f[1] = {8, 4}, f[2] = {4, 4}, f[3] = {0, 4};
      return 4;
    case GL_UNSIGNED_SHORT_4_4_4_4_REV:
      f[0] = {0, 4}, f[1] = {4, 4}, f[2] = {8, 4}, f[3] = {12, 4};
      return 4;
    case GL_UNSIGNED_SHORT_5_5_5_1:
      f[0] = {11, 5}, f[1] = {6, 5}, f[2] = {1, 5}, f[3] = {0, 1};
      return 4;
    case GL_UNSIGNED_SHORT_1_5_5_5_REV:
      f[0] = {0, 5}, f[1] = {5, 5}, f[2] = {10, 5}, f[3] = {15, 1};
      return 4;
    case GL_UNSIGNED_INT_8_8_8_8:
      f[0] = {24, 8}, f[1] = {16, 8}, f[2] = {8, 8}, f[3] = {0, 8};
      return 4;
    case GL_UNSIGNED_INT_8_8_8_8_REV:
      f[0] = {0, 8}, f[1] = {8, 8}, f[2] = {16, 8}, f[3] = {24, 8};
      return 4;
    case GL_UNSIGNED_INT_10_10_10_2:
      f[0] = {22, 10}, f[1] = {12, 10}, f[2] = {2, 10}, f[3] = {0, 2};
      return 4;
    case GL_UNSIGNED_INT_2_10_10_10_REV:
      f[0] = {0, 10}, f[1] = {10, 10}, f[2] = {20, 10}, f[3] = {30, 2};
      return 4;
    default:
      return 0;
  }
}

// Which RGBA component each of the format's components is (L: -1, for red, green, blue).
int format_targets(GLenum format, int (&t)[4]) {
  switch (format) {
    case GL_RED:
      t[0] = 0;
      return 1;
    case GL_GREEN:
      t[0] = 1;
      return 1;
    case GL_BLUE:
      t[0] = 2;
      return 1;
    case GL_ALPHA:
      t[0] = 3;
      return 1;
    case GL_LUMINANCE:
      t[0] = -1;
      return 1;
    case GL_LUMINANCE_ALPHA:
      t[0] = -1, t[1] = 3;
      return 2;
    case GL_RGB:
      t[0] = 0, t[1] = 1, t[2] = 2;
      return 3;
    case GL_BGR:
      t[0] = 2, t[1] = 1, t[2] = 0;
      return 3;
    case GL_RGBA:
      t[0] = 0, t[1] = 1, t[2] = 2, t[3] = 3;
      return 4;
    case GL_BGRA:
      t[0] = 2, t[1] = 1, t[2] = 0, t[3] = 3;
      return 4;
    default:
      return 0;
  }
}

struct Layout {
  std::size_t row_bytes = 0, group_bytes = 0, start = 0;
  int element_bytes = 0;
};

Layout layout_of(const PixelStoreModes& m, int width, GLenum format, GLenum type) {
  const TypeInfo ti = type_info(type);
  const int n = ti.packed != 0 ? 1 : color_format_components(format);
  const std::size_t s = std::size_t(ti.bytes);
  const std::size_t l = std::size_t(m.row_length > 0 ? m.row_length : width);
  const std::size_t a = std::size_t(std::max(1, m.alignment));
  Layout out;
  out.element_bytes = ti.bytes;
  out.group_bytes = s * std::size_t(n);
  const std::size_t raw = out.group_bytes * l;
  out.row_bytes = s >= a ? raw : (raw + a - 1) / a * a;
  out.start = std::size_t(std::max(0, m.skip_pixels)) * out.group_bytes +
              std::size_t(std::max(0, m.skip_rows)) * out.row_bytes;
  return out;
}

std::uint32_t read_element(const unsigned char* p, int bytes, bool swap) {
  unsigned char b[4] = {0, 0, 0, 0};
  std::memcpy(b, p, std::size_t(bytes));
  if (swap) std::reverse(b, b + bytes);
  std::uint32_t v = 0;
  if (bytes == 1) v = b[0];
  if (bytes == 2) {
    std::uint16_t h;
    std::memcpy(&h, b, 2);
    v = h;
  }
  if (bytes == 4) std::memcpy(&v, b, 4);
  return v;
}

void write_element(unsigned char* p, int bytes, bool swap, std::uint32_t v) {
  unsigned char b[4];
  if (bytes == 1) b[0] = std::uint8_t(v);
  if (bytes == 2) {
    const std::uint16_t h = std::uint16_t(v);
    std::memcpy(b, &h, 2);
  }
  if (bytes == 4) std::memcpy(b, &v, 4);
  if (swap) std::reverse(b, b + bytes);
  std::memcpy(p, b, std::size_t(bytes));
}

// A plain element as a float (GL 1.3 table 2.9: unsigned c / (2^n - 1), signed
// (2c + 1) / (2^n - 1)).
float element_value(std::uint32_t raw, const TypeInfo& ti) {
  if (ti.is_float) {
    float f;
    std::memcpy(&f, &raw, 4);
    return f;
  }
  const int bits = 8 * ti.bytes;
  const double max = std::ldexp(1.0, bits) - 1;
  if (!ti.is_signed) return float(double(raw) / max);
  std::int64_t c = raw;
  if (raw & (std::uint32_t(1) << (bits - 1))) c -= std::int64_t(1) << bits;
  return float((2.0 * double(c) + 1) / max);
}

std::uint32_t element_raw(float v, const TypeInfo& ti) {
  if (ti.is_float) {
    std::uint32_t r;
    std::memcpy(&r, &v, 4);
    return r;
  }
  const int bits = 8 * ti.bytes;
  const double max = std::ldexp(1.0, bits) - 1;
  const double c = std::clamp(double(v), ti.is_signed ? -1.0 : 0.0, 1.0);
  if (!ti.is_signed) return std::uint32_t(std::llround(c * max));
  // (2c + 1) / max = v: the nearest c.
  const std::int64_t q = std::llround((c * max - 1) / 2);
  return std::uint32_t(q) & std::uint32_t(max);
}

}  // namespace

int color_format_components(GLenum format) {
  int t[4];
  return format_targets(format, t);
}

GLenum check_color_format_type(GLenum format, GLenum type) {
  const TypeInfo ti = type_info(type);
  if (ti.bytes == 0 || color_format_components(format) == 0) return GL_INVALID_ENUM;
  if (ti.packed != 0 && ti.packed != color_format_components(format)) return GL_INVALID_OPERATION;
  return GL_NO_ERROR;
}

std::size_t image_span(const PixelStoreModes& modes, int width, int height, GLenum format,
                       GLenum type) {
  if (width <= 0 || height <= 0) return 0;
  const Layout l = layout_of(modes, width, format, type);
  return l.start + std::size_t(height - 1) * l.row_bytes + std::size_t(width) * l.group_bytes;
}

std::vector<float> unpack_color_image(const PixelStoreModes& modes, int width, int height,
                                      GLenum format, GLenum type, const void* data) {
  std::vector<float> out(std::size_t(width) * std::size_t(height) * 4, 0.0f);
  for (std::size_t k = 3; k < out.size(); k += 4)
    out[k] = 1;
  if (data == nullptr) return out;
  const TypeInfo ti = type_info(type);
  const Layout l = layout_of(modes, width, format, type);
  int targets[4];
  const int n = format_targets(format, targets);
  const bool swap = modes.swap_bytes && ti.bytes > 1;
  const auto* base = static_cast<const unsigned char*>(data) + l.start;
  Field fields[4];
  const int packed = packed_fields(type, fields);
  for (int j = 0; j < height; ++j) {
    const unsigned char* row = base + std::size_t(j) * l.row_bytes;
    for (int i = 0; i < width; ++i) {
      const unsigned char* group = row + std::size_t(i) * l.group_bytes;
      float* px = &out[(std::size_t(j) * std::size_t(width) + std::size_t(i)) * 4];
      float values[4] = {0, 0, 0, 0};
      if (packed != 0) {
        const std::uint32_t raw = read_element(group, ti.bytes, swap);
        for (int c = 0; c < packed; ++c) {
          const std::uint32_t mask = (std::uint32_t(1) << fields[c].bits) - 1;
          values[c] = float(double((raw >> fields[c].shift) & mask) / double(mask));
        }
      } else {
        for (int c = 0; c < n; ++c) {
          const std::uint32_t raw =
              read_element(group + std::size_t(c) * std::size_t(ti.bytes), ti.bytes, swap);
          values[c] = element_value(raw, ti);
        }
      }
      for (int c = 0; c < n; ++c) {
        if (targets[c] < 0) {
          px[0] = px[1] = px[2] = values[c];
        } else {
          px[targets[c]] = values[c];
        }
      }
    }
  }
  return out;
}

void pack_color_image(const PixelStoreModes& modes, int width, int height, GLenum format,
                      GLenum type, const float* rgba, void* data) {
  const TypeInfo ti = type_info(type);
  const Layout l = layout_of(modes, width, format, type);
  int targets[4];
  const int n = format_targets(format, targets);
  const bool swap = modes.swap_bytes && ti.bytes > 1;
  auto* base = static_cast<unsigned char*>(data) + l.start;
  Field fields[4];
  const int packed = packed_fields(type, fields);
  for (int j = 0; j < height; ++j) {
    unsigned char* row = base + std::size_t(j) * l.row_bytes;
    for (int i = 0; i < width; ++i) {
      unsigned char* group = row + std::size_t(i) * l.group_bytes;
      const float* px = &rgba[(std::size_t(j) * std::size_t(width) + std::size_t(i)) * 4];
      float values[4];
      for (int c = 0; c < n; ++c) {
        const float v = targets[c] < 0 ? px[0] + px[1] + px[2] : px[targets[c]];
        values[c] = std::clamp(v, 0.0f, 1.0f);
      }
      if (packed != 0) {
        std::uint32_t raw = 0;
        for (int c = 0; c < packed; ++c) {
          const std::uint32_t mask = (std::uint32_t(1) << fields[c].bits) - 1;
          raw |= std::uint32_t(std::lround(double(values[c]) * mask)) << fields[c].shift;
        }
        write_element(group, ti.bytes, swap, raw);
      } else {
        for (int c = 0; c < n; ++c) {
          write_element(group + std::size_t(c) * std::size_t(ti.bytes), ti.bytes, swap,
                        element_raw(values[c], ti));
        }
      }
    }
  }
}

namespace {

// The largest raw value of component c of `type` (0 for floats).
double raw_max(GLenum type, int c) {
  Field fields[4];
  if (packed_fields(type, fields) != 0) return double((1u << fields[c].bits) - 1);
  const TypeInfo ti = type_info(type);
  if (ti.is_float) return 0;
  const int bits = 8 * ti.bytes - (ti.is_signed ? 1 : 0);
  return std::ldexp(1.0, bits) - 1;
}

}  // namespace

bool is_float_type(GLenum type) {
  return type_info(type).is_float;
}

double raw_to_unit(GLenum type, int c, double raw) {
  const TypeInfo ti = type_info(type);
  if (ti.is_float) return raw;
  if (ti.packed != 0 || !ti.is_signed) return raw / raw_max(type, c);
  return (2 * raw + 1) / (2 * raw_max(type, c) + 1);
}

double unit_to_raw(GLenum type, int c, double unit) {
  const TypeInfo ti = type_info(type);
  if (ti.is_float) return unit;
  const double max = raw_max(type, c);
  if (ti.packed != 0 || !ti.is_signed) return std::round(std::clamp(unit, 0.0, 1.0) * max);
  return std::round((std::clamp(unit, -1.0, 1.0) * (2 * max + 1) - 1) / 2);
}

std::vector<double> read_raw_components(const PixelStoreModes& modes, int width, int height,
                                        GLenum format, GLenum type, const void* data) {
  const int n = color_format_components(format);
  std::vector<double> out(std::size_t(width) * std::size_t(height) * std::size_t(n), 0.0);
  const TypeInfo ti = type_info(type);
  const Layout l = layout_of(modes, width, format, type);
  const bool swap = modes.swap_bytes && ti.bytes > 1;
  const auto* base = static_cast<const unsigned char*>(data) + l.start;
  Field fields[4];
  const int packed = packed_fields(type, fields);
  std::size_t k = 0;
  for (int j = 0; j < height; ++j) {
    const unsigned char* row = base + std::size_t(j) * l.row_bytes;
    for (int i = 0; i < width; ++i) {
      const unsigned char* group = row + std::size_t(i) * l.group_bytes;
      if (packed != 0) {
        const std::uint32_t raw = read_element(group, ti.bytes, swap);
        for (int c = 0; c < n; ++c) {
          const std::uint32_t mask = (std::uint32_t(1) << fields[c].bits) - 1;
          out[k++] = double((raw >> fields[c].shift) & mask);
        }
        continue;
      }
      for (int c = 0; c < n; ++c) {
        const std::uint32_t raw =
            read_element(group + std::size_t(c) * std::size_t(ti.bytes), ti.bytes, swap);
        if (ti.is_float) {
          float f;
          std::memcpy(&f, &raw, 4);
          out[k++] = f;
        } else if (ti.is_signed) {
          const int bits = 8 * ti.bytes;
          std::int64_t v = raw;
          if (raw & (std::uint32_t(1) << (bits - 1))) v -= std::int64_t(1) << bits;
          out[k++] = double(v);
        } else {
          out[k++] = double(raw);
        }
      }
    }
  }
  return out;
}

void write_raw_components(const PixelStoreModes& modes, int width, int height, GLenum format,
                          GLenum type, const double* raw, void* data) {
  const int n = color_format_components(format);
  const TypeInfo ti = type_info(type);
  const Layout l = layout_of(modes, width, format, type);
  const bool swap = modes.swap_bytes && ti.bytes > 1;
  auto* base = static_cast<unsigned char*>(data) + l.start;
  Field fields[4];
  const int packed = packed_fields(type, fields);
  std::size_t k = 0;
  for (int j = 0; j < height; ++j) {
    unsigned char* row = base + std::size_t(j) * l.row_bytes;
    for (int i = 0; i < width; ++i) {
      unsigned char* group = row + std::size_t(i) * l.group_bytes;
      if (packed != 0) {
        std::uint32_t word = 0;
        for (int c = 0; c < n; ++c) {
          const std::uint32_t mask = (std::uint32_t(1) << fields[c].bits) - 1;
          word |= (std::uint32_t(std::llround(std::clamp(raw[k++], 0.0, double(mask)))) & mask)
                  << fields[c].shift;
        }
        write_element(group, ti.bytes, swap, word);
        continue;
      }
      for (int c = 0; c < n; ++c) {
        const double v = raw[k++];
        std::uint32_t word;
        if (ti.is_float) {
          const float f = float(v);
          std::memcpy(&word, &f, 4);
        } else {
          const double lo = ti.is_signed ? -std::ldexp(1.0, 8 * ti.bytes - 1) : 0.0;
          const double hi = ti.is_signed ? std::ldexp(1.0, 8 * ti.bytes - 1) - 1
                                         : std::ldexp(1.0, 8 * ti.bytes) - 1;
          word = std::uint32_t(std::int64_t(std::llround(std::clamp(v, lo, hi))));
        }
        write_element(group + std::size_t(c) * std::size_t(ti.bytes), ti.bytes, swap, word);
      }
    }
  }
}

// ---- Index, stencil and depth groups ---------------------------------------------------

namespace {

bool is_single_format(GLenum format) {
  return format == GL_COLOR_INDEX || format == GL_STENCIL_INDEX || format == GL_DEPTH_COMPONENT;
}

// A GL_BITMAP rectangle: rows of whole bytes padded to the alignment, bits counted from
// the skipped pixels, most significant first unless GL_*_LSB_FIRST.
struct BitLayout {
  std::size_t row_bytes = 0, start = 0;
  std::size_t first_bit = 0;
};
BitLayout bit_layout(const PixelStoreModes& m, int width) {
  const std::size_t l = std::size_t(m.row_length > 0 ? m.row_length : width);
  const std::size_t a = std::size_t(std::max(1, m.alignment));
  BitLayout out;
  out.row_bytes = ((l + 7) / 8 + a - 1) / a * a;
  out.start = std::size_t(std::max(0, m.skip_rows)) * out.row_bytes;
  out.first_bit = std::size_t(std::max(0, m.skip_pixels));
  return out;
}
int bit_shift(const PixelStoreModes& m, std::size_t bit) {
  return m.lsb_first ? int(bit % 8) : 7 - int(bit % 8);
}

// Table 4.8 of GL 1.3: the mask an index is packed with.
std::int64_t index_mask(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE:
      return 0xFF;
    case GL_BYTE:
      return 0x7F;
    case GL_UNSIGNED_SHORT:
      return 0xFFFF;
    case GL_SHORT:
      return 0x7FFF;
    case GL_UNSIGNED_INT:
      return 0xFFFFFFFFll;
    case GL_INT:
      return 0x7FFFFFFF;
    default:
      return 1;  // GL_BITMAP
  }
}

}  // namespace

GLenum check_single_format_type(GLenum format, GLenum type) {
  if (!is_single_format(format)) return GL_INVALID_ENUM;
  if (type == GL_BITMAP) return format == GL_DEPTH_COMPONENT ? GL_INVALID_ENUM : GL_NO_ERROR;
  const TypeInfo ti = type_info(type);
  if (ti.bytes == 0) return GL_INVALID_ENUM;
  if (ti.packed != 0) return GL_INVALID_OPERATION;
  return GL_NO_ERROR;
}

GLenum check_pixel_format_type(GLenum format, GLenum type) {
  if (is_single_format(format)) return check_single_format_type(format, type);
  if (type == GL_BITMAP) return GL_INVALID_ENUM;  // only the index formats take bitmaps
  return check_color_format_type(format, type);
}

std::size_t single_image_span(const PixelStoreModes& modes, int width, int height, GLenum type) {
  if (width <= 0 || height <= 0) return 0;
  if (type == GL_BITMAP) {
    const BitLayout b = bit_layout(modes, width);
    return b.start + std::size_t(height - 1) * b.row_bytes +
           (b.first_bit + std::size_t(width) + 7) / 8;
  }
  return image_span(modes, width, height, GL_RED, type);
}

std::vector<double> unpack_index_image(const PixelStoreModes& modes, int width, int height,
                                       GLenum type, const void* data) {
  const std::size_t count = std::size_t(width) * std::size_t(height);
  if (data == nullptr) return std::vector<double>(count, 0.0);
  if (type != GL_BITMAP) return read_raw_components(modes, width, height, GL_RED, type, data);
  std::vector<double> out(count, 0.0);
  const BitLayout b = bit_layout(modes, width);
  const auto* base = static_cast<const unsigned char*>(data) + b.start;
  for (int j = 0; j < height; ++j) {
    const unsigned char* row = base + std::size_t(j) * b.row_bytes;
    for (int i = 0; i < width; ++i) {
      const std::size_t bit = b.first_bit + std::size_t(i);
      out[std::size_t(j) * std::size_t(width) + std::size_t(i)] =
          (row[bit / 8] >> bit_shift(modes, bit)) & 1;
    }
  }
  return out;
}

std::vector<float> unpack_depth_image(const PixelStoreModes& modes, int width, int height,
                                      GLenum type, const void* data) {
  const std::vector<double> raw = unpack_index_image(modes, width, height, type, data);
  std::vector<float> out(raw.size());
  for (std::size_t k = 0; k < raw.size(); ++k)
    out[k] = float(raw_to_unit(type, 0, raw[k]));
  return out;
}

void pack_index_image(const PixelStoreModes& modes, int width, int height, GLenum type,
                      const std::int64_t* indices, void* data) {
  const std::size_t count = std::size_t(width) * std::size_t(height);
  if (type == GL_BITMAP) {
    const BitLayout b = bit_layout(modes, width);
    auto* base = static_cast<unsigned char*>(data) + b.start;
    for (int j = 0; j < height; ++j) {
      unsigned char* row = base + std::size_t(j) * b.row_bytes;
      for (int i = 0; i < width; ++i) {
        const std::size_t bit = b.first_bit + std::size_t(i);
        const auto m = static_cast<unsigned char>(1u << bit_shift(modes, bit));
        if (indices[std::size_t(j) * std::size_t(width) + std::size_t(i)] & 1) {
          row[bit / 8] |= m;
        } else {
          row[bit / 8] &= static_cast<unsigned char>(~m);
        }
      }
    }
    return;
  }
  std::vector<double> raw(count);
  const bool is_float = type_info(type).is_float;
  for (std::size_t k = 0; k < count; ++k)
    raw[k] = is_float ? double(indices[k]) : double(indices[k] & index_mask(type));
  write_raw_components(modes, width, height, GL_RED, type, raw.data(), data);
}

void pack_depth_image(const PixelStoreModes& modes, int width, int height, GLenum type,
                      const float* depth, void* data) {
  const std::size_t count = std::size_t(width) * std::size_t(height);
  std::vector<double> raw(count);
  for (std::size_t k = 0; k < count; ++k)
    raw[k] = unit_to_raw(type, 0, std::clamp(double(depth[k]), 0.0, 1.0));
  write_raw_components(modes, width, height, GL_RED, type, raw.data(), data);
}

// ---- The pixel transfer --------------------------------------------------------------

namespace {

constexpr int kIToR = GL_PIXEL_MAP_I_TO_R - GL_PIXEL_MAP_I_TO_I;
constexpr int kRToR = GL_PIXEL_MAP_R_TO_R - GL_PIXEL_MAP_I_TO_I;
constexpr int kSToS = GL_PIXEL_MAP_S_TO_S - GL_PIXEL_MAP_I_TO_I;

// The index after GL_INDEX_SHIFT and GL_INDEX_OFFSET, as an integer (a shift right drops
// bits, so the floor).
std::int64_t shifted_index(const PixelTransfer& t, double index) {
  const double v = std::ldexp(index, std::clamp(t.index_shift, -64, 64)) + t.index_offset;
  if (!(v == v)) return 0;
  return std::int64_t(std::floor(std::clamp(v, -9.0e18, 9.0e18)));
}

// Entry `index` of a table whose size is a power of two: the index masked by size - 1.
float masked_entry(const std::vector<float>& table, std::int64_t index) {
  return table[std::size_t(index & std::int64_t(table.size() - 1))];
}

}  // namespace

void transfer_rgba(const PixelTransfer& t, float* rgba, std::size_t pixels) {
  for (std::size_t p = 0; p < pixels; ++p) {
    float* px = rgba + p * 4;
    for (int c = 0; c < 4; ++c) {
      float v = px[c] * t.scale[std::size_t(c)] + t.bias[std::size_t(c)];
      if (t.map_color) {
        // The component clamped, scaled to the table's last index and rounded.
        const std::vector<float>& table = t.maps[std::size_t(kRToR + c)];
        const double at = std::clamp(double(v), 0.0, 1.0) * double(table.size() - 1);
        v = table[std::size_t(std::lround(at))];
      }
      px[c] = std::clamp(v, 0.0f, 1.0f);
    }
  }
}

std::vector<float> transfer_color_index(const PixelTransfer& t, const double* indices,
                                        std::size_t count) {
  std::vector<float> out(count * 4);
  for (std::size_t k = 0; k < count; ++k) {
    const std::int64_t index = shifted_index(t, indices[k]);
    for (int c = 0; c < 4; ++c)
      out[k * 4 + std::size_t(c)] =
          std::clamp(masked_entry(t.maps[std::size_t(kIToR + c)], index), 0.0f, 1.0f);
  }
  return out;
}

std::int64_t transfer_stencil_index(const PixelTransfer& t, double index) {
  const std::int64_t v = shifted_index(t, index);
  if (!t.map_stencil) return v;
  const float mapped = masked_entry(t.maps[std::size_t(kSToS)], v);
  return std::int64_t(std::llround(std::clamp(double(mapped), -9.0e18, 9.0e18)));
}

float transfer_depth(const PixelTransfer& t, float depth) {
  return std::clamp(depth * t.depth_scale + t.depth_bias, 0.0f, 1.0f);
}

}  // namespace rastrum::gl
