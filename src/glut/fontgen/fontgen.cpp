// Build-time generator of GLUT's font tables (font_data_p.hpp): the bitmap fonts rendered
// with FreeType in monochrome at their pixel sizes, the stroke fonts converted from a
// Hershey .jhf file into GLUT's units. Usage:
//   fontgen OUT.cpp MONO.ttf SERIF.ttf SANS.ttf ROMAN.jhf
#include <ft2build.h>
#include FT_FREETYPE_H

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct BitmapSpec {
  const char* symbol;
  const char* name;
  int font;           // argv index of the font file
  int pixels;         // pixel size
  int fixed_advance;  // 0: the font's own advances
  int fixed_height;   // 0: the font's line spacing
};

// The fixed fonts keep their names' cells; Times and Helvetica are Liberation Serif and Sans.
constexpr BitmapSpec kBitmapFonts[] = {
    {"kBitmap8By13", "8x13", 2, 13, 8, 13},
    {"kBitmap9By15", "9x15", 2, 15, 9, 15},
    {"kBitmapTimesRoman10", "Times Roman 10", 3, 10, 0, 0},
    {"kBitmapTimesRoman24", "Times Roman 24", 3, 24, 0, 0},
    {"kBitmapHelvetica10", "Helvetica 10", 4, 10, 0, 0},
    {"kBitmapHelvetica12", "Helvetica 12", 4, 12, 0, 0},
    {"kBitmapHelvetica18", "Helvetica 18", 4, 18, 0, 0},
};

[[noreturn]] void die(const std::string& message) {
  std::fprintf(stderr, "fontgen: %s\n", message.c_str());
  std::exit(1);
}

bool has_glyph(int code) {
  return (code >= 32 && code <= 126) || (code >= 160 && code <= 255);
}

void write_bitmap_font(std::ostream& out, FT_Library library, const BitmapSpec& spec,
                       const char* path) {
  FT_Face face = nullptr;
  if (FT_New_Face(library, path, 0, &face)) die(std::string("cannot open ") + path);
  if (FT_Set_Pixel_Sizes(face, 0, FT_UInt(spec.pixels))) die("cannot size " + std::string(path));
  std::vector<unsigned> bits;
  std::ostringstream glyphs;
  for (int code = 0; code < 256; ++code) {
    if (!has_glyph(code) ||
        FT_Load_Char(face, FT_ULong(code), FT_LOAD_RENDER | FT_LOAD_TARGET_MONO)) {
      glyphs << "    {0, 0, 0, 0, 0, 0},\n";
      continue;
    }
    const FT_GlyphSlot slot = face->glyph;
    const FT_Bitmap& bitmap = slot->bitmap;
    if (bitmap.pixel_mode != FT_PIXEL_MODE_MONO && bitmap.rows > 0) die("not a mono bitmap");
    const int width = int(bitmap.width), height = int(bitmap.rows);
    const int advance = spec.fixed_advance ? spec.fixed_advance : int((slot->advance.x + 32) >> 6);
    const int x_origin = -slot->bitmap_left, y_origin = height - slot->bitmap_top;
    if (width > 255 || height > 255 || x_origin < -128 || x_origin > 127 || y_origin < -128 ||
        y_origin > 127 || advance > 255)
      die("glyph out of range");
    const std::size_t offset = bits.size();
    const int row_bytes = (width + 7) / 8;
    for (int row = height - 1; row >= 0; --row) {  // bottom row first
      const unsigned char* source = bitmap.buffer + row * bitmap.pitch;
      for (int b = 0; b < row_bytes; ++b)
        bits.push_back(source[b]);
    }
    glyphs << "    {" << width << ", " << height << ", " << x_origin << ", " << y_origin << ", "
           << advance << ", " << offset << "},\n";
  }
  const int height =
      spec.fixed_height ? spec.fixed_height : int((face->size->metrics.height + 32) >> 6);
  out << "const BitmapGlyph " << spec.symbol << "Glyphs[256] = {\n" << glyphs.str() << "};\n";
  out << "const std::uint8_t " << spec.symbol << "Bits[] = {";
  for (std::size_t i = 0; i < bits.size(); ++i)
    out << (i % 16 ? " " : "\n    ") << bits[i] << ",";
  if (bits.empty()) out << "0";
  out << "\n};\n";
  out << "const BitmapFont " << spec.symbol << " = {\"" << spec.name << "\", " << height << ", "
      << spec.symbol << "Glyphs, " << spec.symbol << "Bits};\n\n";
  FT_Done_Face(face);
}

// Hershey glyphs: "NNNNNCCC" then pairs of characters, each coordinate minus 'R'; the
// first pair is the left and right bearing, " R" lifts the pen. y grows downwards with the
// baseline at 9 and capitals 21 units tall; GLUT's capitals are 100 units tall.
void write_stroke_font(std::ostream& out, const char* path, bool mono, const char* symbol,
                       const char* name) {
  std::ifstream in(path);
  if (!in) die(std::string("cannot open ") + path);
  constexpr double kScale = 100.0 / 21.0;
  constexpr double kBaseline = 9, kTop = -16, kBottom = 16;
  constexpr double kMonoAdvance = 22;  // Hershey units: 104.76 in GLUT's
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.size() >= 10) lines.push_back(line);
  }
  if (lines.size() < 95) die(std::string(path) + ": fewer than 95 glyphs");
  std::ostringstream glyphs, strokes, points;
  std::size_t stroke_count = 0, point_count = 0;
  for (int code = 0; code < 128; ++code) {
    if (code < 32 || code - 32 >= int(lines.size())) {
      glyphs << "    {0, 0, 0},\n";
      continue;
    }
    const std::string& line = lines[std::size_t(code - 32)];
    const std::string data = line.substr(8);
    const double left = data[0] - 'R', right = data[1] - 'R';
    const double shift = mono ? (kMonoAdvance - (right - left)) / 2 - left : -left;
    const double advance = mono ? kMonoAdvance : right - left;
    const std::size_t first_stroke = stroke_count;
    std::size_t stroke_start = point_count;
    auto end_stroke = [&] {
      if (point_count > stroke_start) {
        strokes << "    {" << stroke_start << ", " << point_count - stroke_start << "},\n";
        ++stroke_count;
      }
      stroke_start = point_count;
    };
    for (std::size_t i = 2; i + 1 < data.size(); i += 2) {
      if (data[i] == ' ' && data[i + 1] == 'R') {
        end_stroke();
        continue;
      }
      const double x = (data[i] - 'R' + shift) * kScale;
      const double y = (kBaseline - (data[i + 1] - 'R')) * kScale;
      char buffer[64];
      std::snprintf(buffer, sizeof buffer, "    {%.4ff, %.4ff},\n", x, y);
      points << buffer;
      ++point_count;
    }
    end_stroke();
    char buffer[96];
    std::snprintf(buffer, sizeof buffer, "    {%.4ff, %zu, %zu},\n", advance * kScale, first_stroke,
                  stroke_count - first_stroke);
    glyphs << buffer;
  }
  out << "const StrokeGlyph " << symbol << "Glyphs[128] = {\n" << glyphs.str() << "};\n";
  out << "const Stroke " << symbol << "Strokes[] = {\n" << strokes.str() << "};\n";
  out << "const StrokePoint " << symbol << "Points[] = {\n" << points.str() << "};\n";
  char height[32];
  std::snprintf(height, sizeof height, "%.4ff", (kBottom - kTop) * kScale);
  out << "const StrokeFont " << symbol << " = {\"" << name << "\", " << height << ", " << symbol
      << "Glyphs, " << symbol << "Strokes, " << symbol << "Points};\n\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 6) die("usage: fontgen OUT.cpp MONO.ttf SERIF.ttf SANS.ttf ROMAN.jhf");
  FT_Library library = nullptr;
  if (FT_Init_FreeType(&library)) die("cannot start FreeType");
  std::ostringstream out;
  out << "// Generated by fontgen from " << argv[2] << ", " << argv[3] << ", " << argv[4] << " and "
      << argv[5] << "; do not edit.\n";
  // The tables are const, so internal; the fonts themselves are declared in the header.
  out << "#include \"glut/font_data_p.hpp\"\n\nnamespace rastrum::glut {\n\n";
  for (const BitmapSpec& spec : kBitmapFonts)
    write_bitmap_font(out, library, spec, argv[spec.font]);
  write_stroke_font(out, argv[5], false, "kStrokeRoman", "Roman");
  write_stroke_font(out, argv[5], true, "kStrokeMonoRoman", "Monospace Roman");
  out << "}  // namespace rastrum::glut\n";
  FT_Done_FreeType(library);
  std::ofstream file(argv[1], std::ios::binary);
  file << out.str();
  if (!file) die(std::string("cannot write ") + argv[1]);
  return 0;
}
