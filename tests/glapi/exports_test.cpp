// librastrum-gl exports exactly GL's and the context API's C names: every exported gl*
// symbol is a command of GL/gl.h, every rastrum* one a function of GL/rastrum.h, and the
// commands of GL/gl.h that are missing are the ones docs/legacy-gl.md lists as not yet
// implemented.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::string read_text(const char* path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

bool is_word_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

struct Word {
  std::string text;
  char before = 0, after = 0;  // the characters around it, spaces skipped after it
};

// Every identifier-like word of `text` with its neighbours.
std::vector<Word> words(const std::string& text) {
  std::vector<Word> found;
  std::size_t i = 0;
  while (i < text.size()) {
    if (!is_word_char(text[i])) {
      ++i;
      continue;
    }
    const std::size_t start = i;
    while (i < text.size() && is_word_char(text[i]))
      ++i;
    Word word{text.substr(start, i - start), start > 0 ? text[start - 1] : '\0', 0};
    std::size_t next = i;
    while (next < text.size() && text[next] == ' ')
      ++next;
    word.after = next < text.size() ? text[next] : '\0';
    found.push_back(word);
  }
  return found;
}

bool starts_with(const std::string& text, const std::string& prefix) {
  return text.rfind(prefix, 0) == 0;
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

// The functions a header declares: words starting with `prefix` and followed by '('.
std::set<std::string> declared_functions(const char* header, const std::string& prefix) {
  std::set<std::string> names;
  for (const Word& word : words(read_text(header)))
    if (starts_with(word.text, prefix) && word.text.size() > prefix.size() && word.after == '(')
      names.insert(word.text);
  return names;
}

std::set<std::string> header_commands(const char* header) {
  return declared_functions(header, "gl");
}

TEST(Exports, OnlyGlAndContextNames) {
  const std::set<std::string> exported = exported_symbols();
  ASSERT_GT(exported.size(), 200u) << "nm gave nothing usable";
  const std::set<std::string> gl = header_commands(RASTRUM_GL_HEADER);
  const std::set<std::string> context_api = declared_functions(RASTRUM_CONTEXT_HEADER, "rastrum");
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
  std::set<std::string> documented;
  for (const Word& word : words(section))
    if (starts_with(word.text, "gl") && word.before == '`' && word.after == '`')
      documented.insert(word.text);
  std::string expected;
  for (const std::string& name : missing)
    expected += " `" + name + "`";
  EXPECT_EQ(documented, missing) << "the list should read:" << expected;
}

}  // namespace
