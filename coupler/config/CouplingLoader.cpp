// The `coupling:` section of a scene: almost every key refers to something defined elsewhere
// (participants, their meshes, exchanged data), so most checks here are cross-references.
#include "SceneLoaderDetail.hpp"

#include <algorithm>
#include <map>

namespace systole::config::detail {
namespace {

using yaml::Range;
using yaml::Settings;

const std::string kExplicit = "serial-explicit";
const std::string kImplicit = "serial-implicit";
const std::string kParallelExplicit = "parallel-explicit";
const std::string kParallelImplicit = "parallel-implicit";
bool isExplicitName(const std::string& s) { return s == kExplicit || s == kParallelExplicit; }
bool isImplicitName(const std::string& s) { return s == kImplicit || s == kParallelImplicit; }

// Data names every solver agrees on, with their dimension; other names need `dimension:`.
const std::map<std::string, int> kKnownData = {
    {"Pressure", 1}, {"CrossSectionLength", 1}, {"Temperature", 1}, {"Displacement", 3},
    {"DisplacementDelta", 3}, {"Force", 3}, {"Traction", 3}, {"Velocity", 3}};

std::vector<std::string> knownDataNames() {
  std::vector<std::string> names;
  for (const auto& [name, dimension] : kKnownData) names.push_back(name);
  return names;
}

void loadOrder(const Settings& order, const std::string& scheme, Scene& scene) {
  std::vector<std::string>& out = scene.coupling.order;
  const bool serial = scheme == kExplicit || scheme == kImplicit;
  if (!order.present()) {
    // Parallel schemes run everyone at once: the order is only the order of messages.
    if (!serial) out = scene.participantOrder;
    else order.error("missing required key 'order' (the serial schemes need [first, second])");
    return;
  }
  bool resolved = true;
  for (const Settings& element : order.elements()) {
    if (!element.present()) element.error("expected a participant name, got nothing");
    const std::string name = element.string("");
    if (!scene.findParticipant(name)) {
      if (!name.empty()) {
        element.error(notIn("participant", name, "participants", scene.participantOrder));
      }
      resolved = false;
    } else if (std::find(out.begin(), out.end(), name) != out.end()) {
      element.error("participant '" + name + "' is listed twice");
      resolved = false;
    }
    out.push_back(name);
  }
  if (!order.isSequence()) return;
  if (serial && order.raw().size() != 2) {
    order.error("must list exactly 2 participants (the first one runs first in each window), got " +
                std::to_string(order.raw().size()));
    return;
  }
  for (const auto& name : scene.participantOrder) {
    if (resolved && std::find(out.begin(), out.end(), name) == out.end()) {
      order.error("participant '" + name + "' is missing; " +
                  (serial ? std::string("the serial schemes couple exactly 2 participants, so "
                                        "order must name all of them")
                          : std::string("a parallel scheme couples every participant of the scene")));
    }
  }
}

struct Endpoint {
  std::string participant; ///< "" when it does not resolve
  std::string mesh;
};

// "Participant" (which must then have exactly one mesh) or "Participant/Mesh".
Endpoint resolve(const Settings& node, const Scene& scene) {
  const std::string text = node.string("");
  if (text.empty()) {
    if (node.isScalar()) node.error("must name a participant, got ''");
    return {};
  }
  const auto slash = text.find('/');
  const std::string name = text.substr(0, slash);
  const ParticipantSettings* p = scene.findParticipant(name);
  if (!p) {
    node.error(notIn("participant", name, "participants", scene.participantOrder));
    return {};
  }
  if (slash == std::string::npos) {
    // No mesh at all was reported with the participant already.
    if (p->meshes.size() > 1) {
      node.error("participant '" + name + "' has " + std::to_string(p->meshes.size()) +
                 " meshes (" + listOf(p->meshes) + "); name one as '" + name + "/<mesh>'");
    }
    return {name, p->meshes.size() == 1 ? p->meshes.front() : ""};
  }
  const std::string mesh = text.substr(slash + 1);
  if (std::find(p->meshes.begin(), p->meshes.end(), mesh) == p->meshes.end()) {
    node.error(notIn("mesh", mesh, "the meshes of participant '" + name + "'", p->meshes));
    return {name, ""};
  }
  return {name, mesh};
}

// Known names imply their dimension; any other name must state it.
void loadDimension(const Settings& e, const Settings& data, ExchangeSettings& out) {
  const Settings dimension = e.child("dimension");
  const std::string given = dimension.choice({"1", "3"}, "");
  const auto known = kKnownData.find(out.data);
  if (known != kKnownData.end()) {
    out.dimension = known->second;
    if (!given.empty() && std::stoi(given) != known->second) {
      dimension.error("'" + out.data + "' has dimension " + std::to_string(known->second) +
                      ", got " + given + "; drop dimension: or use another data name");
    }
  } else if (!given.empty()) {
    out.dimension = std::stoi(given);
  } else if (!out.data.empty() && !dimension.present()) {
    std::string message = "unknown data '" + out.data +
                          "': give its dimension: (1 or 3), or use a known name (" +
                          listOf(knownDataNames()) + ")";
    if (const std::string near = yaml::nearest(out.data, knownDataNames()); !near.empty()) {
      message += "; did you mean '" + near + "'?";
    }
    data.error(message);
  }
}

// `convert:` of one exchange: what the reader reads; needs x.data and x.dimension. Returns
// whether the exchange converts a pressure to forces.
bool loadConversion(const Settings& e, ExchangeSettings& x) {
  const Settings convert = e.child("convert");
  const bool toForce = convert.choice({"none", "pressure-to-force"}, "none") == "pressure-to-force";
  x.convert = toForce ? DataConversion::PressureToForce : DataConversion::None;
  x.readData = toForce ? "Force" : x.data;
  x.readDimension = toForce ? 3 : x.dimension;
  if (toForce && x.dimension != 1) {
    convert.error("converts a scalar pressure, but '" + x.data + "' has dimension " +
                  std::to_string(x.dimension) + "; exchange the pressure (dimension 1)");
  }
  return toForce;
}

// A key of the mapping block that does not apply to its method: reported, unless the method
// itself is misspelled (`methodKnown` false: then it is unknown what applies).
void onlyFor(const Settings& key, bool applies, bool methodKnown, const std::string& what) {
  if (key.present() && !applies && methodKnown) key.error("applies only to " + what);
}

// The RBF keys of a `mapping:` block (basis, shape-parameter, support-radius, polynomial,
// cluster-size, overlap), each refused where `method` does not use it.
void loadRbfKeys(const Settings& mapping, const std::string& method, bool methodKnown,
                 MappingSettings& out) {
  const std::vector<std::string> bases = {"thin-plate-spline", "gaussian", "inverse-multiquadric",
                                          "wendland-c2",       "wendland-c4", "wendland-c6"};
  const bool rbf = method == "rbf-global" || method == "rbf-pum";
  const Settings basisNode = mapping.child("basis");
  onlyFor(basisNode, rbf, methodKnown, "method: rbf-global or rbf-pum");
  const std::string basis =
      basisNode.present() ? basisNode.choice(bases, "") : std::string("thin-plate-spline");
  if (const auto at = std::find(bases.begin(), bases.end(), basis); at != bases.end())
    out.basis = static_cast<RbfBasis>(at - bases.begin());
  const bool basisKnown = rbf && std::find(bases.begin(), bases.end(), basis) != bases.end();
  const bool shaped = basis == "gaussian" || basis == "inverse-multiquadric";
  const bool compact = basis.rfind("wendland-", 0) == 0;

  const Settings shape = mapping.child("shape-parameter");
  onlyFor(shape, rbf && (shaped || !basisKnown), methodKnown,
          "method: rbf-global or rbf-pum with basis: gaussian or inverse-multiquadric");
  out.shapeParameter = shape.number(out.shapeParameter, Range::positive());
  if (basisKnown && shaped && !shape.present()) {
    mapping.error("missing required key 'shape-parameter' (e in [1/m] of basis: " + basis +
                  "; about 1 / (a few mesh spacings))");
  }
  const Settings radius = mapping.child("support-radius");
  onlyFor(radius, rbf && (compact || !basisKnown), methodKnown,
          "method: rbf-global or rbf-pum with basis: wendland-c2, wendland-c4 or wendland-c6");
  out.supportRadius = radius.number(out.supportRadius, Range::positive());
  if (basisKnown && compact && !radius.present()) {
    mapping.error("missing required key 'support-radius' ([m] of basis: " + basis +
                  "; several mesh spacings)");
  }

  const Settings polynomial = mapping.child("polynomial");
  onlyFor(polynomial, rbf, methodKnown, "method: rbf-global or rbf-pum");
  const std::string p = polynomial.choice({"none", "linear"}, "linear");
  out.polynomial = p == "none" ? RbfPolynomial::None : RbfPolynomial::Linear;
  if (rbf && p == "none" && basis == "thin-plate-spline") {
    polynomial.error("basis: thin-plate-spline needs polynomial: linear (it is only conditionally "
                     "positive definite); drop polynomial: or pick another basis");
  }

  const Settings clusterSize = mapping.child("cluster-size");
  onlyFor(clusterSize, method == "rbf-pum", methodKnown, "method: rbf-pum");
  out.clusterSize = clusterSize.integer(out.clusterSize, Range::atLeast(5));
  const Settings overlap = mapping.child("overlap");
  onlyFor(overlap, method == "rbf-pum", methodKnown, "method: rbf-pum");
  out.overlap = overlap.number(out.overlap, Range{0.0, 0.9, true});
}

// `mapping:` (a method name, or a block) and `convert:` of one exchange; needs x.data and
// x.dimension. Defaults: MappingSettings in Scene.hpp.
void loadMapping(const Settings& e, ExchangeSettings& x) {
  const std::vector<std::string> methods = {"nearest-neighbor", "nearest-projection", "rbf-global",
                                            "rbf-pum"};
  const bool toForce = loadConversion(e, x);
  MappingSettings& out = x.mappingSettings;
  const bool total = toForce || x.data == "Force";
  out.constraint = total ? MappingConstraint::Conservative : MappingConstraint::Consistent;

  const Settings mapping = e.child("mapping");
  if (!mapping.isMap()) { // absent, or the shorthand `mapping: METHOD`
    const std::string method = mapping.choice(methods, "nearest-neighbor");
    const auto at = std::find(methods.begin(), methods.end(), method);
    if (at != methods.end()) x.mapping = static_cast<MappingMethod>(at - methods.begin());
    return;
  }
  // "" for a misspelled method (reported): keys that depend on it are then not judged.
  const Settings methodNode = mapping.child("method");
  const std::string method =
      methodNode.present() ? methodNode.choice(methods, "") : std::string("nearest-neighbor");
  const auto methodAt = std::find(methods.begin(), methods.end(), method);
  if (methodAt != methods.end()) x.mapping = static_cast<MappingMethod>(methodAt - methods.begin());

  const Settings constraint = mapping.child("constraint");
  const std::string c = constraint.choice({"consistent", "conservative", "scaled-consistent"}, "");
  if (c == "consistent") out.constraint = MappingConstraint::Consistent;
  if (c == "conservative") out.constraint = MappingConstraint::Conservative;
  if (c == "scaled-consistent") out.constraint = MappingConstraint::ScaledConsistent;
  if (toForce && !c.empty() && c != "conservative") {
    constraint.error("must be conservative with convert: pressure-to-force (nodal forces are "
                     "totals); drop constraint: or set it to conservative");
  }
  loadRbfKeys(mapping, method, methodAt != methods.end(), out);
  mapping.finish();
}

// `check-overlap: true | false | {tolerance: F}`.
void loadOverlapCheck(const Settings& check, ExchangeSettings& out) {
  if (!check.present()) return;
  if (check.isMap()) {
    out.overlapTolerance = check.number("tolerance", out.overlapTolerance, Range::positive());
    check.finish();
    return;
  }
  const std::string text = check.isScalar() ? check.string("") : "";
  if (text == "true" || text == "false") {
    out.checkOverlap = text == "true";
    return;
  }
  check.error("expected false, true or {tolerance: F} (F > 0: how many local mesh sizes the "
              "reader's mesh may lie off the writer's), got " +
              (check.isScalar() ? "'" + text + "'" : std::string("a list")));
}

void loadExchanges(const Settings& exchange, Scene& scene) {
  std::vector<ExchangeSettings>& out = scene.coupling.exchanges;
  std::map<std::pair<std::string, std::string>, int> received; // (data, to) -> line
  std::map<std::string, int> dimensions;                          // data -> dimension
  for (const Settings& e : exchange.elements()) {
    if (!e.isMap()) {
      e.error("expected a mapping with data, from and to");
      continue;
    }
    ExchangeSettings x;
    x.line = e.line();
    const Settings data = e.required("data");
    x.data = data.string("");
    if (data.isScalar() && x.data.empty()) data.error("must not be empty");
    const Endpoint from = resolve(e.required("from"), scene);
    const Settings toNode = e.required("to");
    const Endpoint to = resolve(toNode, scene);
    x.from = from.participant;
    x.fromMesh = from.mesh;
    x.to = to.participant;
    x.toMesh = to.mesh;
    if (!x.from.empty() && x.from == x.to) {
      toNode.error("is the same participant as from ('" + x.to +
                   "'); data is exchanged between two different participants");
    }
    x.initialize = e.boolean("initialize", false);
    loadDimension(e, data, x);
    loadMapping(e, x);
    loadOverlapCheck(e.child("check-overlap"), x);
    if (!x.data.empty()) {
      if (auto [first, inserted] = dimensions.emplace(x.data, x.dimension);
          !inserted && first->second != x.dimension) {
        e.child("dimension").error("'" + x.data + "' is exchanged elsewhere with dimension " +
                                   std::to_string(first->second));
      }
    }
    if (!x.data.empty() && !x.to.empty()) {
      // Keyed on what the reader receives: a converted pressure arrives as Force.
      if (auto [first, inserted] = received.emplace(std::pair{x.readData, x.to}, x.line);
          !inserted) {
        e.error("'" + x.readData + "' is already sent to '" + x.to + "' by the exchange at line " +
                std::to_string(first->second) + "; a participant receives each data once");
      }
    }
    e.finish();
    out.push_back(std::move(x));
  }
  if (exchange.isSequence() && exchange.raw().size() == 0) {
    exchange.error("must list at least one exchange");
  }
}

std::vector<std::string> exchangedData(const Scene& scene) {
  std::vector<std::string> names;
  for (const auto& x : scene.coupling.exchanges) {
    if (!x.data.empty() && std::find(names.begin(), names.end(), x.data) == names.end()) {
      names.push_back(x.data);
    }
  }
  return names;
}

// Records an error unless `node` names data that some exchange carries.
bool checkExchanged(const Settings& node, const std::string& name, const Scene& scene) {
  const std::vector<std::string> exchanged = exchangedData(scene);
  if (std::find(exchanged.begin(), exchanged.end(), name) != exchanged.end()) return true;
  node.error(notIn("data", name, "coupling.exchange", exchanged));
  return false;
}

void loadConvergence(const Settings& coupling, const std::string& scheme, Scene& scene) {
  if (isExplicitName(scheme)) {
    const Settings convergence = coupling.child("convergence");
    if (convergence.present()) {
      convergence.error("applies only to implicit schemes (an explicit scheme does not "
                        "iterate); remove it or change the scheme");
    }
    return;
  }
  // With the scheme missing or misspelled, still check what is there, but require nothing.
  const Settings convergence =
      isImplicitName(scheme) ? coupling.required("convergence") : coupling.child("convergence");
  for (const Settings& c : convergence.elements()) {
    if (!c.isMap()) {
      c.error("expected a mapping with data and relative, absolute or residual-relative");
      continue;
    }
    ConvergenceSettings out;
    out.line = c.line();
    const Settings data = c.required("data");
    out.data = data.string("");
    if (!out.data.empty()) checkExchanged(data, out.data, scene);
    const std::vector<std::pair<std::string, ConvergenceKind>> kinds = {
        {"relative", ConvergenceKind::Relative},
        {"absolute", ConvergenceKind::Absolute},
        {"residual-relative", ConvergenceKind::ResidualRelative}};
    int given = 0;
    for (const auto& [key, kind] : kinds) {
      const Settings limit = c.child(key);
      if (!limit.present()) continue;
      if (++given > 1) {
        limit.error("give one of relative:, absolute: or residual-relative: per entry (use "
                    "several entries for several criteria)");
        continue;
      }
      out.kind = kind;
      out.limit = limit.number(out.limit, Range::positive());
    }
    if (given == 0) c.error("missing required key 'relative' (or 'absolute', 'residual-relative')");
    c.finish();
    scene.coupling.convergence.push_back(std::move(out));
  }
  if (isImplicitName(scheme) && convergence.isSequence() && convergence.raw().size() == 0) {
    convergence.error(scheme + " needs at least one criterion, e.g. "
                               "[{data: Pressure, relative: 1e-5}]");
  }
}

// Records an error on each present key that the chosen method does not use.
void rejectForMethod(const Settings& acceleration, const std::string& method,
                     const std::vector<std::pair<std::string, std::vector<std::string>>>& uses) {
  for (const auto& [key, methods] : uses) {
    const Settings node = acceleration.child(key);
    if (!node.present() || method.empty()) continue;
    if (std::find(methods.begin(), methods.end(), method) != methods.end()) continue;
    std::string list;
    for (const auto& m : methods) list += (list.empty() ? "" : ", ") + m;
    node.error("applies only to method: " + list);
  }
}

void loadQuasiNewton(const Settings& acceleration, AccelerationSettings& out) {
  out.columns = acceleration.integer("columns", out.columns, Range::atLeast(1));
  out.reuseWindows = acceleration.integer("reuse-windows", out.reuseWindows, Range::atLeast(0));
  const Settings filter = acceleration.child("filter");
  if (filter.present()) {
    const std::string type = filter.child("type").choice({"none", "qr1", "qr2"}, "qr2");
    out.filter = type == "none" ? QrFilter::None : type == "qr1" ? QrFilter::Qr1 : QrFilter::Qr2;
    out.filterLimit = filter.number("limit", out.filterLimit, Range{0.0, 1.0, true});
    filter.finish();
  }
  const Settings restart = acceleration.child("restart");
  if (restart.present()) {
    const std::string mode =
        restart.child("mode").choice({"none", "zero", "last-window"}, "last-window");
    out.restart = mode == "none"   ? ImvjRestart::None
                  : mode == "zero" ? ImvjRestart::Zero
                                   : ImvjRestart::LastWindow;
    out.chunkWindows = restart.integer("chunk-windows", out.chunkWindows, Range::atLeast(1));
    restart.finish();
  }
}

void loadPreconditioner(const Settings& acceleration, AccelerationSettings& out) {
  const Settings p = acceleration.child("preconditioner");
  if (!p.present()) return;
  const std::string type =
      p.child("type").choice({"constant", "value", "residual", "residual-sum"}, "residual-sum");
  out.preconditioner = type == "constant"   ? PreconditionerKind::Constant
                       : type == "value"    ? PreconditionerKind::Value
                       : type == "residual" ? PreconditionerKind::Residual
                                            : PreconditionerKind::ResidualSum;
  const Settings factors = p.child("factors");
  if (factors.present()) {
    if (type != "constant") factors.error("applies only to type: constant");
    out.preconditionerFactors = factors.numbers(Range::positive());
    if (factors.isSequence() && out.preconditionerFactors.size() != out.data.size())
      factors.error("give one factor per entry of coupling.acceleration.data (" +
                    std::to_string(out.data.size()) + "), got " +
                    std::to_string(out.preconditionerFactors.size()));
  } else if (type == "constant") {
    p.error("missing required key 'factors' (one weight per accelerated data)");
  }
  p.finish();
}

void loadAcceleration(const Settings& acceleration, const std::string& scheme, Scene& scene) {
  if (!acceleration.present()) return;
  if (isExplicitName(scheme)) {
    acceleration.error("applies only to implicit schemes (an explicit scheme does not "
                       "iterate); remove it or change the scheme");
    return;
  }
  AccelerationSettings& out = scene.coupling.acceleration;
  const Settings methodNode = acceleration.child("method");
  // "" for a misspelled method (reported): keys that depend on it are then not checked against it.
  const std::string method =
      methodNode.present()
          ? methodNode.choice({"none", "constant", "aitken", "iqn-ils", "iqn-imvj"}, "")
          : "none";
  out.method = method == "constant"   ? AccelerationMethod::Constant
               : method == "aitken"   ? AccelerationMethod::Aitken
               : method == "iqn-ils"  ? AccelerationMethod::IqnIls
               : method == "iqn-imvj" ? AccelerationMethod::IqnImvj
                                      : AccelerationMethod::None;
  const std::vector<std::string> qn = {"iqn-ils", "iqn-imvj"};
  rejectForMethod(acceleration, method,
                  {{"relaxation", {"constant"}},
                   {"initial-relaxation", {"aitken", "iqn-ils", "iqn-imvj"}},
                   {"preconditioner", {"aitken", "iqn-ils", "iqn-imvj"}},
                   {"columns", qn},
                   {"complement-relaxation", qn},
                   {"filter", qn},
                   {"reuse-windows", {"iqn-ils"}},
                   {"restart", {"iqn-imvj"}}});
  out.relaxation = acceleration.number("relaxation", out.relaxation, Range{0.0, 1.0, true});
  out.initialRelaxation =
      acceleration.number("initial-relaxation", out.initialRelaxation, Range{0.0, 1.0, true});
  out.complementRelaxation = acceleration.number("complement-relaxation", out.complementRelaxation,
                                                 Range{0.0, 1.0, true});
  const Settings data = acceleration.child("data");
  const bool serial = scheme == kImplicit;
  for (const Settings& element : data.elements()) {
    if (!element.present()) element.error("expected a data name, got nothing");
    const std::string name = element.string("");
    if (name.empty()) continue;
    if (std::find(out.data.begin(), out.data.end(), name) != out.data.end()) {
      element.error("'" + name + "' is listed twice");
    } else if (checkExchanged(element, name, scene)) {
      // In a serial scheme the second participant reads the first's data at once, so only the
      // second's data pass through the convergence loop and can be relaxed.
      const auto& order = scene.coupling.order;
      for (const auto& e : scene.coupling.exchanges)
        if (serial && e.data == name && order.size() == 2 && e.from == order[0])
          element.error("'" + name + "' is written by " + e.from + ", the first participant of "
                        "the serial scheme; relax data written by " + order[1] + " instead");
      out.data.push_back(name);
    }
  }
  loadQuasiNewton(acceleration, out);
  loadPreconditioner(acceleration, out);
  if (method != "none" && !method.empty()) {
    if (!data.present()) {
      acceleration.error("missing required key 'data' (the data to accelerate, e.g. "
                         "[CrossSectionLength])");
    } else if (data.isSequence() && data.raw().size() == 0) {
      data.error("must list at least one data name");
    }
  }
  acceleration.finish();
}

void loadDivergence(const Settings& divergence, CouplingSettings& out) {
  if (!divergence.present()) return;
  out.divergence.growingIterations = divergence.integer(
      "growing-iterations", out.divergence.growingIterations, Range::atLeast(0));
  out.divergence.growthFactor =
      divergence.number("growth-factor", out.divergence.growthFactor, Range::nonNegative());
  divergence.finish();
}

} // namespace

void loadCoupling(const yaml::Settings& coupling, Scene& scene) {
  CouplingSettings& out = scene.coupling;
  const std::string scheme = coupling.required("scheme").choice(
      {kExplicit, kImplicit, kParallelExplicit, kParallelImplicit}, "");
  out.scheme = scheme == kExplicit           ? SchemeKind::SerialExplicit
               : scheme == kParallelExplicit ? SchemeKind::ParallelExplicit
               : scheme == kParallelImplicit ? SchemeKind::ParallelImplicit
                                             : SchemeKind::SerialImplicit;
  loadOrder(coupling.child("order"), scheme, scene);
  const Settings exchange = coupling.required("exchange");
  loadExchanges(exchange, scene);
  loadConvergence(coupling, scheme, scene);
  out.maxIterations = coupling.integer("max-iterations", out.maxIterations, Range::atLeast(1));
  out.minIterations = coupling.integer("min-iterations", out.minIterations, Range::atLeast(1));
  if (out.minIterations > out.maxIterations) {
    coupling.child("min-iterations")
        .error("must be <= coupling.max-iterations (" + std::to_string(out.maxIterations) +
               "), got " + std::to_string(out.minIterations));
  }
  out.abortOnMaxIterations =
      coupling.child("on-max-iterations").choice({"continue", "abort"}, "continue") == "abort";
  out.predictor = coupling.child("predictor").choice({"constant", "linear"}, "constant") == "linear"
                      ? CouplingSettings::Predictor::Linear
                      : CouplingSettings::Predictor::Constant;
  loadAcceleration(coupling.child("acceleration"), scheme, scene);
  loadDivergence(coupling.child("divergence"), out);
  coupling.finish();
}

} // namespace systole::config::detail
