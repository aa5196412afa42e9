#include "TokenFile.hpp"

#include "common/Error.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace systole::launcher {

TokenFile::TokenFile(std::string path, const std::string& token) : path_(std::move(path)) {
  std::error_code ignored;
  std::filesystem::create_directories(std::filesystem::path(path_).parent_path(), ignored);
  // Never readable by others, not even for a moment: created 0600, and an old file is cut to 0600
  // before the new token goes in.
  const int fd = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, S_IRUSR | S_IWUSR);
  if (fd < 0) throw Error("cannot write the run token file " + path_ + ": " + std::strerror(errno));
  const std::string line = token + "\n";
  const bool ok = ::fchmod(fd, S_IRUSR | S_IWUSR) == 0 &&
                  ::write(fd, line.data(), line.size()) == static_cast<ssize_t>(line.size());
  const int error = errno;
  ::close(fd);
  if (!ok) throw Error("cannot write the run token file " + path_ + ": " + std::strerror(error));
}

TokenFile::~TokenFile() { ::unlink(path_.c_str()); }

} // namespace systole::launcher
