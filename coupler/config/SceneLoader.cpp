#include "SceneLoader.hpp"

#include "SceneLoaderDetail.hpp"

#include "common/transport/Address.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace systole::config {
namespace detail {

std::string listOf(const std::vector<std::string>& items) {
  if (items.empty()) return "none";
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

std::string notIn(const std::string& what, const std::string& name, const std::string& where,
                  const std::vector<std::string>& have) {
  std::string message = what + " '" + name + "' is not in " + where + " (have: " + listOf(have) + ")";
  if (const std::string near = yaml::nearest(name, have); !near.empty()) {
    message += "; did you mean '" + near + "'?";
  }
  return message;
}

std::string formatNumber(double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  return buffer;
}

bool isPlainName(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
           c == '_' || c == '-';
  });
}

} // namespace detail

namespace {

using detail::formatNumber;
using yaml::Range;
using yaml::Settings;

const std::vector<std::string> kEffects = {"inertia",         "convection",     "viscosity",
                                           "wall-elasticity", "large-rotation", "remeshing"};

void loadEffects(const Settings& effects, Scene& scene) {
  for (const Settings& element : effects.elements()) {
    if (!element.present()) element.error("expected one of " + detail::listOf(kEffects));
    const std::string effect = element.choice(kEffects, "");
    if (effect.empty()) continue;
    if (std::find(scene.effects.begin(), scene.effects.end(), effect) != scene.effects.end()) {
      element.error("'" + effect + "' is listed twice");
      continue;
    }
    scene.effects.push_back(effect);
  }
}

void loadTime(const Settings& time, TimeSettings& out) {
  out.window = time.requiredNumber("window", Range::positive());
  out.end = time.requiredNumber("end", Range::positive());
  time.finish();
  if (out.window <= 0.0 || out.end <= 0.0) return; // missing or invalid: reported already
  const Settings end = time.child("end");
  if (out.end < out.window) {
    end.error("must be >= time.window (" + formatNumber(out.window) + "), got " +
              formatNumber(out.end));
    return;
  }
  // Schemes advance in whole windows; a fractional last window would silently end the run early
  // or late, so the user picks.
  const double ratio = out.end / out.window;
  const double whole = std::round(ratio);
  if (std::abs(ratio - whole) > 1e-9 * ratio) {
    end.error("must be a whole number of time windows (end / window = " + formatNumber(ratio) +
              "); use e.g. end: " + formatNumber(std::floor(ratio) * out.window) + " or " +
              formatNumber(std::ceil(ratio) * out.window));
    return;
  }
  out.windows = static_cast<long>(whole);
}

// tcp://HOST:PORT as the transport parses it (transport::TcpAddress).
bool isListenAddress(const std::string& text) {
  try {
    transport::TcpAddress::parse(text);
    return true;
  } catch (const ConfigError&) {
    return false;
  }
}

// A host as the remote command takes it: a name, an address, user@name (no spaces, no quotes).
bool isHostName(const std::string& text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' ||
           c == '-' || c == '_' || c == '@' || c == ':';
  });
}

std::string loadHost(const Settings& node) {
  const std::string host = node.string("");
  if (node.isScalar() && !isHostName(host)) {
    node.error("expected a host name (letters, digits, '.', '-', '_', '@', ':'), got '" + host + "'");
    return ""; // reported; do not complain about its placement as well
  }
  return host;
}

// Split into words like the launcher does: {command} or {shell-command}, once, must be a word of
// its own (the first becomes several words, the second one shell-quoted word); {host} may sit
// inside one (user@{host}).
std::string loadRemoteCommand(const Settings& node, const std::string& fallback) {
  const std::string text = node.string(fallback);
  if (!node.present() || !node.isScalar()) return text;
  int commands = 0;
  bool misplaced = false;
  std::istringstream words(text);
  for (std::string word; words >> word;) {
    if (word == "{command}" || word == "{shell-command}") ++commands;
    else if (word.find("command}") != std::string::npos) misplaced = true;
  }
  if (commands != 1 || misplaced || text.find("{host}") == std::string::npos) {
    node.error("expected a command with {host} and one {shell-command} or {command} as a word of its "
               "own, e.g. \"ssh {host} {shell-command}\" (ssh hands its words to a shell: they need "
               "quoting) or \"ip netns exec {host} {command}\", got '" + text + "'");
  }
  return text;
}

void loadCoupler(const Settings& coupler, CouplerSettings& out) {
  if (const Settings host = coupler.child("host"); host.present()) out.host = loadHost(host);
  out.remoteCommand = loadRemoteCommand(coupler.child("remote-command"), out.remoteCommand);
  const Settings listen = coupler.child("listen");
  out.listen = listen.string(out.listen);
  if (listen.isScalar() && out.listen != "mpi-port" && out.listen != "unix" && !isListenAddress(out.listen)) {
    listen.error("expected tcp://HOST:PORT with PORT in 0..65535 (e.g. tcp://127.0.0.1:0 for any "
                 "free port), unix or mpi-port, got '" + out.listen + "'");
  }
  out.connectTimeout = coupler.number("connect-timeout", out.connectTimeout, Range::positive());
  out.peerTimeout = coupler.number("peer-timeout", out.peerTimeout, Range::positive());
  out.heartbeat = coupler.number("heartbeat", out.heartbeat, Range::positive());
  // At least two heartbeats per timeout, so one late heartbeat never counts as a lost peer.
  if (out.heartbeat >= out.peerTimeout / 2) {
    const Settings heartbeat = coupler.child("heartbeat");
    if (heartbeat.present()) {
      heartbeat.error("must be < coupler.peer-timeout / 2 (" + formatNumber(out.peerTimeout / 2) +
                      "), got " + formatNumber(out.heartbeat));
    } else {
      coupler.child("peer-timeout")
          .error("must be > 2 * coupler.heartbeat (" + formatNumber(2 * out.heartbeat) + "), got " +
                 formatNumber(out.peerTimeout));
    }
  }
  out.maxFrameMiB = coupler.integer("max-frame-mib", out.maxFrameMiB, Range::between(1, 4096));
  coupler.finish();
}

struct MeshOwner {
  std::string participant;
  int line = 0;
};

// The meshes of one participant, from `mesh:` (one) or `meshes:` (several); names must be unique
// across the scene because watch points and exchanges may name a mesh without its participant.
void loadMeshes(const Settings& p, ParticipantSettings& out,
                std::map<std::string, MeshOwner>& owners) {
  const Settings mesh = p.child("mesh");
  const Settings meshes = p.child("meshes");
  std::vector<Settings> nodes;
  if (mesh.present() && meshes.present()) {
    meshes.error("give either mesh: (one mesh) or meshes: (a list), not both");
    return;
  }
  if (mesh.present()) {
    nodes.push_back(mesh);
  } else if (meshes.present()) {
    nodes = meshes.elements();
    if (meshes.isSequence() && nodes.empty()) meshes.error("must list at least one mesh");
  } else {
    p.error("missing required key 'mesh' (or 'meshes' for several)");
  }
  for (const Settings& node : nodes) {
    if (!node.present()) node.error("expected a mesh name, got nothing");
    const std::string name = node.string("");
    if (name.empty()) continue;
    if (name.find('/') != std::string::npos) {
      node.error("mesh names must not contain '/' (it separates participant and mesh in "
                 "'Participant/Mesh'), got '" + name + "'");
      continue;
    }
    auto [owner, inserted] = owners.emplace(name, MeshOwner{out.name, node.line()});
    if (!inserted) {
      node.error("mesh '" + name + "' is already provided by participant '" +
                 owner->second.participant + "' (line " + std::to_string(owner->second.line) +
                 "); mesh names must be unique in a scene");
      continue;
    }
    out.meshes.push_back(name);
  }
}

void loadParticipants(const Settings& participants, Scene& scene) {
  std::map<std::string, MeshOwner> owners;
  for (const std::string& name : participants.keys()) {
    const Settings p = participants.child(name);
    ParticipantSettings out;
    out.name = name;
    out.line = p.line();
    if (!detail::isPlainName(name)) {
      p.error("participant names may use only letters, digits, '_' and '-' (they appear in file "
              "names and in 'Participant/Mesh'), got '" + name + "'");
    }
    if (!p.isMap()) {
      p.error(p.present() ? "expected a mapping with solver and mesh"
                          : "has no settings; give at least solver and mesh");
    } else {
      const Settings solver = p.required("solver");
      out.solver = solver.string("");
      if (solver.isScalar() && out.solver.empty()) solver.error("must not be empty");
      out.model = p.string("model", "");
      loadMeshes(p, out, owners);
      const Settings args = p.child("args");
      if (args.present()) out.args = args.strings();
      out.ranks = static_cast<int>(p.integer("ranks", out.ranks, Range::between(1, 4096)));
      if (const Settings host = p.child("host"); host.present()) out.host = loadHost(host);
      if (const Settings remote = p.child("remote-command"); remote.present())
        out.remoteCommand = loadRemoteCommand(remote, "");
      // The solver validates its own settings; here they only need to be a mapping.
      const Settings settings = p.child("settings");
      if (settings.present() && !settings.isMap()) {
        settings.error("expected a mapping (the solver's own settings)");
      }
      p.finish();
    }
    // Kept even when broken, so references to it elsewhere do not report it missing as well.
    scene.participants[name] = std::move(out);
    scene.participantOrder.push_back(name);
  }
  if (participants.isMap() && scene.participants.size() < 2) {
    participants.error("a scene couples at least 2 participants, got " +
                       std::to_string(scene.participants.size()));
  }
}

// An address only the coupler's own host can reach (loopback), or one that names no host at all
// (a wildcard bind reports 0.0.0.0), cannot be handed to a participant elsewhere.
bool reachableFromOtherHosts(const std::string& listen) {
  if (listen == "mpi-port" || listen == "unix") return false;
  if (!isListenAddress(listen)) return true; // reported already: no second message about it
  const std::string host = transport::TcpAddress::parse(listen).host; // IPv6 without brackets
  return host != "localhost" && host.rfind("127.", 0) != 0 && host != "::1" && host != "0.0.0.0" &&
         host != "::";
}

// Participants on another host than the coupler's must be told an address they can reach.
void checkPlacement(const Settings& root, const Scene& scene) {
  const Settings listen = root.child("coupler").child("listen");
  for (const auto& name : scene.participantOrder) {
    const auto& participant = scene.participants.at(name);
    if (participant.host == scene.coupler.host || reachableFromOtherHosts(scene.coupler.listen)) continue;
    const std::string where = "participant '" + name + "' runs on " +
                              (participant.host.empty() ? "the launcher's host" : "host '" + participant.host + "'") +
                              ", the coupler on " +
                              (scene.coupler.host.empty() ? "the launcher's host" : "host '" + scene.coupler.host + "'");
    const std::string fix = scene.coupler.listen == "mpi-port" || scene.coupler.listen == "unix"
                                ? scene.coupler.listen + " works on one host only; use tcp://ADDRESS:0"
                                : "listen on an address of the coupler's host the others can reach, e.g. "
                                  "tcp://10.77.0.1:0";
    const Settings host = root.child("participants").child(name).child("host");
    (listen.present() ? listen : host.present() ? host : root.child("coupler").child("host"))
        .error(where + ", but coupler.listen is '" + scene.coupler.listen + "'; " + fix);
    return; // one message says it
  }
}

std::vector<std::string> allMeshes(const Scene& scene) {
  std::vector<std::string> meshes;
  for (const auto& name : scene.participantOrder) {
    const auto& own = scene.participants.at(name).meshes;
    meshes.insert(meshes.end(), own.begin(), own.end());
  }
  return meshes;
}

void loadWatchPoint(const Settings& w, const Scene& scene, std::map<std::string, int>& names,
                    OutputSettings& out) {
  if (!w.isMap()) {
    w.error("expected a mapping with name, mesh and point");
    return;
  }
  WatchPoint point;
  const Settings name = w.required("name");
  point.name = name.string("");
  if (name.isScalar() && !detail::isPlainName(point.name)) {
    name.error("watch point names may use only letters, digits, '_' and '-' (they name the file "
               "watch-<name>.csv), got '" + point.name + "'");
  } else if (!point.name.empty()) {
    if (auto [first, inserted] = names.emplace(point.name, name.line()); !inserted) {
      name.error("watch point '" + point.name + "' is already defined at line " +
                 std::to_string(first->second));
    }
  }
  const Settings mesh = w.required("mesh");
  point.mesh = mesh.string("");
  const std::vector<std::string> meshes = allMeshes(scene);
  if (!point.mesh.empty() && std::find(meshes.begin(), meshes.end(), point.mesh) == meshes.end()) {
    mesh.error(detail::notIn("mesh", point.mesh, "the scene's meshes", meshes));
  }
  const Settings coordinates = w.required("point");
  point.point = coordinates.numbers();
  if (coordinates.isSequence() && point.point.size() != 3) {
    coordinates.error("must have exactly 3 coordinates [x, y, z], got " +
                      std::to_string(point.point.size()));
  }
  w.finish();
  out.watch.push_back(std::move(point));
}

void loadOutput(const Settings& output, Scene& scene) {
  OutputSettings& out = scene.output;
  const Settings dir = output.child("dir");
  out.dir = dir.string(scene.name.empty() ? "out" : "out/" + scene.name);
  if (dir.isScalar() && out.dir.empty()) dir.error("must not be empty");
  out.every = output.integer("every", 1, Range::atLeast(1));
  std::map<std::string, int> names;
  for (const Settings& w : output.child("watch").elements()) loadWatchPoint(w, scene, names, out);
  std::map<std::string, int> quantities;
  for (const Settings& q : output.child("quantities").elements())
    detail::loadQuantity(q, out, quantities, out.quantities);
  output.finish();
}

// Errors come from several passes (cross-references are checked after the sections they refer
// to); sorted by line they read top to bottom like the file.
[[noreturn]] void throwSorted(const yaml::ErrorList& errors, const std::string& file) {
  auto lineOf = [&](const std::string& message) {
    return std::atol(message.c_str() + std::min(message.size(), file.size() + 1));
  };
  std::vector<std::string> messages = errors.messages();
  std::stable_sort(messages.begin(), messages.end(), [&](const auto& a, const auto& b) {
    return lineOf(a) < lineOf(b);
  });
  yaml::ErrorList sorted;
  for (auto& message : messages) sorted.add(std::move(message));
  sorted.throwIfAny();
  throw ConfigError(file + ": invalid scene"); // unreachable: only called with errors
}

Scene build(const Settings& root) {
  Scene scene;
  scene.file = root.file();
  if (!root.isMap()) {
    root.error(root.present() ? "a scene must be a mapping with keys scene, time, participants "
                                "and coupling"
                              : "the scene is empty; it needs keys scene, time, participants "
                                "and coupling");
    throwSorted(root.errors(), root.file());
  }
  const Settings name = root.required("scene");
  scene.name = name.string("");
  if (name.isScalar() && scene.name.empty()) name.error("must not be empty");
  scene.description = root.string("description", "");
  loadEffects(root.child("effects"), scene);
  loadTime(root.required("time"), scene.time);
  loadCoupler(root.child("coupler"), scene.coupler);
  loadParticipants(root.required("participants"), scene);
  checkPlacement(root, scene);
  detail::loadCoupling(root.required("coupling"), scene);
  loadOutput(root.child("output"), scene);
  root.finish();
  if (!root.errors().empty()) throwSorted(root.errors(), root.file());
  return scene;
}

} // namespace

Scene loadScene(const std::string& path) { return build(Settings::loadFile(path)); }

Scene loadSceneFromString(const std::string& text, const std::string& name) {
  return build(Settings::loadString(text, name));
}

} // namespace systole::config
