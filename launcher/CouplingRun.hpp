#pragma once
// One coupled run, after the check passed: the coupler first (until it says where it listens), then
// every participant; their output relayed with a [name] prefix, progress shown, the first failure
// (or a stop signal, or a process that outlives the rest) ends it for all. Used once per run.
#include "Launcher.hpp"
#include "ParticipantCommand.hpp"
#include "ProgressDisplay.hpp"
#include "RunSummary.hpp"
#include "Supervisor.hpp"
#include "TokenFile.hpp"

#include <chrono>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace systole::launcher {

class SignalPipe;

class CouplingRun {
public:
  /// Borrows `scene` and `options` (their streams) for its lifetime.
  /// `coupler` runs the coupler daemon (its args: the scene path).
  CouplingRun(const config::Scene& scene, ParticipantCommand coupler, std::vector<ParticipantCommand> participants,
              const LauncherOptions& options);

  /// Runs to the end; returns the launcher's exit code (see Launcher::run).
  int execute();

private:
  using Clock = std::chrono::steady_clock;

  void waitForAddress(Supervisor& supervisor, SignalPipe& signals);
  void startParticipants(Supervisor& supervisor);
  /// Starts `command` here or, when placed on a host, through the remote command.
  std::size_t start(Supervisor& supervisor, const ParticipantCommand& command, Environment environment);
  void superviseUntilAllExited(Supervisor& supervisor, SignalPipe& signals);
  void closeOutput(Supervisor& supervisor, SignalPipe& signals);
  int conclude(Supervisor& supervisor);

  void step(Supervisor& supervisor, SignalPipe& signals);
  void onLine(Supervisor& supervisor, const ChildEvent& event);
  void onCouplerStdout(const std::string& line);
  void onExit(Supervisor& supervisor, const ChildEvent& event);
  void onStopSignal(Supervisor& supervisor, int signal);
  void checkStuck(Supervisor& supervisor);
  void fail(Supervisor& supervisor, const std::string& reason, std::optional<std::size_t> culprit = {});
  void stopAll(Supervisor& supervisor, int signal);
  void say(const std::string& message);
  double elapsed() const;

  const config::Scene& scene_;
  ParticipantCommand couplerCommand_;
  std::vector<ParticipantCommand> participants_;
  const LauncherOptions& options_;
  ProgressDisplay display_;
  RunSummary summary_;
  std::string token_;
  std::optional<TokenFile> tokenFile_; ///< written for the first process placed on another host

  Clock::time_point start_;
  std::optional<std::size_t> coupler_;
  std::vector<std::size_t> participantChildren_;
  std::optional<std::string> address_;
  std::optional<std::string> failure_;      ///< first failure, e.g. "Fluid exited with code 1"
  /// The coupler's first error line naming a participant ("participant 'Fluid' lost: ..."): the
  /// verdict names it, since whichever process exits first after a cut link is often another.
  std::optional<std::string> couplerReport_;
  std::optional<int> stopSignal_;           ///< SIGINT/SIGTERM received before any failure
  std::optional<Clock::time_point> killAt_; ///< stopping: when SIGTERM turns into SIGKILL
  /// A participant failed mid-run: until then the coupler may still stop everyone itself and say
  /// why (in which window, which iteration, what diverged); afterwards SIGTERM.
  std::optional<Clock::time_point> termAt_;
  bool killed_ = false;
  std::set<std::size_t> stoppedByUs_;       ///< children still running when we stopped them
  std::optional<Clock::time_point> couplerDoneAt_, participantsDoneAt_;
};

} // namespace systole::launcher
