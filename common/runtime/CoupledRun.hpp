#pragma once
// The coupled run of every solver, written once: initial data, initialize(), then per step
// checkpoint / read / solve / write / advance, restoring repeated windows, until the coupling
// ends. A model says only what is its own through CoupledModel (save, restore, set inputs,
// step, outputs); the coupling object is systole::Participant in the executables and a scripted
// fake in the tests, so the window bookkeeping is tested without a coupler.
#include <cstdint>
#include <string>
#include <vector>

namespace systole::runtime {

/// One data array a model writes on its coupling mesh: the coupler's data name and the values,
/// values.size() / vertices per vertex.
struct CouplingData {
  std::string name;
  std::vector<double> values;
};

class CoupledModel {
public:
  virtual ~CoupledModel() = default;

  /// Keeps the state a repeated window returns to (at the windows the scheme asks for).
  virtual void save() = 0;
  /// Returns to the last save(): the window is repeated.
  virtual void restore() = 0;

  /// The step to take when `remaining` [s] of the window are left (default: all of it).
  virtual double stepSize(double remaining) const { return remaining; }
  /// The data read before each step, at this time from the step's start (default: its end).
  virtual std::string inputName() const = 0;
  virtual double inputTime(double dt, double /*remaining*/) const { return dt; }
  /// Takes the values read (getDataDimensions() per vertex) for the step of `dt` [s].
  virtual void setInputs(const std::vector<double>& values, double dt, double remaining) = 0;
  virtual void step(double dt) = 0;
  /// What the model writes after each step, and before initialize() when the scheme asks for
  /// initial data.
  virtual std::vector<CouplingData> outputs() const = 0;
  /// After a window the coupling accepted; `last`: the coupling has ended.
  virtual void windowComplete(bool last) { (void)last; }
};

/// The largest fluid-style step: the window's remainder, or `largest` when that is smaller. A
/// remainder only a rounding error above `largest` is taken whole, so no sliver step follows.
inline double stepWithin(double remaining, double largest) {
  return remaining <= largest * (1.0 + 1e-9) ? remaining : largest;
}

/// Runs `model` coupled on `mesh`, whose vertices (and faces) the caller has registered as
/// `ids`, from initialize() to finalize(). `Coupling` has systole::Participant's methods; vertex
/// ids are std::int32_t (systole::VertexID).
template <class Coupling>
void runCoupled(Coupling& participant, CoupledModel& model, const std::string& mesh,
                const std::vector<std::int32_t>& ids) {
  auto writeOutputs = [&] {
    for (const CouplingData& data : model.outputs()) participant.writeData(mesh, data.name, ids, data.values);
  };
  if (participant.requiresInitialData()) writeOutputs();
  participant.initialize();
  const std::string input = model.inputName();
  std::vector<double> values(ids.size() * participant.getDataDimensions(mesh, input));
  while (participant.isCouplingOngoing()) {
    if (participant.requiresWritingCheckpoint()) model.save();
    const double remaining = participant.getMaxTimeStepSize();
    const double dt = model.stepSize(remaining);
    participant.readData(mesh, input, ids, model.inputTime(dt, remaining), values);
    model.setInputs(values, dt, remaining);
    model.step(dt);
    writeOutputs();
    participant.advance(dt);
    if (participant.requiresReadingCheckpoint()) model.restore();
    else if (participant.isTimeWindowComplete()) model.windowComplete(!participant.isCouplingOngoing());
  }
  participant.finalize();
}

} // namespace systole::runtime
