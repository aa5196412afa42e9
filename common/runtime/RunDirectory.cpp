#include "common/runtime/RunDirectory.hpp"

#include "common/yaml/Settings.hpp"

#include <cstdlib>
#include <filesystem>

namespace systole::runtime {

namespace fs = std::filesystem;

RunDirectory::RunDirectory(const std::string& sceneDir) : sceneDir_(sceneDir), path_(sceneDir) {
  if (const char* overridden = std::getenv("SYSTOLE_OUTPUT_DIR"); overridden && *overridden)
    path_ = overridden;
}

RunDirectory RunDirectory::ofScene(const yaml::Settings& scene) {
  const std::string name = scene.child("scene").string("");
  return RunDirectory(scene.child("output").child("dir").string(name.empty() ? "out" : "out/" + name));
}

std::string RunDirectory::internalDirectory() const { return path_ + "/.systole"; }
std::string RunDirectory::addressFile() const { return internalDirectory() + "/coupler"; }
std::string RunDirectory::tokenFile() const {
  return (fs::absolute(path_) / ".systole" / "token").lexically_normal().string();
}
std::string RunDirectory::socketFile() const {
  return (fs::absolute(path_) / ".systole" / "coupler.sock").string();
}

std::string RunDirectory::ompiServerUriFile() const { return internalDirectory() + "/ompi-server.uri"; }
std::string RunDirectory::ompiServerLogFile() const { return internalDirectory() + "/ompi-server.log"; }
std::string RunDirectory::mpiConnectLockFile() const { return internalDirectory() + "/mpi-connect.lock"; }

std::string RunDirectory::participantDirectory(const std::string& own,
                                               const std::string& participant) const {
  if (!overridden()) return own;
  const fs::path relative = fs::path(own).lexically_normal().lexically_relative(
      fs::path(sceneDir_).lexically_normal());
  if (relative == ".") return path_;
  const bool under = !relative.empty() && *relative.begin() != "..";
  return (fs::path(path_) / (under ? relative : fs::path(participant))).lexically_normal().string();
}

} // namespace systole::runtime
