// Where a process finds the run token: $SYSTOLE_TOKEN, else the 0600 file $SYSTOLE_TOKEN_FILE
// names (processes on other hosts), with a message naming the file when that is not usable.
#include "common/Error.hpp"
#include "common/transport/RunTokenSource.hpp"

#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

using systole::transport::runTokenFromEnvironment;

namespace {
/// A token file of this test process's own (each test case runs in its own process).
std::string tokenFile(const std::string& content, mode_t mode) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("systole-token-" + std::to_string(::getpid()))).string();
  std::ofstream(path) << content;
  ::chmod(path.c_str(), mode);
  return path;
}
} // namespace

TEST_CASE("the run token comes from $SYSTOLE_TOKEN first, else from $SYSTOLE_TOKEN_FILE", "[token]") {
  const std::string path = tokenFile("0123abcd\n", 0600);
  ::unsetenv("SYSTOLE_TOKEN");
  ::unsetenv("SYSTOLE_TOKEN_FILE");
  CHECK(runTokenFromEnvironment().empty());
  ::setenv("SYSTOLE_TOKEN_FILE", path.c_str(), 1);
  CHECK(runTokenFromEnvironment() == "0123abcd");
  ::setenv("SYSTOLE_TOKEN", "from-env", 1);
  CHECK(runTokenFromEnvironment() == "from-env");
  std::filesystem::remove(path);
}

TEST_CASE("a run token file other users may read, a missing or an empty one is refused, naming it",
          "[token]") {
  ::unsetenv("SYSTOLE_TOKEN");
  const std::string open = tokenFile("0123abcd\n", 0644);
  ::setenv("SYSTOLE_TOKEN_FILE", open.c_str(), 1);
  CHECK_THROWS_AS(runTokenFromEnvironment(), systole::PeerError);
  CHECK_THROWS_WITH(runTokenFromEnvironment(), Catch::Contains(open) && Catch::Contains("chmod 600"));

  const std::string empty = tokenFile("", 0600);
  CHECK_THROWS_WITH(runTokenFromEnvironment(), Catch::Contains(empty) && Catch::Contains("empty"));
  std::filesystem::remove(empty);

  CHECK_THROWS_WITH(runTokenFromEnvironment(),
                    Catch::Contains(empty) && Catch::Contains("must be shared"));
}
