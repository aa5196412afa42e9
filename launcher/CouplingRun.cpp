#include "CouplingRun.hpp"

#include "ErrorLine.hpp"
#include "QuantitiesReport.hpp"
#include "RunToken.hpp"
#include "SignalPipe.hpp"
#include "common/Error.hpp"

#include <algorithm>
#include <cstdlib>
#include <csignal>
#include <cstdio>
#include <filesystem>

namespace systole::launcher {
namespace {

std::string secondsText(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

std::chrono::steady_clock::duration seconds(double value) {
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(value));
}

/// "[name] line", unless systole::log already tagged the line with this name ("[Fluid:0] info: ..."),
/// which would only say it twice.
std::string prefixed(const std::string& name, const std::string& line) {
  bool tagged = line.size() > name.size() + 1 && line[0] == '[' && line.compare(1, name.size(), name) == 0 &&
                (line[name.size() + 1] == ']' || line[name.size() + 1] == ':');
  return tagged ? line : "[" + name + "] " + line;
}

} // namespace

CouplingRun::CouplingRun(const config::Scene& scene, ParticipantCommand coupler,
                         std::vector<ParticipantCommand> participants, const LauncherOptions& options)
    : scene_(scene), couplerCommand_(std::move(coupler)), participants_(std::move(participants)), options_(options),
      display_(*options.out, options.terminal, options.progressInterval) {}

int CouplingRun::execute() {
  SignalPipe signals;
  Supervisor supervisor(signals.fd());
  start_ = Clock::now();
  token_ = makeRunToken();
  try {
    coupler_ = start(supervisor, couplerCommand_, {{"SYSTOLE_TOKEN", token_}});
  } catch (const Error& e) {
    fail(supervisor, e.what());
  }
  if (coupler_) waitForAddress(supervisor, signals);
  if (address_ && !failure_ && !stopSignal_) startParticipants(supervisor);
  superviseUntilAllExited(supervisor, signals);
  closeOutput(supervisor, signals);
  return conclude(supervisor);
}

void CouplingRun::waitForAddress(Supervisor& supervisor, SignalPipe& signals) {
  auto deadline = start_ + seconds(scene_.coupler.connectTimeout);
  while (!address_ && !failure_ && !stopSignal_) {
    step(supervisor, signals);
    if (address_ || failure_ || stopSignal_) return;
    if (supervisor.exited(*coupler_)) {
      // A clean exit before listening is as wrong as a crash: nobody can connect.
      fail(supervisor, "coupler " + supervisor.status(*coupler_)->describe() + " before it reported its address",
           *coupler_);
    } else if (Clock::now() >= deadline) {
      fail(supervisor, "coupler did not report its address within " + secondsText(scene_.coupler.connectTimeout) +
                           " s (coupler.connect-timeout)");
    }
  }
}

void CouplingRun::startParticipants(Supervisor& supervisor) {
  for (const auto& command : participants_) {
    Environment environment{{"SYSTOLE_COUPLER", *address_}, {"SYSTOLE_TOKEN", token_}, {"SYSTOLE_PARTICIPANT", command.name}};
    try {
      participantChildren_.push_back(start(supervisor, command, environment));
    } catch (const Error& e) {
      fail(supervisor, "participant '" + command.name + "': " + e.what());
      return;
    }
  }
}

std::size_t CouplingRun::start(Supervisor& supervisor, const ParticipantCommand& command, Environment environment) {
  if (!command.remote) return supervisor.start(command.name, command.executable, command.args, environment);
  // Another host has another working directory and none of our environment: the run directory
  // goes along, absolute (the filesystem is assumed shared, as for mpirun across hosts).
  std::error_code ec;
  const runtime::RunDirectory run = config::runDirectory(scene_.output);
  const auto dir = std::filesystem::absolute(run.path(), ec);
  environment.push_back({"SYSTOLE_OUTPUT_DIR", dir.lexically_normal().string()});
  // The token goes as a file: the remote command line, `env K=V` included, shows in `ps`.
  if (!tokenFile_) tokenFile_.emplace(run.tokenFile(), token_);
  for (auto& [key, value] : environment)
    if (key == "SYSTOLE_TOKEN") {
      key = "SYSTOLE_TOKEN_FILE";
      value = tokenFile_->path();
    }
  const CommandLine line = placeOnHost(*command.remote, command.executable, command.args, environment);
  return supervisor.start(command.name, line.executable, line.args, environment);
}

void CouplingRun::superviseUntilAllExited(Supervisor& supervisor, SignalPipe& signals) {
  while (!supervisor.allExited()) {
    step(supervisor, signals);
    checkStuck(supervisor);
    if (termAt_ && !killAt_ && Clock::now() >= *termAt_) stopAll(supervisor, SIGTERM);
    if (killAt_ && !killed_ && Clock::now() >= *killAt_) {
      supervisor.signalAll(SIGKILL);
      killed_ = true;
    }
  }
}

void CouplingRun::closeOutput(Supervisor& supervisor, SignalPipe& signals) {
  // Leftovers of a process group may hold a pipe open; give them a moment to finish writing, then
  // end them: the launcher promises no orphans.
  auto deadline = Clock::now() + std::chrono::seconds(1);
  while (supervisor.outputOpen() && Clock::now() < deadline) step(supervisor, signals);
  if (supervisor.outputOpen()) supervisor.signalAll(SIGKILL);
  for (const auto& event : supervisor.closeOutput()) onLine(supervisor, event);
  display_.finish();
}

int CouplingRun::conclude(Supervisor& supervisor) {
  bool allOk = coupler_.has_value() && participantChildren_.size() == participants_.size();
  if (coupler_) {
    summary_.addProcess("coupler", supervisor.status(*coupler_), stoppedByUs_.count(*coupler_) ? "stopped by the launcher" : "");
    allOk = allOk && supervisor.status(*coupler_)->success();
  } else {
    summary_.addProcess("coupler", std::nullopt);
  }
  for (std::size_t i = 0; i < participants_.size(); ++i) {
    if (i < participantChildren_.size()) {
      std::size_t child = participantChildren_[i];
      summary_.addProcess(participants_[i].name, supervisor.status(child), stoppedByUs_.count(child) ? "stopped by the launcher" : "");
      allOk = allOk && supervisor.status(child)->success();
    } else {
      summary_.addProcess(participants_[i].name, std::nullopt);
    }
  }
  std::string verdict = stopSignal_ ? "interrupted by " + signalName(*stopSignal_)
                        : failure_  ? "FAILED (" + (couplerReport_ ? "coupler: " + *couplerReport_ : *failure_) + ")"
                        : allOk     ? "finished"
                                    : "FAILED";
  std::error_code ec;
  const std::string dir = config::outputDirectory(scene_.output);
  auto output = std::filesystem::absolute(dir, ec).lexically_normal().string();
  double wall = std::chrono::duration<double>(Clock::now() - start_).count();
  *options_.out << summary_.format(scene_.name, scene_.time.windows, wall, output, verdict) << std::flush;
  // Every process has exited: their files are complete. Those of a failed run end early, and a
  // "final" value there could pass for the end's: not judged unless asked for.
  if (!scene_.output.quantities.empty()) {
    if (allOk && !failure_ && !stopSignal_)
      reportQuantities(scene_, dir, *options_.out, *options_.err);
    else
      *options_.out << "  quantities    not computed: the run did not finish (systole quantities " << scene_.file
                    << " computes them from what it wrote)\n" << std::flush;
  }
  if (stopSignal_) return 128 + *stopSignal_;
  return allOk && !failure_ ? exitOk : exitFailure;
}

void CouplingRun::step(Supervisor& supervisor, SignalPipe& signals) {
  for (const auto& event : supervisor.poll(0.1)) {
    if (event.kind == ChildEvent::Kind::Line)
      onLine(supervisor, event);
    else
      onExit(supervisor, event);
  }
  for (int signal : signals.takeStopSignals()) onStopSignal(supervisor, signal);
}

void CouplingRun::onLine(Supervisor& supervisor, const ChildEvent& event) {
  if (event.kind != ChildEvent::Kind::Line) return;
  if (coupler_ && event.child == *coupler_ && event.stream == Stream::Stdout) return onCouplerStdout(event.line);
  if (coupler_ && event.child == *coupler_ && !couplerReport_ && isErrorLine(event.line) &&
      event.line.find("participant '") != std::string::npos) {
    const std::size_t at = event.line.find("error: ");
    couplerReport_ = at == std::string::npos ? event.line : event.line.substr(at + 7);
  }
  if (options_.quiet && !isErrorLine(event.line)) return;
  std::ostream& stream = event.stream == Stream::Stdout ? *options_.out : *options_.err;
  display_.print(stream, prefixed(supervisor.name(event.child), event.line));
}

void CouplingRun::onCouplerStdout(const std::string& line) {
  auto parsed = ProgressParser::parse(line);
  if (auto* listening = std::get_if<Listening>(&parsed)) {
    if (!address_) {
      address_ = listening->address;
      if (!options_.quiet) say("coupler listening on " + *address_);
    }
  } else if (auto* progress = std::get_if<Progress>(&parsed)) {
    summary_.addProgress(*progress);
    display_.update(*progress, elapsed());
  } else if (auto* summary = std::get_if<Summary>(&parsed)) {
    summary_.setSummary(*summary);
  } else if (auto* timing = std::get_if<Timing>(&parsed)) {
    summary_.setTiming(*timing);
  } else if (std::holds_alternative<Unrecognized>(parsed) || !options_.quiet || isErrorLine(line)) {
    // An @systole line we cannot read is shown as is: it may matter, and it must not break the run.
    display_.print(*options_.out, prefixed("coupler", line));
  }
}

void CouplingRun::onExit(Supervisor& supervisor, const ChildEvent& event) {
  bool isCoupler = coupler_ && event.child == *coupler_;
  if (!event.status.success() && !failure_ && !stopSignal_) {
    // The window the run was in: the coupler's own message may never come, since the launcher
    // stops everyone at once.
    const long done = summary_.windowsDone();
    const std::string when = address_ && done < scene_.time.windows
                                 ? " in window " + std::to_string(done + 1)
                                 : std::string();
    fail(supervisor,
         supervisor.name(event.child) + " " + event.status.describe() +
             (isCoupler && !address_ ? " before it reported its address" : when),
         event.child);
  }
  if (isCoupler && event.status.success()) couplerDoneAt_ = Clock::now();
  bool participantsDone = participantChildren_.size() == participants_.size() &&
                          std::all_of(participantChildren_.begin(), participantChildren_.end(), [&](std::size_t c) {
                            return supervisor.exited(c) && supervisor.status(c)->success();
                          });
  if (participantsDone && !participantsDoneAt_) participantsDoneAt_ = Clock::now();
}

void CouplingRun::onStopSignal(Supervisor& supervisor, int signal) {
  if (killAt_) {
    // A second Ctrl-C (or a signal while already stopping) means: now.
    supervisor.signalAll(SIGKILL);
    killed_ = true;
    if (!stopSignal_ && !failure_) stopSignal_ = signal;
    return;
  }
  stopSignal_ = signal;
  say("received " + signalName(signal) + "; stopping all processes");
  stopAll(supervisor, signal);
}

void CouplingRun::checkStuck(Supervisor& supervisor) {
  if (killAt_) return;
  auto now = Clock::now();
  if (couplerDoneAt_ && now >= *couplerDoneAt_ + seconds(options_.participantGrace)) {
    for (std::size_t child : participantChildren_)
      if (!supervisor.exited(child))
        return fail(supervisor, supervisor.name(child) + " was still running " + secondsText(options_.participantGrace) +
                                    " s after the coupler finished");
  }
  if (participantsDoneAt_ && coupler_ && !supervisor.exited(*coupler_) &&
      now >= *participantsDoneAt_ + seconds(options_.couplerGrace))
    fail(supervisor, "coupler was still running " + secondsText(options_.couplerGrace) +
                         " s after every participant finished");
}

void CouplingRun::fail(Supervisor& supervisor, const std::string& reason, std::optional<std::size_t> culprit) {
  if (!failure_) {
    failure_ = reason;
    say(reason);
    // In --quiet the culprit's last words were hidden; they usually say why.
    if (options_.quiet && culprit)
      for (const auto& line : supervisor.tail(*culprit))
        if (line.rfind("@systole", 0) != 0) say("  " + prefixed(supervisor.name(*culprit), line));
  }
  const bool couplerRunning = coupler_ && !supervisor.exited(*coupler_);
  if (culprit && couplerRunning && address_ && !stopSignal_) {
    if (!termAt_) termAt_ = Clock::now() + std::chrono::seconds(2);
    return;
  }
  stopAll(supervisor, SIGTERM);
}

void CouplingRun::stopAll(Supervisor& supervisor, int signal) {
  if (killAt_) return;
  for (std::size_t child = 0; child < supervisor.size(); ++child)
    if (!supervisor.exited(child)) stoppedByUs_.insert(child);
  supervisor.signalAll(signal);
  killAt_ = Clock::now() + seconds(options_.killGrace);
}

void CouplingRun::say(const std::string& message) { display_.print(*options_.err, message); }

double CouplingRun::elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

} // namespace systole::launcher
