#pragma once
// The timed exchanges of bench/transport. An "exchange" is what one coupling iteration moves for
// one participant: an Advance with one vector block of n vertices (3 doubles each) to the
// coupler, and a Step with a block of the same size back. The raw baselines move the same bytes
// the same way (there and back) with nothing but the transport.
#include <cstddef>
#include <string>

namespace systole::bench {

/// Seconds per exchange (median of `repeat`).
struct Timing {
  double raw = 0.0;
  double coupler = 0.0;
};

/// Both ends in this process, on two threads, over a stream socket: `kind` "tcp" (127.0.0.1) or
/// "unix" (a Unix-domain socket in the temporary directory).
Timing timeSocket(const std::string& kind, std::size_t vertices, int repeat);

/// A participant on 2 ranks, `vertices` split in halves, over TCP loopback (each rank and the
/// coupler end on their own threads and IoThreads). `gather`: rank 1 sends its half to rank 0
/// over a plain socket, rank 0 exchanges the whole with the coupler and sends rank 1's half of
/// the answer back ("rank 0 gathers"); else each rank exchanges its half on its own channel and
/// the coupler end joins and cuts the halves as ParticipantHub does ("each rank talks").
/// Seconds per exchange, median.
double timeTwoRanks(std::size_t vertices, int repeat, bool gather);

/// Runs on 2 MPI ranks (one job): rank 0 is the coupler end, rank 1 the participant. Returns the
/// timing on rank 1 (zeros on rank 0).
Timing timeMpi(std::size_t vertices, int repeat);

} // namespace systole::bench
