#pragma once
// A run of one scene in D dimensions: builds the matters (through the catalog), the particle
// cloud, the boundaries, the method's modules and the scheduler, then integrates with ARKODE
// and writes snapshots, history and the XDMF index. Construction validates everything, so
// `pecm check` is constructing a Simulation and not running it.
#include <chrono>
#include <csignal>
#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

#include "framework/base/Communicator.hpp"
#include "framework/catalog/Catalog.hpp"
#include "framework/core/SubstantialMatter.hpp"
#include "framework/diagnostics/ErrorMetrics.hpp"
#include "framework/diagnostics/InterfaceGap.hpp"
#include "framework/exact/RadialProblem.hpp"
#include "framework/exact/RiemannProblem.hpp"
#include "framework/io/Hdf5Reader.hpp"
#include "framework/io/OutputTypes.hpp"
#include "framework/neighbors/NeighborList.hpp"
#include "framework/run/HaloExchange.hpp"
#include "framework/run/ParticleCloud.hpp"
#include "framework/run/Restart.hpp"
#include "framework/run/Scheduler.hpp"
#include "framework/scene/Scene.hpp"
#include "framework/time/BinnedLeapfrogIntegrator.hpp"

namespace pecm {

class TimeIntegrator;
class RunOutput;
class Decomposition;
template <int D>
class RunGuards;

struct Progress {
  double t, tEnd, dt, wallSeconds;
  long step;
};

struct RunOptions {
  std::filesystem::path outDir = "results";
  std::string outStem;  // output files OUTDIR/<outStem>.h5/.xdmf; empty: the scene's stem
  bool writeOutput = true;
  std::function<void(const Progress&)> progress;          // called after every step
  const volatile std::sig_atomic_t* interrupt = nullptr;  // a signal's number: stop cleanly
  std::filesystem::path restartFile;  // continue the run of this output file (--restart)
  std::function<void(const std::string&)> explain;  // given the module graph before the run
  // The plausibility findings (Plausibility.hpp): errors with `strict`, else given to `warn`.
  bool strict = false;
  bool force = false;  // replace DIR/<stem>.h5 of another scene with the same stem
  std::function<void(const std::string&)> warn;
};

struct RunSummary {
  std::string method;
  long steps = 0;
  long rhsEvaluations = 0;
  long particleUpdates = 0;  // particle right-hand sides (fewer than n per evaluation: bins)
  long integratorReals = 0;  // ARKODE's workspace, in doubles
  long rejectedSteps = 0;    // steps retried with half the step (a stage was not physical)
  long neighborBuilds = 0;
  long neighborLists = 0;         // owners' lists gathered (fewer than n per build: bins)
  long orderInversionSteps = 0;   // 1D: steps that ended with neighbours out of order
  double deepestInversion = 0.0;  // the deepest passing, in smoothing lengths
  double wallSeconds = 0.0;
  double endTime = 0.0;
  std::size_t particles = 0;
  io::HistoryRow initial, final;
  double momentumScale = 0.0;  // sum m |v| at the end (or start, if larger)
  std::filesystem::path h5File, xdmfFile;
  std::vector<std::string> modules;
  std::vector<std::string> moduleReports;  // Scheduler::reports at the end
  std::string integrator;                  // TimeIntegrator::describe()
  long implicitEvaluations = 0;            // of the implicit part (IMEX runs)
  long linearIterations = 0;               // GMRES iterations (IMEX runs)
  ErrorReport report;  // drifts; errors against the exact solution where the scene has one
  std::string exactFailure;
  std::vector<std::string> warnings;  // the plausibility findings (Plausibility.hpp)
  std::string estimate;               // the run-time estimate before the run
  // A distributed run (docs/distributed.md): its ranks, the migrations of particles between
  // them, and at the last neighbour rebuild the remote ghosts of all ranks together and the
  // most neighbour ranks one rank exchanged with.
  int ranks = 1;
  long migrations = 0;
  long rebalances = 0;  // new partitions ([run] rebalance)
  long haloParticles = 0;
  long haloNeighbours = 0;
  long haloExchanges = 0;        // per rank (every rank exchanges as often)
  double haloBytes = 0.0;        // sent by all ranks together
  double exchangeSeconds = 0.0;  // the most one rank spent in exchanges
  double settleSeconds = 0.0;    // the most one rank waited at the ends of sections
};

// The /errors group of the output file for a report.
io::ErrorRecord errorRecord(const ErrorReport& report);

class TimeIntegrator;

template <int D>
class Simulation {
 public:
  Simulation(const Scene& scene, const Catalog& catalog);
  ~Simulation();

  RunSummary run(const RunOptions& options);

  // Evaluates the right-hand side for state y (same layout as the cloud's state): the
  // explicit part (every module when none is implicit).
  void rhs(double t, const double* y, double* ydot);
  // The implicit part: the modules in TimePart::Implicit (heat conduction when implicit).
  void rhsImplicit(double t, const double* y, double* ydot);
  // The rates of the `active` particles only, and each one's stable step at Courant number 1
  // from its own rates (hydro limits and energy positivity) into ownStep (individual steps).
  void rhsSubset(double t, const double* y, double* ydot, std::span<const Index> active,
                 double* ownStep);
  // The real particles in i's neighbour list (a ghost as its source; a remote ghost as
  // itself, n + r), into out.
  void realNeighbours(std::size_t i, std::vector<Index>& out);
  // The halo as the individual steps' limiter and wake-up see it (empty on one rank).
  BinnedLeapfrogIntegrator::Ranks binRanks();
  // The module graph and the integrator that will run it (pecm run --explain).
  std::string explain() const;
  // Largest stable step at Courant number 1, from the latest right-hand-side evaluation (the
  // smallest of all ranks): localStableStep, then reduceStableStep.
  double stableStep(double t, const double* y);
  // This rank's limit (a right-hand side first if there are no rates), and its reduction over
  // the ranks: a collective section holds the first alone, so that a rank that fails in it
  // does not leave the others in the reduction.
  void localStableStep(double t, const double* y);
  double reduceStableStep();
  // Positivity limit: no step lowers a particle's e by more than half (at Courant number 1) of
  // its distance to the EOS's admissible bound, e - minimumEnergy(rho), at the latest rates.
  StepLimit energyLimitedStep(const double* y) const;
  // What set the latest stable step (particle, matter, state, rates), for messages.
  std::string describeStepLimit() const;
  // The same from the rank whose particle set it (collective; describeStepLimit on one rank).
  std::string stepLimitText() const;

  // The cloud of this rank: its own particles (all of them on one rank), then the ghosts.
  const ParticleCloud<D>& cloud() const { return cloud_; }
  ParticleCloud<D>& cloud() { return cloud_; }
  const std::vector<const SubstantialMatter*>& matters() const { return matterView_; }
  const Scheduler<D>& scheduler() const { return *scheduler_; }
  const NeighborList<D>& neighbors() const { return neighbors_; }
  // The scene's two-state Riemann problem, if it is one.
  const std::optional<RiemannProblem>& riemannProblem() const { return riemann_; }
  // The scene's Noh or Sedov problem, if it is one.
  const std::optional<RadialProblem>& radialProblem() const { return radial_; }
  // Why a two-matter 1D scene has no exact solution (empty if it has one or is no such scene).
  const std::string& exactFailure() const { return exactFailure_; }
  // Mass transfer at the end of a step at time t (an explosive's burn): the modules set the
  // new matters, and the cloud is regrouped by matter (a stable counting sort) so that each
  // matter's particles stay one range. Returns the new index of each old particle, or nothing
  // if no particle moved. Neighbour lists and rates are invalidated; the caller resets ARKODE.
  std::vector<Index> transferMatter(double t);
  // Updates p and c of the cloud's current state (for output and diagnostics).
  void updateDerived();
  // The density of the current state: the state's rho, or the summation (density summation).
  const double* density() const;
  // A distributed run (docs/distributed.md): this rank holds part of the particles, and
  // halo() the remote ghosts it needs; particles() counts those of every rank.
  bool distributed() const { return distributed_; }
  const HaloExchange& halo() const { return halo_; }
  std::size_t particles() const { return globalParticles_; }

 private:
  void buildMatters();
  void buildBoundaries();
  // The scene's Noh or Sedov problem (walls through its center are symmetry planes).
  void findRadialProblem();
  // Bad input unless discretization.allow_gaps: matter regions that leave gaps.
  void checkForGaps() const;
  void buildParticles();
  // A distributed run: Zoltan's partition of the whole cloud, of which this rank keeps its part
  // (SimulationDistributed.cpp).
  void distribute();
  // Keeps the real particles keep (in order), in every per-particle array.
  void keepParticles(const std::vector<Index>& keep);
  // Sends each particle to rank dest[i]; every rank's particles then in the one-rank order.
  void migrate(const std::vector<int>& dest);
  // A distributed mass transfer: every particle's place in the one-rank cloud after the
  // regrouping by matter (a stable partition over all ranks), each rank's particles in that
  // order; the new local index of each old one (collective).
  std::vector<Index> regroupAcrossRanks();
  // A new partition of the whole cloud at positions x (every particle's, in the one-rank order,
  // alike on every rank: a restart's snapshot), and each particle sent to its new rank. Collective.
  void repartition(const double* x);
  // The order keys of every point after a rebuild's ghosts (NeighborOrderKey): reals and remote
  // ghosts by place (serial_), images by the boundaries (firstImage[b]: boundary b's first
  // ghost).
  void makeOrderKeys(const std::vector<std::size_t>& firstImage);
  // The whole cloud's state in the one-rank order (serial_) on rank 0 (collective): gathered_,
  // with the density of density() in its rho. On one rank nothing (the cloud is the whole).
  void gatherCloud();
  // Each rank's block of places (serial_; rank r: [N r / R, (r + 1) N / R)) in order
  // (collective): blocked_, from blockOffset_, which the parallel output writes and the history
  // sums add in rank order. On one rank nothing.
  void blockCloud();
  void collectCloud(ParticleCloud<D>& into, bool toRankZero, std::size_t& offset);
  // After blockCloud: the conservation totals and the sum of m |v| of the whole cloud, on every
  // rank, the one-rank sums bit for bit (collective).
  io::HistoryRow historyRow(double t) const;
  double wholeMomentumScale() const;
  // Rank 0 of a distributed run, after gatherCloud: the interface tracker and the initial
  // positions in the rows of gathered_ (the tracker and wholeInitialX_ name particles by id);
  // on one rank the tracker and initialX_ as they are.
  InterfaceGapTracker gapTrackerInRows() const;
  std::vector<double> initialXInRows() const;
  // Rank 0: gathered_ in id order (the distributed order guard reads it so after a transfer).
  void orderGatheredById();
  // This rank's rows of a snapshot (after blockCloud): the whole cloud on one rank.
  io::SnapshotView outputView(double t, long step) const;
  // The cloud the outputs and reports read (rank 0 of a distributed run: gathered_).
  const ParticleCloud<D>& wholeCloud() const { return distributed_ ? gathered_ : cloud_; }
  const double* wholeDensity() const { return distributed_ ? gathered_.rho() : density(); }
  bool writesOutput() const { return !distributed_ || Communicator::world().rank() == 0; }
  // Bad input: a particle of one matter inside the shape of another (shapes other than boxes).
  void checkShapeOverlaps() const;
  // Adds each matter's hot spot energy to e of its particles within the spot, per unit mass.
  void depositHotSpots();
  void buildModules();
  // A restart of a run with mass transfer: the cloud takes the snapshot's particle order (by
  // id) and matters. False if those matters are not grouped in id order.
  bool adoptOrder(const std::vector<std::int64_t>& id, const std::vector<std::int32_t>& matter);
  // New particle k is old particle from[k], in every per-particle array.
  void permuteParticles(const std::vector<Index>& from);
  // Sets each matter's range from the cloud's matter ids; false if they are not grouped.
  bool updateRanges();
  void prepareStage(double t, const double* y);
  // The state y at t as a stage without its ghosts, neighbours and derived fields (the
  // integrator's check of an accepted step reads x, v, rho and e only).
  StageContext<D> stateView(double t, const double* y) const;
  // Zeroes ydot and points the stage's rates into it.
  void bindRates(double* ydot);
  void updateSmoothingLengths(const double* rho);
  // With density summation: the summed density at the current positions (summedRho_), which
  // outputs show and the next step's smoothing lengths use. ARKODE's copy of the state is never
  // modified: under summation the state's rho has rate zero and is not used. Leaves stage_
  // pointing at the summation; callers prepare the stage again before reading it.
  void updateSummedDensity(double t);
  // When the summation solves h (grad-h SPH): repeats it with neighbour lists built for the h
  // it found until h changes by less than 1e-12 (at most 20 times), so that the first state's
  // h is the solution, not bounded by lists built for the lattice's h.
  void settleSmoothingLengths(double t);
  // After a snapshot, when the summation solves h: the solve again at the snapshot's state from
  // the snapshot's h, with lists built for it, as restoreState and a restart's first summation
  // do (so that a restart continues the run bitwise).
  void resumeSolvedH(double t);
  // summation_start = "pressure": each particle's e from its initial pressure and its summed
  // density (a run's start, after the first summation).
  void startFromPressure();
  // summation_start = "mass": each particle's mass scaled by its scene density over its summed
  // density, with the smoothing lengths settled again, until the two agree to 1e-12 (one pass
  // when the sums weigh particles by number, rho_i = m_i n_i; a fixed-point iteration of at
  // most 50 passes under mass weights), so that the first density and pressure fields are the
  // scene's and e keeps the scene's value.
  void startFromMass(double t);
  // Before each step: with summation and density-scaled h, h_i = h_over_dx (m_i / rho_i)^(1/D)
  // from the summed density, kept through the step's stages (so a snapshot's rho is the kernel
  // sum with the snapshot's h).
  void beginStep();
  void rebuildNeighbors(const double* x, const double* v, const double* rho, const double* e);
  io::SnapshotView snapshot(double t, long step) const;
  // Sets the state (x, v, e, rho, m, h) to a snapshot's (a restart); on several ranks each
  // takes its particles' rows of the whole snapshot, which the ranks then partition anew.
  void restoreState(const io::SnapshotData& s);
  void finishReport(RunSummary& summary) const;

  // The parts of run() (SimulationRun.cpp): what they share, the restart loader, the output
  // files and step, the step loop and its interruption by a signal.
  struct RunContext {
    const RunOptions& options;
    RunSummary& summary;
    RunOutput* out;
    std::unique_ptr<TimeIntegrator>* stepper;  // replaced when particles migrate
    RunGuards<D>* guards;
    std::chrono::steady_clock::time_point start;
    // The counts of the integrators that migrations replaced.
    long carriedRhs = 0, carriedImplicit = 0, carriedLinear = 0, carriedRejected = 0;
    long carriedUpdates = 0;  // this rank's particles' updates
    TimeIntegrator& integrator() const { return **stepper; }
    double wall() const {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
  };
  std::optional<RestartPoint> loadRestart(const RunOptions& options);
  RunOutput openOutput(const RunOptions& options, const RestartPoint* restart,
                       RunSummary& summary) const;
  // Writes a snapshot and its history row (and measures the interface gap); returns the row.
  io::HistoryRow writeOutput(RunOutput& out, ErrorReport& report, double t, long step,
                             const std::string& status, const std::string& reason);
  void stopOutput(RunOutput& out, ErrorReport& report, double t, long step,
                  const std::string& status, const std::string& reason);
  std::unique_ptr<TimeIntegrator> makeIntegrator(double t);
  // One step to at most tOut, a failure turned into an UnstableError that says why.
  double advance(TimeIntegrator& integrator, double tOut);
  // Steps from t to t_end (t follows the run, also when it throws).
  void stepLoop(RunContext& run, double& t);
  // At a snapshot (a restart point, where the integrator starts again on any rank count): when
  // the largest displacement since the last migration has passed half the Verlet skin on some
  // rank, each particle moves to the rank whose part holds it (Zoltan's point assignment on
  // the partition's cuts), and a new integrator takes the new cloud. Collective.
  void migrateIfMoved(RunContext& run, double t);
  // At a snapshot, with [run] rebalance: when the largest rank's work (its particles and their
  // neighbours) passes rebalance times the mean, a new RCB partition of the particles weighted
  // by their work, and each particle to its rank; true if it did. Collective.
  bool rebalanceIfUneven(RunContext& run, double t);
  // Sends each particle to rank dest[i] and starts a new integrator on the new cloud.
  void moveParticles(RunContext& run, double t, const std::vector<int>& dest);
  [[noreturn]] void interrupt(RunContext& run, double t, bool betweenOutputs, int signal);

  const Scene& scene_;
  const Catalog& catalog_;
  std::vector<std::unique_ptr<Matter>> matters_;
  std::vector<const SubstantialMatter*> matterView_;
  std::vector<SceneNode> substantialNodes_;  // the [[matter]] tables of matterView_, in order
  const SubstantialMatter* emptyMatter_ = nullptr;  // the first matter without region, if any
  std::vector<std::unique_ptr<Boundary<D>>> boundaries_;
  std::optional<RiemannProblem> riemann_;
  std::optional<RadialProblem> radial_;
  // The interface particles of a multi-material 2D/3D scene that is no Riemann problem.
  InterfaceGapTracker interfaceGaps_;
  std::string exactFailure_;
  std::vector<double> initialX_;  // positions at t = 0
  Region domain_;
  KernelVariant kernel_;
  double support_ = 2.0;        // kernel support in units of h
  double range_ = 0.0;          // kernel support radius times the largest h
  double skinFactor_ = 0.25;    // Verlet skin as a fraction of each interaction radius
  std::vector<double> radius_;  // interaction radius (support times h), real then ghost
  bool variableH_ = false;
  double hCap_ = kInfinity;  // discretization.max_h_over_dx times dx
  bool densitySummation_ = false;
  bool pressureStart_ = false;     // discretization.summation_start = "pressure"
  bool massStart_ = false;         // discretization.summation_start = "mass"
  bool summationSolvesH_ = false;  // the density writer solves h too (grad-h SPH)
  std::vector<double> summedRho_;
  ParticleCloud<D> cloud_;
  NeighborList<D> neighbors_;
  std::unique_ptr<Scheduler<D>> scheduler_;
  std::vector<std::vector<double>> derived_;  // derived fields by Field index (empty if unused)
  StageContext<D> stage_;
  std::vector<double> scratchRates_;
  bool haveRates_ = false;
  // The density summation of the latest explicit right-hand side: its positions, the h its
  // solve started from, and where its rho and h are. The step-end summation at the same
  // positions and start (the leapfrog's one evaluation, ERKStep's end-of-step one) takes it
  // instead of summing again: the same inputs give the same numbers.
  struct RhsSummation {
    bool valid = false;
    std::vector<double> x, hStart;
    const double* rho = nullptr;
    const double* h = nullptr;
  } rhsSummation_;
  StepLimit stepLimit_;
  // A distributed run (SimulationDistributed.cpp).
  bool distributed_ = false;
  std::size_t globalParticles_ = 0;
  HaloExchange halo_;
  std::vector<char> returned_;  // the remote ghosts' values returned to this rank (binRanks)
  std::vector<NeighborOrderKey> orderKeys_;
  ParticleCloud<D> gathered_;              // rank 0: the whole cloud in order (gatherCloud)
  ParticleCloud<D> blocked_;               // this rank's block of places (blockCloud)
  std::size_t blockOffset_ = 0;            // its first id
  std::vector<double> wholeInitialX_;      // the initial positions of every particle, in id order
  std::vector<std::int32_t> wholeMatter_;  // the scene's matter of every particle, in id order
  // Each particle's index in the one-rank cloud: its id until a mass transfer regroups the
  // cloud by matter (the order keys, the blocks and the gathered rows follow it).
  std::vector<std::int64_t> serial_;
  std::vector<Index> rowOfId_;  // rank 0: the row of each id in gathered_
  std::unique_ptr<Decomposition> decomposition_;
  std::vector<double> migratedFrom_;  // positions at the last migration
  long migrations_ = 0;
  long rebalances_ = 0;
};

// Builds and runs (or, with run = false, only builds) the scene in its dimension.
RunSummary runScene(const Scene& scene, const Catalog& catalog, const RunOptions& options,
                    bool run = true);

extern template class Simulation<1>;
extern template class Simulation<2>;
extern template class Simulation<3>;

}  // namespace pecm
