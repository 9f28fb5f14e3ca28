#include "framework/io/Hdf5Writer.hpp"

#include <hdf5.h>

#include "framework/io/Hdf5Support.hpp"

#ifdef PECM_WITH_MPI
#include <mpi.h>
#ifndef H5_HAVE_PARALLEL
#error "PECM_WITH_MPI needs the parallel HDF5 library (CMake: HDF5_PREFER_PARALLEL)"
#endif
#endif

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace pecm::io {

static_assert(std::is_same_v<H5Handle::Id, hid_t>, "H5Handle::Id must match hid_t");
static_assert(std::is_same_v<int, herr_t>, "H5Handle::Closer must return herr_t");

namespace fs = std::filesystem;

using detail::check;
using detail::ErrorPrintSilencer;

namespace {

constexpr const char* kPartialName = ".partial";
constexpr const char* kHistoryNames[] = {"time",     "mass",  "momentum", "kinetic",
                                         "internal", "total", "external"};
constexpr std::size_t kMomentum = 2;  // index of the momentum dataset in kHistoryNames
constexpr hsize_t kHistoryChunkRows = 256;
constexpr hsize_t kZerosMaxChunkRows = 65536;

H5Handle dataspace(const std::vector<hsize_t>& dims, const fs::path& file,
                   const std::vector<hsize_t>& maxDims = {}) {
  if (dims.empty()) return H5Handle(check(H5Screate(H5S_SCALAR), "H5Screate", file), H5Sclose);
  const hsize_t* maxPtr = maxDims.empty() ? nullptr : maxDims.data();
  const auto rank = static_cast<int>(dims.size());
  return H5Handle(check(H5Screate_simple(rank, dims.data(), maxPtr), "H5Screate_simple", file),
                  H5Sclose);
}

H5Handle utf8StringType(const fs::path& file) {
  H5Handle type(check(H5Tcopy(H5T_C_S1), "H5Tcopy", file), H5Tclose);
  check(H5Tset_size(type.get(), H5T_VARIABLE), "H5Tset_size", file);
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), "H5Tset_cset", file);
  return type;
}

void writeAttribute(hid_t object, const char* name, hid_t fileType, hid_t memType,
                    const void* value, const fs::path& file) {
  H5Handle space = dataspace({}, file);
  H5Handle attr(check(H5Acreate2(object, name, fileType, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                      "H5Acreate2", file),
                H5Aclose);
  check(H5Awrite(attr.get(), memType, value), "H5Awrite", file);
}

void writeStringAttribute(hid_t object, const char* name, const std::string& value,
                          const fs::path& file) {
  if (check(H5Aexists(object, name), "H5Aexists", file) > 0) {
    check(H5Adelete(object, name), "H5Adelete", file);
  }
  H5Handle type = utf8StringType(file);
  const char* text = value.c_str();
  writeAttribute(object, name, type.get(), type.get(), &text, file);
}

// Rows [offset, offset + count) of a dataset of dims[0] rows: this rank's part of a collective
// write (parallel mode), or all of them.
struct Rows {
  hsize_t offset = 0;
  hsize_t count = 0;
  hid_t transfer = H5P_DEFAULT;
};

void writeDataset(hid_t group, const char* name, hid_t fileType, hid_t memType, const void* data,
                  const std::vector<hsize_t>& dims, const fs::path& file, Rows rows) {
  H5Handle space = dataspace(dims, file);
  H5Handle dset(
      check(H5Dcreate2(group, name, fileType, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
            "H5Dcreate2", file),
      H5Dclose);
  if (dims[0] == 0) return;
  std::vector<hsize_t> offset(dims.size(), 0), count = dims;
  offset[0] = rows.offset;
  count[0] = rows.count;
  if (rows.count > 0) {
    check(H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, offset.data(), nullptr, count.data(),
                              nullptr),
          "H5Sselect_hyperslab", file);
  } else {
    check(H5Sselect_none(space.get()), "H5Sselect_none", file);
  }
  H5Handle memory = dataspace(count, file);
  const double none = 0.0;  // (a rank without rows still joins a collective write)
  check(H5Dwrite(dset.get(), memType, memory.get(), space.get(), rows.transfer,
                 rows.count > 0 ? data : &none),
        "H5Dwrite", file);
}

// Shape of an extendible dataset: `rows` followed by the fixed `rowShape` ({} gives a 1-D set).
std::vector<hsize_t> withRows(hsize_t rows, const std::vector<hsize_t>& rowShape) {
  std::vector<hsize_t> dims{rows};
  dims.insert(dims.end(), rowShape.begin(), rowShape.end());
  return dims;
}

// Creates a chunked float64 dataset with zero rows and an unlimited first dimension.
H5Handle createExtendible(hid_t group, const char* name, const std::vector<hsize_t>& rowShape,
                          hsize_t chunkRows, const fs::path& file) {
  H5Handle space = dataspace(withRows(0, rowShape), file, withRows(H5S_UNLIMITED, rowShape));
  H5Handle props(check(H5Pcreate(H5P_DATASET_CREATE), "H5Pcreate", file), H5Pclose);
  const std::vector<hsize_t> chunk = withRows(chunkRows, rowShape);
  check(H5Pset_chunk(props.get(), static_cast<int>(chunk.size()), chunk.data()), "H5Pset_chunk",
        file);
  return H5Handle(check(H5Dcreate2(group, name, H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                                   props.get(), H5P_DEFAULT),
                        "H5Dcreate2", file),
                  H5Dclose);
}

// Grows an extendible dataset to `newRows` and writes rows [oldRows, newRows) from `values`
// (in parallel mode every rank grows it, the writer alone writes the rows).
void appendRows(hid_t dset, hsize_t oldRows, hsize_t newRows, const std::vector<hsize_t>& rowShape,
                const double* values, const fs::path& file, hid_t transfer = H5P_DEFAULT,
                bool writer = true) {
  check(H5Dset_extent(dset, withRows(newRows, rowShape).data()), "H5Dset_extent", file);
  H5Handle fileSpace(check(H5Dget_space(dset), "H5Dget_space", file), H5Sclose);
  std::vector<hsize_t> offset(rowShape.size() + 1, 0);
  offset[0] = oldRows;
  const std::vector<hsize_t> count = withRows(writer ? newRows - oldRows : 0, rowShape);
  if (writer) {
    check(H5Sselect_hyperslab(fileSpace.get(), H5S_SELECT_SET, offset.data(), nullptr, count.data(),
                              nullptr),
          "H5Sselect_hyperslab", file);
  } else {
    check(H5Sselect_none(fileSpace.get()), "H5Sselect_none", file);
  }
  H5Handle memSpace = dataspace(count, file);
  check(H5Dwrite(dset, H5T_NATIVE_DOUBLE, memSpace.get(), fileSpace.get(), transfer, values),
        "H5Dwrite", file);
}

std::vector<hsize_t> historyRowShape(std::size_t k, int dimension) {
  if (k == kMomentum) return {static_cast<hsize_t>(dimension)};
  return {};
}

bool linkExists(hid_t group, const char* name, const fs::path& file) {
  return check(H5Lexists(group, name, H5P_DEFAULT), "H5Lexists", file) > 0;
}

void validateMatterName(const std::string& name, const fs::path& file) {
  if (name.empty() || name == "." || name.find('/') != std::string::npos) {
    throw std::runtime_error("invalid matter name '" + name + "' for '" + file.string() +
                             "': must be non-empty and must not contain '/'");
  }
}

void validateSnapshot(const SnapshotView& s, const fs::path& file) {
  if (s.n == 0) return;
  if (!s.checkpoint) {
    if (!s.x || !s.id) {
      throw std::runtime_error("writeSnapshot for '" + file.string() +
                               "': x or id is null while n > 0");
    }
    return;
  }
  const void* fields[] = {s.x, s.v, s.rho, s.e, s.p, s.c, s.h, s.m, s.matter, s.id};
  if (std::any_of(std::begin(fields), std::end(fields), [](const void* f) { return !f; })) {
    throw std::runtime_error("writeSnapshot for '" + file.string() +
                             "': a field pointer is null while n > 0");
  }
}

std::string snapshotName(std::size_t index) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%06zu", index);
  return buffer;
}

}  // namespace

H5Handle::H5Handle(H5Handle&& other) noexcept : id_(other.id_), closer_(other.closer_) {
  other.id_ = -1;
}

H5Handle& H5Handle::operator=(H5Handle&& other) noexcept {
  if (this != &other) {
    reset();
    id_ = std::exchange(other.id_, -1);
    closer_ = other.closer_;
  }
  return *this;
}

H5Handle::Id H5Handle::release() noexcept {
  return std::exchange(id_, -1);
}

void H5Handle::reset() noexcept {
  if (id_ >= 0 && closer_ != nullptr) closer_(id_);
  id_ = -1;
}

void Hdf5Writer::openParallel(bool parallel) {
  if (!parallel) return;
#ifdef PECM_WITH_MPI
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  rowsWriter_ = rank == 0;
  access_ = H5Handle(check(H5Pcreate(H5P_FILE_ACCESS), "H5Pcreate", path_), H5Pclose);
  check(H5Pset_fapl_mpio(access_.get(), MPI_COMM_WORLD, MPI_INFO_NULL), "H5Pset_fapl_mpio", path_);
  transfer_ = H5Handle(check(H5Pcreate(H5P_DATASET_XFER), "H5Pcreate", path_), H5Pclose);
  check(H5Pset_dxpl_mpio(transfer_.get(), H5FD_MPIO_COLLECTIVE), "H5Pset_dxpl_mpio", path_);
#else
  throw std::runtime_error("Hdf5Writer for '" + path_.string() +
                           "': parallel mode needs a build with MPI");
#endif
}

H5Handle::Id Hdf5Writer::fileAccess() const {
  return access_ ? access_.get() : H5P_DEFAULT;
}

H5Handle::Id Hdf5Writer::transfer() const {
  return transfer_ ? transfer_.get() : H5P_DEFAULT;
}

Hdf5Writer::Hdf5Writer(const fs::path& file, const RunInfo& info, bool parallel)
    : path_(file), dimension_(info.dimension) {
  if (dimension_ < 1 || dimension_ > 3) {
    throw std::runtime_error("Hdf5Writer for '" + path_.string() + "': dimension " +
                             std::to_string(dimension_) + " is not 1, 2 or 3");
  }
  for (const MatterInfo& matter : info.matters) validateMatterName(matter.name, path_);

  ErrorPrintSilencer silencer;
  openParallel(parallel);
  file_ = H5Handle(
      check(H5Fcreate(path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fileAccess()), "H5Fcreate", path_),
      H5Fclose);
  const hid_t root = file_.get();
  const std::int32_t dimension = dimension_;
  writeAttribute(root, "dimension", H5T_STD_I32LE, H5T_NATIVE_INT32, &dimension, path_);
  writeStringAttribute(root, "units", "SI", path_);
  writeProvenance(info);
  writeStringAttribute(root, "status", "running", path_);
  writeStringAttribute(root, "status_reason", "", path_);

  auto createGroup = [this](hid_t parent, const char* name) {
    return H5Handle(
        check(H5Gcreate2(parent, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "H5Gcreate2", path_),
        H5Gclose);
  };
  H5Handle matters = createGroup(root, "matters");
  for (const MatterInfo& matter : info.matters) {
    H5Handle group = createGroup(matters.get(), matter.name.c_str());
    const std::int32_t id = matter.id;
    writeAttribute(group.get(), "id", H5T_STD_I32LE, H5T_NATIVE_INT32, &id, path_);
    writeStringAttribute(group.get(), "class", matter.className, path_);
    writeStringAttribute(group.get(), "eos", matter.eosText, path_);
  }
  snapshots_ = createGroup(root, "snapshots");

  H5Handle history = createGroup(root, "history");
  static_assert(std::size(kHistoryNames) == std::tuple_size_v<decltype(history_)>);
  for (std::size_t k = 0; k < history_.size(); ++k) {
    history_[k] = createExtendible(history.get(), kHistoryNames[k], historyRowShape(k, dimension_),
                                   kHistoryChunkRows, path_);
  }
  check(H5Fflush(root, H5F_SCOPE_LOCAL), "H5Fflush", path_);
}

Hdf5Writer::Hdf5Writer(const fs::path& file, Resume resume, bool parallel) : path_(file) {
  ErrorPrintSilencer silencer;
  openParallel(parallel);
  file_ = H5Handle(check(H5Fopen(path_.c_str(), H5F_ACC_RDWR, fileAccess()), "H5Fopen", path_),
                   H5Fclose);
  const hid_t root = file_.get();
  H5Handle attr(check(H5Aopen(root, "dimension", H5P_DEFAULT), "H5Aopen", path_), H5Aclose);
  std::int32_t dimension = 1;
  check(H5Aread(attr.get(), H5T_NATIVE_INT32, &dimension), "H5Aread", path_);
  dimension_ = dimension;
  snapshots_ =
      H5Handle(check(H5Gopen2(root, "snapshots", H5P_DEFAULT), "H5Gopen2", path_), H5Gclose);
  const hid_t snapshots = snapshots_.get();
  if (linkExists(snapshots, kPartialName, path_)) {
    check(H5Ldelete(snapshots, kPartialName, H5P_DEFAULT), "H5Ldelete", path_);
  }
  for (std::size_t k = resume.keep;; ++k) {
    const std::string name = snapshotName(k);
    if (!linkExists(snapshots, name.c_str(), path_)) break;
    check(H5Ldelete(snapshots, name.c_str(), H5P_DEFAULT), "H5Ldelete", path_);
  }
  snapshotCount_ = resume.keep;
  if (linkExists(root, "errors", path_))
    check(H5Ldelete(root, "errors", H5P_DEFAULT), "H5Ldelete", path_);
  for (std::size_t k = 0; k < history_.size(); ++k) {
    const std::string name = std::string("history/") + kHistoryNames[k];
    history_[k] =
        H5Handle(check(H5Dopen2(root, name.c_str(), H5P_DEFAULT), "H5Dopen2", path_), H5Dclose);
    check(H5Dset_extent(history_[k].get(),
                        withRows(resume.keep, historyRowShape(k, dimension_)).data()),
          "H5Dset_extent", path_);
  }
  historyRows_ = resume.keep;
  if (linkExists(root, "xdmf", path_)) {
    zeros_ =
        H5Handle(check(H5Dopen2(root, "xdmf/zeros", H5P_DEFAULT), "H5Dopen2", path_), H5Dclose);
    H5Handle space(check(H5Dget_space(zeros_.get()), "H5Dget_space", path_), H5Sclose);
    hsize_t dims[2] = {0, 0};
    check(H5Sget_simple_extent_dims(space.get(), dims, nullptr), "H5Sget_simple_extent_dims",
          path_);
    zerosRows_ = dims[0];
  }
  writeStringAttribute(root, "status", "running", path_);
  writeStringAttribute(root, "status_reason", "", path_);
  check(H5Fflush(root, H5F_SCOPE_LOCAL), "H5Fflush", path_);
}

Hdf5Writer::~Hdf5Writer() {
  try {
    close();
  } catch (const std::exception& e) {
    std::cerr << "pecm: error while closing output: " << e.what() << '\n';
  }
}

void Hdf5Writer::requireOpen(const char* operation) const {
  if (!file_) {
    throw std::runtime_error(std::string(operation) + " on closed output file '" + path_.string() +
                             "'");
  }
}

void Hdf5Writer::writeSnapshot(const SnapshotView& s) {
  requireOpen("writeSnapshot");
  validateSnapshot(s, path_);
  ErrorPrintSilencer silencer;
  const hid_t snapshots = snapshots_.get();
  if (linkExists(snapshots, kPartialName, path_)) {  // left over from a failed earlier attempt
    check(H5Ldelete(snapshots, kPartialName, H5P_DEFAULT), "H5Ldelete", path_);
  }
  {
    H5Handle group(check(H5Gcreate2(snapshots, kPartialName, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                         "H5Gcreate2", path_),
                   H5Gclose);
    const hid_t g = group.get();
    const std::int64_t step = s.step;
    writeAttribute(g, "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &s.time, path_);
    writeAttribute(g, "step", H5T_STD_I64LE, H5T_NATIVE_INT64, &step, path_);
    writeStringAttribute(g, "status", s.status, path_);
    if (!s.reason.empty()) writeStringAttribute(g, "reason", s.reason, path_);

    const hsize_t n = s.total > 0 ? s.total : s.n;
    const Rows rows{s.offset, s.n, transfer()};
    const std::vector<hsize_t> vectorDims{n, static_cast<hsize_t>(dimension_)};
    const std::vector<hsize_t> scalarDims{n};
    const std::int32_t checkpoint = s.checkpoint ? 1 : 0;
    writeAttribute(g, "checkpoint", H5T_STD_I32LE, H5T_NATIVE_INT32, &checkpoint, path_);
    // A snapshot that is no checkpoint leaves out the fields it was given no pointer for.
    auto writeDoubles = [&](const char* name, const double* data, const std::vector<hsize_t>& d) {
      if (data || s.checkpoint)
        writeDataset(g, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, data, d, path_, rows);
    };
    writeDoubles("x", s.x, vectorDims);
    writeDoubles("v", s.v, vectorDims);
    writeDoubles("rho", s.rho, scalarDims);
    writeDoubles("e", s.e, scalarDims);
    writeDoubles("p", s.p, scalarDims);
    writeDoubles("c", s.c, scalarDims);
    writeDoubles("h", s.h, scalarDims);
    writeDoubles("m", s.m, scalarDims);
    if (s.matter || s.checkpoint) {
      writeDataset(g, "matter", H5T_STD_I32LE, H5T_NATIVE_INT32, s.matter, scalarDims, path_, rows);
    }
    writeDataset(g, "id", H5T_STD_I64LE, H5T_NATIVE_INT64, s.id, scalarDims, path_, rows);
    // A checkpoint has `region` (the XDMF lists it): all in the domain if the view has none.
    const std::vector<std::int32_t> domain(s.region ? 0 : s.n, 0);
    if (s.region || s.checkpoint) {
      writeDataset(g, "region", H5T_STD_I32LE, H5T_NATIVE_INT32,
                   s.region ? s.region : domain.data(), scalarDims, path_, rows);
    }
  }
  check(H5Fflush(file_.get(), H5F_SCOPE_LOCAL), "H5Fflush", path_);
  const std::string name = snapshotName(snapshotCount_);
  check(H5Lmove(snapshots, kPartialName, snapshots, name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
        "H5Lmove", path_);
  check(H5Fflush(file_.get(), H5F_SCOPE_LOCAL), "H5Fflush", path_);
  ++snapshotCount_;
}

void Hdf5Writer::appendHistory(const HistoryRow& row) {
  requireOpen("appendHistory");
  ErrorPrintSilencer silencer;
  const double* values[] = {&row.time,     &row.mass,  row.momentum.data(), &row.kinetic,
                            &row.internal, &row.total, &row.external};
  static_assert(std::size(values) == std::tuple_size_v<decltype(history_)>);
  const hsize_t rows = historyRows_;
  for (std::size_t k = 0; k < history_.size(); ++k) {
    appendRows(history_[k].get(), rows, rows + 1, historyRowShape(k, dimension_), values[k], path_,
               transfer(), rowsWriter_);
  }
  check(H5Fflush(file_.get(), H5F_SCOPE_LOCAL), "H5Fflush", path_);
  ++historyRows_;
}

void Hdf5Writer::writeErrors(const ErrorRecord& errors) {
  requireOpen("writeErrors");
  ErrorPrintSilencer silencer;
  H5Handle group(check(H5Gcreate2(file_.get(), "errors", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                       "H5Gcreate2", path_),
                 H5Gclose);
  const hid_t g = group.get();
  writeStringAttribute(g, "exact_solution", errors.exactSolution, path_);
  for (const auto& [name, value] : errors.attributes) {
    writeAttribute(g, name.c_str(), H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value, path_);
  }
  if (!errors.gaps.empty()) {
    const std::vector<hsize_t> dims{errors.gaps.size()};
    const Rows rows{0, rowsWriter_ ? dims[0] : 0, transfer()};
    writeDataset(g, "gap_time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, errors.gapTimes.data(), dims,
                 path_, rows);
    writeDataset(g, "gap", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, errors.gaps.data(), dims, path_,
                 rows);
  }
  check(H5Fflush(file_.get(), H5F_SCOPE_LOCAL), "H5Fflush", path_);
}

void Hdf5Writer::writeZeros(std::size_t n) {
  requireOpen("writeZeros");
  ErrorPrintSilencer silencer;
  if (!zeros_) {
    H5Handle group(check(H5Gcreate2(file_.get(), "xdmf", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                         "H5Gcreate2", path_),
                   H5Gclose);
    const hsize_t chunkRows = std::clamp<hsize_t>(n, 1, kZerosMaxChunkRows);
    zeros_ = createExtendible(group.get(), "zeros", {1}, chunkRows, path_);
  } else if (n <= zerosRows_) {
    return;
  }
  if (n > zerosRows_) {
    const std::vector<double> zeros(n - zerosRows_, 0.0);
    appendRows(zeros_.get(), zerosRows_, n, {1}, zeros.data(), path_, transfer(), rowsWriter_);
  }
  check(H5Fflush(file_.get(), H5F_SCOPE_LOCAL), "H5Fflush", path_);
  zerosRows_ = std::max(zerosRows_, n);
}

void Hdf5Writer::setStatus(const std::string& status, const std::string& reason) {
  requireOpen("setStatus");
  ErrorPrintSilencer silencer;
  writeStringAttribute(file_.get(), "status", status, path_);
  writeStringAttribute(file_.get(), "status_reason", reason, path_);
  check(H5Fflush(file_.get(), H5F_SCOPE_LOCAL), "H5Fflush", path_);
}

void Hdf5Writer::writeProvenance(const RunInfo& info) {
  requireOpen("writeProvenance");
  ErrorPrintSilencer silencer;
  const hid_t root = file_.get();
  writeStringAttribute(root, "pecm_version", info.version, path_);
  writeStringAttribute(root, "method", info.method, path_);
  writeStringAttribute(root, "scene", info.sceneText, path_);
  writeStringAttribute(root, "scene_file", info.sceneFile, path_);
  writeStringAttribute(root, "scene_sha256", info.sceneSha256, path_);
  writeStringAttribute(root, "scene_effective", info.sceneEffective, path_);
  writeStringAttribute(root, "overrides", info.overrides, path_);
  writeStringAttribute(root, "plugins", info.plugins, path_);
  writeStringAttribute(root, "build_flags", info.buildFlags, path_);
}

void Hdf5Writer::flush() {
  requireOpen("flush");
  ErrorPrintSilencer silencer;
  check(H5Fflush(file_.get(), H5F_SCOPE_LOCAL), "H5Fflush", path_);
}

void Hdf5Writer::close() {
  if (!file_) return;
  ErrorPrintSilencer silencer;
  zeros_.reset();
  for (H5Handle& dset : history_) dset.reset();
  snapshots_.reset();
  const hid_t file = file_.release();
  check(H5Fclose(file), "H5Fclose", path_);
}

}  // namespace pecm::io
