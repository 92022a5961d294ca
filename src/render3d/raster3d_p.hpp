// Triangle, line and point setup and tile rasterization with OpenGL's rules (GL 1.5
// sections 3.3 to 3.5), private to render3d.
//
// Window coordinates are snapped to fixed point with kSubpixelBits fractional bits. Edge
// functions are evaluated exactly in 64-bit integers at pixel centres (i + 1/2, j + 1/2):
// with |x|, |y| <= 2^23 in fixed point (window coordinates within [-2^14, 2^15], which the
// viewport bounds guarantee after clipping), a product of two coordinate differences is at
// most 2^48, far from 2^63.
//
// Tie rule (shared edges drawn exactly once): a pixel centre on an edge belongs to the
// triangle when the edge is a left edge (it runs downward, interior to its right) or a
// bottom edge (horizontal, interior above), in y-up window coordinates. This is Mesa
// llvmpipe's rule for GL's lower-left origin.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "rastrum/core/image.hpp"
#include "rastrum/render3d/pipeline.hpp"
#include "render3d/fragment_ops_p.hpp"
#include "render3d/texture_sampler_p.hpp"

namespace rastrum::render3d::detail {

inline constexpr int kSubpixelBits = 8;
inline constexpr std::int32_t kSubpixelOne = 1 << kSubpixelBits;
inline constexpr std::int32_t kSubpixelHalf = kSubpixelOne / 2;
inline constexpr int kTileSize = 64;
// Drawing by bands, each thread's band is every threads-th run of kBandRows rows: the
// rows of tiles, which the whole-buffer clear hands to the same threads (measured: runs of
// 32 or 16 rows, finer shares of each draw, made gears at two threads a third slower).
inline constexpr int kBandShift = 6;
inline constexpr int kBandRows = 1 << kBandShift;
inline constexpr int kMaxBandRuns = (kMaxImageSide + kBandRows - 1) / kBandRows;
static_assert(kBandRows == kTileSize);
// Drawing by bands, at most this many threads (each band sets up every primitive).
inline constexpr int kMaxBands = 4;

// Per-draw state the fragment stage reads.
struct FragmentState {
  Framebuffer* target = nullptr;
  PixelRect bounds;  // viewport meets framebuffer
  bool depth_test = false;
  bool depth_write = false;
  CompareFunc depth_func = CompareFunc::less;
  ShadeModel shade = ShadeModel::smooth;
  bool secondary = false;                   // smooth: planes 4..7 hold the secondary colour
  const LightingState* lighting = nullptr;  // phong: lit per fragment

  // The general path: fog, alpha test, blending, logic op, colour mask, stipples, polygon
  // offset, unfilled polygons or smoothing in force. Without them every primitive takes
  // the plain path (the scissor box is folded into `bounds` for both).
  bool general = false;
  FragmentOps ops;
  FogParams fog;
  const std::uint32_t* polygon_stipple = nullptr;  // 32 rows, or null when off
  bool line_stipple = false;
  int line_stipple_factor = 1;
  std::uint16_t line_stipple_pattern = 0xFFFF;
  bool offset_fill = false;  // GL_POLYGON_OFFSET_FILL with the depth test on
  float offset_factor = 0, offset_units = 0;
  bool point_smooth = false, line_smooth = false, polygon_smooth = false;

  // Texturing (general path): the texture coordinates are varyings tex_varying to
  // tex_varying + 3 (s, t, r, q).
  const Texture* texture = nullptr;
  TextureSampler sampler;  // over *texture
  TextureBase texture_base = TextureBase::rgba;
  TextureEnvMode env_mode = TextureEnvMode::modulate;
  Texel4 env_color{0, 0, 0, 0};
  int tex_varying = 0;
  bool tex_lod = false;                 // the filters depend on the level of detail
  StencilState stencil;                 // general path
  bool tex_span = false;                // textured triangles take textured_span_avx2
  float tex_width = 1, tex_height = 1;  // the base level's size, for the level of detail
};

// GL's minimum resolvable difference of a 24-bit depth buffer (the offset's unit).
inline constexpr float kDepthUnit = 1.0f / float(Framebuffer::kDepthMax);

// A vertex after the divide and the viewport transform.
struct WindowVertex {
  std::int32_t x = 0, y = 0;  // fixed point
  float z = 0;                // window depth, 0..1
  float inv_w = 1;            // 1 / w_clip
  const float* varyings = nullptr;
};

// A PixelRect inside the framebuffer (coordinates below 2^31) in half the bytes, so that
// more triangle records fit the cache between setup and rasterization.
struct CompactRect {
  std::int32_t xmin = 0, ymin = 0, xmax = -1, ymax = -1;
  CompactRect() = default;
  // Implicit both ways: records are filled from and read as PixelRects.
  CompactRect(const PixelRect& r)
      : xmin(std::int32_t(r.xmin)),
        ymin(std::int32_t(r.ymin)),
        xmax(std::int32_t(r.xmax)),
        ymax(std::int32_t(r.ymax)) {}
  operator PixelRect() const { return {xmin, ymin, xmax, ymax}; }
  bool empty() const { return xmin > xmax || ymin > ymax; }
};

struct TriangleRecord {
  std::array<std::int32_t, 3> x, y;  // fixed point, counter-clockwise
  CompactRect box;                   // pixels whose centres can be inside (in the bounds)
  float ox = 0, oy = 0;              // reference point (vertex 0) in pixels
  float z0 = 0, dzdx = 0, dzdy = 0;  // depth plane about the reference point
  std::uint32_t planes = 0;          // offset of the attribute planes in the pool
  std::uint8_t plane_count = 0;
  bool perspective = false;  // plane 0 is 1/w; the others hold attribute / w
  bool back_facing = false;
  Rgba8 flat;  // flat shading: the provoking vertex's colour
  // General path: planes of 1/w and fog / w (six floats in the pool) when fog is on.
  bool has_fog = false;
  std::uint32_t fog_planes = 0;
};
static_assert(sizeof(TriangleRecord) <= 80);

struct LineRecord {
  std::int32_t xa = 0, ya = 0, xb = 0, yb = 0;  // fixed point
  PixelRect box;
  float za = 0, zb = 0, inv_wa = 1, inv_wb = 1;
  std::uint32_t attributes = 0;  // pool offset: count values at a, then count at b
  std::uint8_t count = 0;
  int width = 1;
  bool flat_shaded = true;
  Rgba8 flat;
  float fog_a = 0, fog_b = 0;           // general path: fog value at each end
  std::uint32_t stipple_start = 0;      // the line stipple counter at the first vertex
  float smooth_width = 1;               // smooth lines: the band's width in pixels
  std::int32_t axis[4] = {0, 0, 0, 0};  // smooth lines: the segment as given (fixed point)
};

struct PointRecord {
  PixelRect square;
  float z = 0;
  Rgba8 color;
  float fog = 0;                     // general path
  float tex_s = 0, tex_t = 0;        // textured: the point's texture coordinates (divided)
  float cx = 0, cy = 0, radius = 0;  // smooth points: the disc
};

// One fragment finished at setup (a triangle whose box holds at most four pixels): its
// pixel, its depth already in the depth buffer's units, its colour. A quarter of a
// PointRecord's size: a finely tessellated mesh makes one per pixel it covers.
struct FragmentRecord {
  std::uint16_t x = 0, y = 0;  // framebuffers are at most 16,384 pixels a side
  std::uint32_t depth = 0;
  Rgba8 color;
};
static_assert(sizeof(FragmentRecord) == 12);

// Records of one chunk of primitives and, per tile, the records touching it in order.
// Chunks are set up by different workers: aligned so they share no cache line.
struct alignas(64) Chunk {
  std::vector<TriangleRecord> triangles;
  std::vector<LineRecord> lines;
  std::vector<PointRecord> points;
  std::vector<FragmentRecord> fragments;  // plain path only
  std::vector<float> pool;
  std::vector<std::vector<std::uint32_t>> bins;  // entry = kind << 30 | index
  std::vector<std::uint32_t> touched;            // tiles with a non-empty bin
  std::uint64_t rasterized = 0;
  // Drawn in order: every record goes to bins[0] in order, to be rasterized by
  // raster_in_order instead of tile by tile. With several threads each draws every
  // primitive into its own chunk, keeping only the pixels of its band: the rows of the tile
  // rows r with r % bands == band.
  bool in_order = false;
  int band = 0, bands = 1;
  std::array<std::uint8_t, kMaxBandRuns> band_of_row{};  // run of rows -> its band (no divisions)
  void set_band(int b, int count) {
    band = b;
    bands = count;
    for (int r = 0; r < kMaxBandRuns; ++r)
      band_of_row[std::size_t(r)] = std::uint8_t(r % count);
  }
};

// Whether the band of `chunk` holds a pixel of the rows y0..y1 (inside the framebuffer).
inline bool band_meets(const Chunk& chunk, std::int64_t y0, std::int64_t y1) {
  if (chunk.bands == 1) return true;
  const int r0 = int(y0 >> kBandShift), r1 = int(y1 >> kBandShift);
  if (r1 - r0 >= chunk.bands - 1) return true;
  for (int r = r0; r <= r1; ++r) {
    if (chunk.band_of_row[std::size_t(r)] == chunk.band) return true;
  }
  return false;
}

// Whether row y belongs to the band of `chunk`: the band that counts a primitive whose
// first row is y, so that every primitive is counted once over the bands.
inline bool band_holds(const Chunk& chunk, std::int64_t y) {
  return chunk.band_of_row[std::size_t(y >> kBandShift)] == chunk.band;
}

enum RecordKind : std::uint32_t {
  kTriangleRecord = 0,
  kLineRecord = 1,
  kPointRecord = 2,
  kFragmentRecord = 3
};

// A bin entry's index into its kind's records (the kind is entry >> 30).
inline std::uint32_t entry_index(std::uint32_t entry) {
  return entry & ((1u << 30) - 1);
}

struct TileGrid {
  int columns = 0, rows = 0;
  int count() const { return columns * rows; }
};

// The tiles that cover a width x height framebuffer.
inline TileGrid tile_grid(int width, int height) {
  return {(width + kTileSize - 1) / kTileSize, (height + kTileSize - 1) / kTileSize};
}

// The pixels of tile `tile` (row-major), which may reach past the framebuffer's edge.
inline PixelRect tile_rect(const TileGrid& grid, int tile) {
  const std::int64_t tx = tile % grid.columns, ty = tile / grid.columns;
  return {tx * kTileSize, ty * kTileSize, tx * kTileSize + kTileSize - 1,
          ty * kTileSize + kTileSize - 1};
}

// words[0, count) = value, with the widest stores the processor has.
void fill_words(std::uint32_t* words, std::size_t count, std::uint32_t value);

// Which of `threads` threads owns a tile: rows of tiles in turn, so that every thread's
// tiles spread over the whole picture and share its load, and a thread's tiles in one row
// are a contiguous band of memory (the whole-buffer clear fills each band in one go).
inline int tile_owner(const TileGrid& grid, int tile, int threads) {
  return (tile / grid.columns) % threads;
}

// Setup: fills a record (colours resolved for the primitive's facing by the caller) and
// bins it into the tiles its box touches. `varyings` values per vertex: smooth shading
// interpolates `count` of them. flat: colour already resolved in `flat`.
// setup_triangle returns whether anything of the triangle can reach a pixel. Its corners
// come one argument each, not in arrays: a caller's array of pointers, stored a pointer at a
// time, read back two at a time with one vector load stalls on the failed store forwarding
// (W3 at one thread: 10% of its time).
bool setup_triangle(const FragmentState& state, const TileGrid& grid, const WindowVertex& a,
                    const WindowVertex& b, const WindowVertex& c, const float* va, const float* vb,
                    const float* vc, int varying_count, bool back_facing, Rgba8 flat, Chunk& chunk,
                    const float* fog = nullptr);
// General path extras: the fog values at the ends and the line stipple counter at a.
struct LineExtras {
  float fog_a = 0, fog_b = 0;
  std::uint32_t stipple_start = 0;
};
void setup_line(const FragmentState& state, const TileGrid& grid, const WindowVertex& a,
                const WindowVertex& b, int varying_count, double width, bool flat_shaded,
                Rgba8 flat, Chunk& chunk, const LineExtras& extras = {});
void setup_point(const FragmentState& state, const TileGrid& grid, float x, float y, float z,
                 double size, Rgba8 color, Chunk& chunk, float fog = 0,
                 const float* texcoord = nullptr);

// Rasterizes every record of `chunk` binned to `tile`, in order, inside the tile.
// Returns the number of fragments written.
std::uint64_t raster_tile(const FragmentState& state, const TileGrid& grid, const Chunk& chunk,
                          int tile);

// Rasterizes every record of an in-order chunk (bins[0]) in order, inside the bounds.
std::uint64_t raster_in_order(const FragmentState& state, const Chunk& chunk);

// Fixed-point coverage for tests: calls emit(j, x0, x1) for each row of pixels inside the
// triangle (fixed-point vertices in any order; zero area covers nothing) within `clip`.
template <class Emit>
void triangle_spans(std::array<std::int32_t, 3> x, std::array<std::int32_t, 3> y, PixelRect clip,
                    Emit&& emit);

// Pixels produced by the diamond-exit rule for the segment a -> b (fixed point), width 1.
template <class Emit>
void line_fragments(std::int32_t xa, std::int32_t ya, std::int32_t xb, std::int32_t yb,
                    PixelRect clip, Emit&& emit);

// A small flat triangle filled a group of pixels at a time (see raster_triangle): edge
// functions at the first pixel of the first row, their steps per pixel (a) and per row
// (b), `groups` groups of `lanes` pixels per row.
struct SmallFill {
  std::int32_t f[3], a[3], b[3];
  std::uint32_t* row;
  std::size_t stride;
  int groups, rows;
  std::uint32_t color;
};
struct SmallFiller {
  std::uint64_t (*fill)(const SmallFill&);  // returns the pixels written
  int lanes;
};
// The fill kernels this processor runs, widest first (the renderer uses the first); the
// portable one is always last. Tests compare them.
std::vector<SmallFiller> small_fillers();

// 8-bit colour from a float in [0, 1] (clamped), nearest.
inline std::uint8_t to_unorm8(float v) {
  v = v < 0 ? 0 : (v > 1 ? 1 : v);
  return static_cast<std::uint8_t>(v * 255.0f + 0.5f);
}

}  // namespace rastrum::render3d::detail

#include "render3d/raster3d_inl_p.hpp"
