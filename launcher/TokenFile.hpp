#pragma once
// The run token as a file in the run directory, readable by its owner only: how processes started
// on other hosts get it (see common/transport/RunTokenSource.hpp), since their environment shows
// on a command line. Removed when the run ends.
#include <string>

namespace systole::launcher {

class TokenFile {
public:
  /// Writes `token` to `path` (mode 0600 from its creation on). Throws Error naming the file.
  TokenFile(std::string path, const std::string& token);
  ~TokenFile();
  TokenFile(const TokenFile&) = delete;
  TokenFile& operator=(const TokenFile&) = delete;

  const std::string& path() const { return path_; }

private:
  std::string path_;
};

} // namespace systole::launcher
