#pragma once
// Where a process of a run finds the run token. A process started on another host gets the token
// as a file, not a value: its environment travels on a command line (`ssh HOST env K=V ...`),
// which every local user can read with `ps`; the file in the run directory is the owner's only.
#include <string>

namespace systole::transport {

/// $SYSTOLE_TOKEN when set, else the content of the file $SYSTOLE_TOKEN_FILE names, else "".
/// Throws PeerError naming the file when it cannot be read, is empty, or other users may read it.
std::string runTokenFromEnvironment();

} // namespace systole::transport
