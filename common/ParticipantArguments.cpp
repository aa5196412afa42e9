#include "common/ParticipantArguments.hpp"

#include "common/runtime/SolverArguments.hpp"

namespace systole {

ParticipantArguments parseParticipantArguments(int argc, char** argv, const std::string& program) {
  const runtime::SolverArguments args = runtime::parseSolverArguments(argc, argv, program, false);
  return {args.scene, args.participant, args.check};
}

} // namespace systole
