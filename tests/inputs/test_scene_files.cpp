// The malformed scene files of scenes/bad/ against the scene-file loader (scene/config.hpp with
// sinkhole-run's schema, scene/schema.hpp): every `load` case of expected.tsv is refused with one
// sinkhole::Error line that names the file and matches the expected message (the key and the
// problem); every `scene` case loads (its problem is a cross-key one, refused by the scene's
// checks: run_cases.cmake runs those through sinkhole-run). No crash, no exception of another type.
#include <doctest/doctest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "sinkhole/scene/config.hpp"
#include "sinkhole/scene/schema.hpp"

namespace {
struct Case {
  std::string file, stage, regex;
};

std::vector<Case> read_cases(const std::string& dir) {
  std::ifstream in(dir + "/expected.tsv");
  REQUIRE(in.good());
  std::vector<Case> out;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto a = line.find('\t'), b = line.find('\t', a + 1);
    REQUIRE(b != std::string::npos);
    out.push_back({line.substr(0, a), line.substr(a + 1, b - a - 1), line.substr(b + 1)});
  }
  return out;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  REQUIRE(in.good());
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}
}  // namespace

TEST_CASE("malformed_scene_files_are_refused_by_the_loader_with_one_line_naming_the_key") {
  const std::string dir = SINKHOLE_BAD_SCENES_DIR;
  const auto cases = read_cases(dir);
  const auto schema = sinkhole::scene::scene_schema();
  std::size_t refused = 0, loaded = 0;
  for (const auto& c : cases) {
    INFO("scene file ", c.file, " (", c.stage, "): expected /", c.regex, "/");
    const std::string text = slurp(dir + "/" + c.file);
    std::string msg;
    bool other = false;
    try {
      (void)sinkhole::scene::parse_config(text, c.file, schema);
    } catch (const sinkhole::Error& e) {
      msg = e.what();
    } catch (...) {
      other = true;
    }
    INFO("message: ", msg);
    CHECK_FALSE(other);
    if (c.stage == "load") {
      CHECK_FALSE(msg.empty());
      CHECK(msg.find('\n') == std::string::npos);
      CHECK(msg.rfind(c.file, 0) == 0);  // names the file first
      CHECK(std::regex_search(msg, std::regex(c.regex, std::regex::extended)));
      refused += msg.empty() ? 0 : 1;
    } else {
      CHECK(msg.empty());
      loaded += msg.empty() ? 1 : 0;
    }
  }
  MESSAGE(refused, " malformed scene files refused by the loader, ", loaded, " loaded for the scene's cross-key checks");
  CHECK(cases.size() >= 30);
}
