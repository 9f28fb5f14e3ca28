#pragma once
// A section that every rank of a distributed run runs together (a right-hand side, a step's
// checks, an output): if it throws on any rank, every rank throws the same error, the type and
// message of the lowest rank that failed (naming that rank), so that all ranks take the same
// branch: a step rejected anywhere is rejected everywhere, a guard that stops one rank stops
// all with one message (docs/distributed.md). On one rank it is the call itself.
// A section may hold halo exchanges anywhere (a rank that failed answers them, settle()), but
// its reductions over all ranks (Communicator) only before anything in it that may throw: a
// rank that failed earlier in the section would not join them.
#include <exception>
#include <string>

#include "framework/base/Communicator.hpp"
#include "framework/base/Errors.hpp"
#include "framework/run/HaloExchange.hpp"

namespace pecm {

template <class F>
void collectively(F&& f) {
  const Communicator& comm = Communicator::world();
  if (!comm.distributed()) {
    f();
    return;
  }
  // 0 none, 1 another rank's failure seen here, then the kinds of errors.
  enum Kind { kNone, kRemote, kNonPhysical, kCollapse, kUnstable, kInput, kOther };
  Kind kind = kNone;
  std::string what;
  try {
    f();
  } catch (const RemoteFailure&) {
    kind = kRemote;
  } catch (const NonPhysicalStateError& e) {
    kind = kNonPhysical, what = e.what();
  } catch (const StepCollapseError& e) {
    kind = kCollapse, what = e.what();
  } catch (const UnstableError& e) {
    kind = kUnstable, what = e.what();
  } catch (const InputError& e) {
    kind = kInput, what = e.what();
  } catch (const std::exception& e) {
    kind = kOther, what = e.what();
  }
  HaloExchange::settle();
  const int origin = comm.first(kind > kRemote);
  if (origin == comm.size()) return;
  int agreed = static_cast<int>(kind);
  agreed = std::stoi(comm.broadcast(std::to_string(agreed), origin));
  what = comm.broadcast(what, origin);
  if (what.rfind("rank ", 0) != 0) what = "rank " + std::to_string(origin) + ": " + what;
  switch (agreed) {
    case kNonPhysical:
      throw NonPhysicalStateError(what);
    case kCollapse:
      throw StepCollapseError(what);
    case kUnstable:
      throw UnstableError(what);
    case kInput:
      throw InputError(what);
    default:
      throw std::runtime_error(what);
  }
}

}  // namespace pecm
