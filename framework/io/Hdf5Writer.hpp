#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "framework/io/OutputTypes.hpp"

namespace pecm::io {

// Owns one HDF5 identifier and releases it with the matching H5*close function.
// Uses the fixed-width types behind hid_t/herr_t so that this header does not need hdf5.h.
class H5Handle {
 public:
  using Id = std::int64_t;     // hid_t
  using Closer = int (*)(Id);  // H5Fclose, H5Gclose, H5Dclose, ...

  H5Handle() = default;
  H5Handle(Id id, Closer closer) noexcept : id_(id), closer_(closer) {}
  H5Handle(const H5Handle&) = delete;
  H5Handle& operator=(const H5Handle&) = delete;
  H5Handle(H5Handle&& other) noexcept;
  H5Handle& operator=(H5Handle&& other) noexcept;
  ~H5Handle() { reset(); }

  Id get() const noexcept { return id_; }
  explicit operator bool() const noexcept { return id_ >= 0; }
  Id release() noexcept;  // gives up ownership without closing
  void reset() noexcept;  // closes now, ignoring errors

 private:
  Id id_ = -1;
  Closer closer_ = nullptr;
};

// Owns one output file for a run: run metadata, atomic snapshots and the extendible history.
// Layout and guarantees are documented in docs/output-format.md.
//
// Parallel mode (a distributed run, built with MPI and parallel HDF5): every rank opens the
// file together through MPI-IO and calls every member with the same arguments; each rank's
// snapshot view holds its rows of the whole (SnapshotView::offset, total), written collectively
// into the one dataset, so the file is the one a single rank writes (docs/distributed.md).
// Rank 0 writes the history and zeros rows (every rank passes the same values).
class Hdf5Writer {
 public:
  // Truncates/creates.
  Hdf5Writer(const std::filesystem::path& file, const RunInfo& info, bool parallel = false);
  // Continues an existing output file (a restart): keeps its first `keep` snapshots and history
  // rows, removes the later ones, any snapshot being written and /errors; status "running".
  struct Resume {
    std::size_t keep;
  };
  Hdf5Writer(const std::filesystem::path& file, Resume resume, bool parallel = false);
  Hdf5Writer(const Hdf5Writer&) = delete;
  Hdf5Writer& operator=(const Hdf5Writer&) = delete;
  Hdf5Writer(Hdf5Writer&&) noexcept = default;
  Hdf5Writer& operator=(Hdf5Writer&&) noexcept = default;
  ~Hdf5Writer();

  // Creates /snapshots/NNNNNN (6-digit zero-padded counter 0, 1, 2, ...), atomically.
  void writeSnapshot(const SnapshotView& s);
  void appendHistory(const HistoryRow& row);
  // Writes the /errors group (once, at the end of a run).
  void writeErrors(const ErrorRecord& errors);
  // Ensures /xdmf/zeros (rows x 1 float64) has at least n rows; used by XDMF for D = 1.
  void writeZeros(std::size_t n);
  // Sets the root attributes `status` ("running" from creation, then "complete", "aborted" or
  // "interrupted") and `status_reason`.
  void setStatus(const std::string& status, const std::string& reason = {});
  // (Re)writes the root's provenance attributes (version, scene, overrides, plugins, build).
  void writeProvenance(const RunInfo& info);
  void flush();
  void close();  // idempotent; the destructor calls it

  const std::filesystem::path& path() const { return path_; }
  std::size_t snapshotCount() const { return snapshotCount_; }

 private:
  void requireOpen(const char* operation) const;
  // Opens the file through MPI-IO in parallel mode (the access property list, or H5P_DEFAULT).
  void openParallel(bool parallel);
  H5Handle::Id fileAccess() const;
  H5Handle::Id transfer() const;

  std::filesystem::path path_;
  int dimension_ = 1;
  std::size_t snapshotCount_ = 0;
  std::size_t historyRows_ = 0;
  std::size_t zerosRows_ = 0;
  H5Handle file_;
  H5Handle snapshots_;
  std::array<H5Handle, 7> history_;  // time, mass, momentum, kinetic, internal, total, external
  H5Handle zeros_;
  bool rowsWriter_ = true;  // writes the history and zeros rows (rank 0 in parallel mode)
  H5Handle access_;         // parallel mode: the MPI-IO file access list
  H5Handle transfer_;       // parallel mode: collective dataset transfers
};

}  // namespace pecm::io
