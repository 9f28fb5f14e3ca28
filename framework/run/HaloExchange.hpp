#pragma once
// The halo of a distributed run: the particles of this rank that each other rank needs as
// remote ghosts (those within reach of the other's particles, directly or through a periodic
// face), chosen at each neighbour-list rebuild, and the exchange that fills the remote ghosts
// of any per-particle field from their owners (RemoteGhosts: every stage's state, and every
// field a module extends to the ghosts). A rank exchanges with its neighbours only, one
// message each way per neighbour and field.
//
// A rank that fails inside a collective section (a module throws during a right-hand side)
// would leave the others waiting in their next exchange; settle() ends every section: a rank
// there answers each exchange still addressed to it with a failure message, so that its
// neighbours stop too (RemoteFailure), until every rank has arrived (docs/distributed.md).
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "framework/base/Communicator.hpp"
#include "framework/module/GhostSet.hpp"

namespace pecm {

// An exchange was answered by a rank that had failed: the section stops here too.
struct RemoteFailure : std::runtime_error {
  RemoteFailure() : std::runtime_error("another rank failed") {}
};

class HaloExchange : public RemoteGhosts {
 public:
  // Chooses the halo of the n owned points x (particle-major, `dimension` coordinates) with
  // reaches E (a pair interacts within the larger reach of the two): point j goes to rank q if
  // it lies in the bounding box of q's boxes x_i +- E_i, or within E_j of the bounding box of
  // q's points, directly or shifted by a period (period[a] > 0 on periodic axes); then fills
  // the remote ghosts' ids from id (n owned ids). Collective.
  void select(const double* x, std::size_t n, int dimension, const double* reach,
              const double* period, const std::int64_t* id);
  std::size_t count() const override { return received_; }
  void fill(void* a, std::size_t bytes, std::size_t n) const override;
  // The reverse of fill: the remote ghosts' elements of `a` (ghost r at a + (n + r) * bytes)
  // go back to their owners, and `received` holds, for each element k that this rank sends
  // in fill (its particle sentIndex()[k]), the value of its ghost on the neighbour rank.
  // Collective.
  void returnToOwners(const void* a, std::size_t bytes, std::size_t n,
                      std::vector<char>& received) const;
  const std::vector<std::size_t>& sentIndex() const { return sendIndex_; }
  // The ids of the remote ghosts, in ghost order.
  const std::vector<std::int64_t>& remoteIds() const { return remoteIds_; }
  // The neighbour ranks at the last selection.
  std::size_t neighbourRanks() const { return neighbours_.size(); }
  // Exchanges (fill calls) and bytes this rank has sent in them since the program started.
  long exchanges() const { return exchanges_; }
  double bytesSent() const { return bytesSent_; }
  // Seconds this rank spent in exchanges (packing, sending, waiting for its neighbours), and
  // at the ends of collective sections (waiting for the slowest rank), since the start.
  double exchangeSeconds() const { return exchangeSeconds_; }
  static double settleSeconds();
  // Ends a collective section (see above). Collective.
  static void settle();

 private:
  struct Neighbour {
    int rank;
    std::size_t sendBegin, sendCount;  // in sendIndex_
    std::size_t recvBegin, recvCount;  // remote ghost offsets
  };
  std::vector<Neighbour> neighbours_;
  std::vector<std::size_t> sendIndex_;
  std::size_t received_ = 0;
  std::vector<std::int64_t> remoteIds_;
  // Kept between exchanges (13 per right-hand side for sph): no allocation per exchange.
  mutable std::vector<char> sendBuffer_;
#ifdef PECM_WITH_MPI
  mutable std::vector<MPI_Request> requests_;
  mutable std::vector<MPI_Status> statuses_;
#endif
  mutable long exchanges_ = 0;
  mutable double bytesSent_ = 0.0;
  mutable double exchangeSeconds_ = 0.0;
};

}  // namespace pecm
