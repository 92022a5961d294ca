// librastrum-gl exports exactly GL's and the context API's C names: every exported gl*
// symbol is a command of GL/gl.h, every rastrum* one a function of GL/rastrum.h, and the
// commands of GL/gl.h that are missing are the ones docs/legacy-gl.md lists as not yet
// implemented.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace {

std::string read_text(const char* path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::set<std::string> matches(const std::string& text, const std::regex& pattern) {
  std::set<std::string> names;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), pattern);
       it != std::sregex_iterator(); ++it)
    names.insert((*it)[1].str());
  return names;
}

// The names `nm -D --defined-only` lists as defined text or data of the library.
std::set<std::string> exported_symbols() {
  const std::string command =
      std::string(RASTRUM_NM) + " -D --defined-only " + RASTRUM_GL_LIBRARY + " 2>&1";
  std::FILE* pipe = popen(command.c_str(), "r");
  std::set<std::string> names;
  if (pipe == nullptr) return names;
  char line[1024];
  while (std::fgets(line, sizeof line, pipe) != nullptr) {
    std::istringstream fields(line);
    std::string address, kind, name;
    if (fields >> address >> kind >> name) names.insert(name.substr(0, name.find('@')));
  }
  pclose(pipe);
  return names;
}

std::set<std::string> header_commands(const char* header) {
  return matches(read_text(header), std::regex(R"(APIENTRY\s+(gl[A-Za-z0-9]+)\s*\()"));
}

TEST(Exports, OnlyGlAndContextNames) {
  const std::set<std::string> exported = exported_symbols();
  ASSERT_GT(exported.size(), 200u) << "nm gave nothing usable";
  const std::set<std::string> gl = header_commands(RASTRUM_GL_HEADER);
  const std::set<std::string> context_api =
      matches(read_text(RASTRUM_CONTEXT_HEADER), std::regex(R"(\b(rastrum[A-Z][A-Za-z]*)\s*\()"));
  EXPECT_EQ(context_api.size(), 7u);
  for (const std::string& name : exported) {
    if (name.rfind("gl", 0) == 0)
      EXPECT_TRUE(gl.count(name)) << name << " is exported but not declared in GL/gl.h";
    else if (name.rfind("rastrum", 0) == 0)
      EXPECT_TRUE(context_api.count(name)) << name << " is not declared in GL/rastrum.h";
    else
      ADD_FAILURE() << "unexpected export " << name;
  }
  for (const std::string& name : context_api)
    EXPECT_TRUE(exported.count(name)) << name << " is declared but not exported";
}

TEST(Exports, TheDocumentedMissingCommandsAreExactlyTheMissingOnes) {
  const std::set<std::string> exported = exported_symbols();
  std::set<std::string> missing;
  for (const std::string& name : header_commands(RASTRUM_GL_HEADER))
    if (!exported.count(name)) missing.insert(name);
  const std::string doc = read_text(RASTRUM_LEGACY_GL_DOC);
  const std::size_t start = doc.find("\n## Not yet implemented");
  ASSERT_NE(start, std::string::npos) << "docs/legacy-gl.md has no 'Not yet implemented' part";
  const std::size_t end = doc.find("\n## ", start + 1);
  const std::string section = doc.substr(start, end == std::string::npos ? end : end - start);
  const std::set<std::string> documented = matches(section, std::regex(R"(`(gl[A-Za-z0-9]+)`)"));
  std::string expected;
  for (const std::string& name : missing)
    expected += " `" + name + "`";
  EXPECT_EQ(documented, missing) << "the list should read:" << expected;
}

}  // namespace
