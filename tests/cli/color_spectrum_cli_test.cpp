// rastrum color spectrum and rastrum color diagram as a user runs them: output lines,
// the marked complementary wavelength, errors naming the line, the picture written.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>

#include "cli/cli_runner.hpp"
#include "rastrum/io/png.hpp"

namespace {

using namespace rastrum_cli_test;

// "name value" lines as a map.
std::map<std::string, std::string> fields(const std::string& out) {
  std::map<std::string, std::string> m;
  std::istringstream in(out);
  std::string name, value;
  while (in >> name >> value)
    m[name] = value;
  return m;
}

class ColorSpectrumCli : public CliTest {};

TEST_F(ColorSpectrumCli, MonochromaticLineWithHeaderAndComments) {
  write_text(path("line.csv"), "wavelength_nm,value\n# a laser\n\n520, 3\n");
  const Outcome r = run_program("color spectrum line.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  auto f = fields(r.out);
  EXPECT_EQ(f["Y"], "1");
  EXPECT_NEAR(std::stod(f["x"]), 0.07430, 5e-6);
  EXPECT_NEAR(std::stod(f["y"]), 0.83380, 5e-6);
  EXPECT_NEAR(std::stod(f["dominant_wavelength_nm"]), 520, 1e-6);
  EXPECT_NEAR(std::stod(f["purity"]), 1, 1e-9);
  EXPECT_EQ(f.size(), 7u);
}

TEST_F(ColorSpectrumCli, EqualEnergyFromStandardInput) {
  std::string csv;
  for (int nm = 360; nm <= 830; nm += 10)
    csv += std::to_string(nm) + ",1\n";
  write_text(path("flat.csv"), csv);
  const Outcome r = run_program("color spectrum -", "< flat.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  auto f = fields(r.out);
  EXPECT_NEAR(std::stod(f["x"]), 1.0 / 3, 1e-4);
  EXPECT_NEAR(std::stod(f["y"]), 1.0 / 3, 1e-4);
  EXPECT_GT(std::stod(f["purity"]), 0);
  EXPECT_LT(std::stod(f["purity"]), 0.1);
}

TEST_F(ColorSpectrumCli, PurpleIsMarkedComplementary) {
  write_text(path("purple.csv"), "419,0\n420,1\n421,0\n649,0\n650,1\n651,0\n");
  const Outcome r = run_program("color spectrum purple.csv --scale raw");
  ASSERT_EQ(r.status, 0) << r.err;
  auto f = fields(r.out);
  EXPECT_EQ(f.count("dominant_wavelength_nm"), 0u);
  ASSERT_EQ(f.count("complementary_wavelength_nm"), 1u);
  const double nm = std::stod(f["complementary_wavelength_nm"]);
  EXPECT_GT(nm, 493);
  EXPECT_LT(nm, 567);
}

TEST_F(ColorSpectrumCli, ScalesAndWhite) {
  write_text(path("s.csv"), "500,1\n600,1\n");
  auto raw = fields(run_program("color spectrum s.csv --scale raw").out);
  auto absolute = fields(run_program("color spectrum s.csv --scale absolute").out);
  EXPECT_NEAR(std::stod(absolute["Y"]), 683 * std::stod(raw["Y"]), 1e-6 * std::stod(absolute["Y"]));
  // Another white moves the dominant wavelength and purity, not XYZ.
  auto other = run_program("color spectrum s.csv --scale raw --white 0.3333,0.3333");
  EXPECT_EQ(other.status, 0) << other.err;
  auto f = fields(other.out);
  EXPECT_EQ(f["X"], raw["X"]);
  EXPECT_NE(f["purity"], raw["purity"]);
}

TEST_F(ColorSpectrumCli, BadFilesNameTheLine) {
  struct Case {
    std::string text, needle;
  } cases[] = {
      {"400,1\n450,abc\n", "bad.csv:2: value 'abc'"},
      {"400,1\n390,1\n", "bad.csv:2: wavelength 390 nm does not increase"},
      {"400,1\n400,1\n", "bad.csv:2:"},
      {"400\n", "bad.csv:1: expected 'wavelength_nm,value'"},
      {"400,1,2\n", "bad.csv:1: expected"},
      {"# only comments\n\n", "no 'wavelength_nm,value' rows"},
      {"400,0\n500,0\n", "no positive value"},
      {"900,1\n950,1\n", "nothing between 360 and 830 nm"},
      {"400,1\nnan,1\n", "bad.csv:2: wavelength 'nan'"},
      {"h,v\nh2,v2\n", "bad.csv:2:"},
  };
  for (const Case& c : cases) {
    write_text(path("bad.csv"), c.text);
    const Outcome r = run_program("color spectrum bad.csv");
    EXPECT_EQ(r.status, 2) << c.text;
    EXPECT_NE(r.err.find(c.needle), std::string::npos) << c.text << " -> " << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
  }
  EXPECT_EQ(run_program("color spectrum missing.csv").status, 2);
  EXPECT_EQ(run_program("color spectrum").status, 2);
  write_text(path("s.csv"), "500,1\n600,1\n");
  EXPECT_EQ(run_program("color spectrum s.csv --scale loud").status, 2);
  EXPECT_EQ(run_program("color spectrum s.csv --white 0.3").status, 2);
  EXPECT_EQ(run_program("color spectrum s.csv --white 0.9,0.9").status, 2);
}

class ColorDiagramCli : public CliTest {};

TEST_F(ColorDiagramCli, WritesTheDefaultFile) {
  const Outcome r = run_program("color diagram --gamut srgb,adobe-rgb,rec2020");
  ASSERT_EQ(r.status, 0) << r.err;
  auto image = rastrum::io::read_png(path("chromaticity.png").string());
  ASSERT_TRUE(image.ok());
  EXPECT_EQ(image->width(), 800);
  EXPECT_EQ(image->height(), 900);
}

TEST_F(ColorDiagramCli, OptionsAndErrors) {
  Outcome r = run_program(
      "color diagram -o small.png --size 200x240 --gamut srgb --gamut "
      "custom:0.7,0.29,0.17,0.79,0.13,0.05");
  ASSERT_EQ(r.status, 0) << r.err;
  auto image = rastrum::io::read_png(path("small.png").string());
  ASSERT_TRUE(image.ok());
  EXPECT_EQ(image->width(), 200);
  EXPECT_EQ(image->height(), 240);
  r = run_program("color diagram -o - --size 100x100");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.substr(1, 3), "PNG");
  for (const char* bad :
       {"--gamut p3", "--gamut custom:0.1,0.2", "--gamut custom:0.1,0.1,0.2,0.2,0.3,0.3",
        "--size 0x10", "--size big", "--size 10x100000"}) {
    const Outcome e = run_program(std::string("color diagram -o bad.png ") + bad);
    EXPECT_EQ(e.status, 2) << bad;
    EXPECT_NE(e.err.find("rastrum color diagram:"), std::string::npos) << e.err;
    EXPECT_FALSE(std::filesystem::exists(path("bad.png"))) << bad;
  }
}

}  // namespace
