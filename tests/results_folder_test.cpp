// Results folders: written whole or not at all, one writer at a time, and what a killed run left
// behind is cleared by the next run of the same target.
#include "test_support.hpp"

#include "tremor/report/files.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

using namespace tremor;
namespace fs = std::filesystem;

namespace {

std::size_t hidden_folders_of(const fs::path& parent, const std::string& target) {
  std::size_t count = 0;
  for (const auto& e : fs::directory_iterator(parent)) {
    const std::string name = e.path().filename().string();
    if (e.is_directory() && (name.rfind("." + target + ".staging-", 0) == 0 || name.rfind("." + target + ".old-", 0) == 0)) ++count;
  }
  return count;
}

}  // namespace

TEST_CASE("a run clears the staging and set-aside folders that a killed run of its target left", "[files]") {
  const fs::path dir = test::temp_dir("stale");
  // What SIGKILL during a run leaves: a half-written staging folder, and a set-aside old folder.
  fs::create_directories(dir / ".out.staging-12345-abc");
  std::ofstream(dir / ".out.staging-12345-abc" / "report.md") << "half";
  fs::create_directories(dir / ".out.old-12345-def");
  fs::create_directories(dir / ".other.staging-1-1");  // another target's: left alone
  REQUIRE(hidden_folders_of(dir, "out") == 2);
  {
    ResultsFolder folder(dir / "out", false);
    CHECK(hidden_folders_of(dir, "out") == 1);  // its own staging folder only
    folder.write("a.txt", "complete");
    folder.commit();
  }
  CHECK(hidden_folders_of(dir, "out") == 0);
  CHECK(fs::exists(dir / ".other.staging-1-1"));
  CHECK(test::read_text((dir / "out" / "a.txt").string()) == "complete");
  fs::remove_all(dir);
}

TEST_CASE("a second writer of the same target is refused while the first holds it", "[files]") {
  const fs::path dir = test::temp_dir("lock");
  {
    ResultsFolder first(dir / "out", false);
    CHECK_THROWS_WITH(ResultsFolder(dir / "out", true),
                      Catch::StartsWith("another tremor run is writing " + (dir / "out").string()));
    first.write("a.txt", "first");
    first.commit();
  }
  // Released at destruction: the next run may replace the folder.
  {
    ResultsFolder second(dir / "out", true);
    second.write("a.txt", "second");
    second.commit();
  }
  CHECK(test::read_text((dir / "out" / "a.txt").string()) == "second");
  CHECK(hidden_folders_of(dir, "out") == 0);
  fs::remove_all(dir);
}

TEST_CASE("the command refuses a results folder that another process is writing (exit 1)", "[files][cli]") {
  const fs::path dir = test::temp_dir("lockcli");
  // Another process's lock, as a concurrent `tremor optimise --out DIR/out` holds it.
  const int fd = ::open((dir / ".out.lock").c_str(), O_RDWR | O_CREAT, 0644);
  REQUIRE(fd >= 0);
  REQUIRE(::flock(fd, LOCK_EX) == 0);
  const auto r = test::run_cli("optimise " + test::source_path("problems/default.json") + " --out " + (dir / "out").string() +
                               " --no-plots --quiet");
  ::close(fd);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("another tremor run is writing"));
  CHECK_FALSE(fs::exists(dir / "out"));
  CHECK(hidden_folders_of(dir, "out") == 0);
  fs::remove_all(dir);
}

TEST_CASE("replacing a results folder (--force) never removes the run's inputs, a file, or a folder the tool did not write", "[files]") {
  const fs::path dir = test::temp_dir("inputs");
  test::write_text((dir / "p.json").string(), "{}");
  // The output folder is the inputs' folder, or holds it.
  CHECK_THROWS_WITH(ResultsFolder(dir, true, {dir / "p.json"}),
                    Catch::StartsWith("the results folder " + dir.string() + " holds the run's input " + (dir / "p.json").string()));
  CHECK_THROWS_WITH(ResultsFolder(dir.parent_path(), true, {dir / "p.json"}), Catch::Contains("holds the run's input"));
  CHECK(fs::exists(dir / "p.json"));
  // A plain file as --out, and a folder without the marker.
  CHECK_THROWS_WITH(ResultsFolder(dir / "p.json", true), Catch::EndsWith("is a file, not a results folder; choose another --out"));
  fs::create_directories(dir / "mine");
  CHECK_THROWS_WITH(ResultsFolder(dir / "mine", true), Catch::Contains("is not a results folder written by tremor"));
  // A sibling folder is fine, and once written it carries the marker and may be replaced.
  { ResultsFolder f(dir / "out", false, {dir / "p.json"}); f.commit(); }
  CHECK(fs::exists(dir / "out" / results_marker_name));
  { ResultsFolder f(dir / "out", true, {dir / "p.json"}); f.commit(); }
  CHECK(fs::exists(dir / "p.json"));
  fs::remove_all(dir);
}
