#pragma once
// The directory a run writes into, and the files every process of the run finds there. One place
// decides it for the coupler, the adapter, the launcher and every solver:
//   - $SYSTOLE_OUTPUT_DIR when set (the launcher sets it for processes on other hosts; tests and
//     scripts set it to keep runs apart), else the scene's output.dir, else out/<scene name>;
//     relative paths are taken from the working directory;
//   - <run dir>/.systole/ holds what the processes use to find each other: the coupler's address
//     file ("ADDRESS TOKEN"), the token file for remote participants, the Unix-domain socket.
#include <string>

namespace systole::yaml {
class Settings;
}

namespace systole::runtime {

class RunDirectory {
public:
  /// `sceneDir`: the scene's output.dir (with its default applied); $SYSTOLE_OUTPUT_DIR wins.
  explicit RunDirectory(const std::string& sceneDir);
  /// Reads output.dir of a loaded scene (default out/<scene>, as the coupler's scene loader).
  static RunDirectory ofScene(const yaml::Settings& scene);

  const std::string& path() const { return path_; }
  /// True when $SYSTOLE_OUTPUT_DIR moved the run away from the scene's output.dir.
  bool overridden() const { return path_ != sceneDir_; }

  /// <run dir>/.systole, created by the coupler.
  std::string internalDirectory() const;
  /// Where the coupler writes "ADDRESS TOKEN" for participants started by hand.
  std::string addressFile() const;
  /// The run token for participants on other hosts (0600, written by the launcher), absolute.
  std::string tokenFile() const;
  /// The coupler's Unix-domain socket (listen: unix), absolute.
  std::string socketFile() const;
  /// listen: mpi-port: the URI of the coupler's ompi-server, its log, and the lock that lets one
  /// participant at a time connect (see transport::ConnectLock).
  std::string ompiServerUriFile() const;
  std::string ompiServerLogFile() const;
  std::string mpiConnectLockFile() const;

  /// Where a participant whose settings say output.dir `own` writes. Unchanged unless the run
  /// directory is overridden; then a directory under the scene's output.dir moves with it
  /// (out/x/fluid -> $SYSTOLE_OUTPUT_DIR/fluid) and any other goes to <run dir>/<participant>, so
  /// every file of a run lands under $SYSTOLE_OUTPUT_DIR.
  std::string participantDirectory(const std::string& own, const std::string& participant) const;

private:
  std::string sceneDir_, path_;
};

} // namespace systole::runtime
