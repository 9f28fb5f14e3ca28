#include "framework/io/Hdf5Reader.hpp"

#include <hdf5.h>

#include <algorithm>

#include "framework/io/Hdf5Support.hpp"

namespace pecm::io {

using detail::check;
using detail::ErrorPrintSilencer;
namespace fs = std::filesystem;

namespace {

std::string readString(hid_t object, const char* name, const fs::path& file) {
  if (check(H5Aexists(object, name), "H5Aexists", file) <= 0) return {};
  H5Handle attr(check(H5Aopen(object, name, H5P_DEFAULT), "H5Aopen", file), H5Aclose);
  H5Handle type(check(H5Aget_type(attr.get()), "H5Aget_type", file), H5Tclose);
  char* text = nullptr;
  check(H5Aread(attr.get(), type.get(), &text), "H5Aread", file);
  std::string out = text ? text : "";
  H5free_memory(text);
  return out;
}

template <class T>
T readScalar(hid_t object, const char* name, hid_t memType, const fs::path& file) {
  H5Handle attr(check(H5Aopen(object, name, H5P_DEFAULT), "H5Aopen", file), H5Aclose);
  T value{};
  check(H5Aread(attr.get(), memType, &value), "H5Aread", file);
  return value;
}

template <class T>
std::vector<T> readAll(hid_t group, const char* name, hid_t memType, const fs::path& file) {
  H5Handle dset(check(H5Dopen2(group, name, H5P_DEFAULT), "H5Dopen2", file), H5Dclose);
  H5Handle space(check(H5Dget_space(dset.get()), "H5Dget_space", file), H5Sclose);
  const hssize_t n = check(H5Sget_simple_extent_npoints(space.get()), "H5Sget_npoints", file);
  std::vector<T> out(static_cast<std::size_t>(n));
  if (n > 0) {
    check(H5Dread(dset.get(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), "H5Dread", file);
  }
  return out;
}

herr_t collectName(hid_t, const char* name, const H5L_info_t*, void* out) {
  static_cast<std::vector<std::string>*>(out)->push_back(name);
  return 0;
}

}  // namespace

SnapshotView SnapshotData::view() const {
  SnapshotView s;
  s.time = time;
  s.step = step;
  s.n = rho.size();
  s.x = x.data();
  s.v = v.data();
  s.rho = rho.data();
  s.e = e.data();
  s.p = p.data();
  s.c = c.data();
  s.h = h.data();
  s.m = m.data();
  s.matter = matter.data();
  s.id = id.data();
  s.region = region.empty() ? nullptr : region.data();
  s.status = status;
  s.reason = reason;
  return s;
}

Hdf5Reader::Hdf5Reader(const fs::path& file) : path_(file) {
  ErrorPrintSilencer silencer;
  if (H5Fis_hdf5(file.c_str()) <= 0) {
    throw std::runtime_error("'" + file.string() + "' is not a readable HDF5 file");
  }
  file_ = H5Handle(check(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "H5Fopen", file),
                   H5Fclose);
  const hid_t root = file_.get();
  if (check(H5Lexists(root, "snapshots", H5P_DEFAULT), "H5Lexists", file) <= 0 ||
      check(H5Aexists(root, "pecm_version"), "H5Aexists", file) <= 0) {
    throw std::runtime_error("'" + file.string() +
                             "' is not a pecm output file (no pecm_version or /snapshots)");
  }
  dimension_ = readScalar<std::int32_t>(root, "dimension", H5T_NATIVE_INT32, file);
  H5Handle group(check(H5Gopen2(root, "snapshots", H5P_DEFAULT), "H5Gopen2", file), H5Gclose);
  std::vector<std::string> names;
  check(H5Literate(group.get(), H5_INDEX_NAME, H5_ITER_INC, nullptr, collectName, &names),
        "H5Literate", file);
  std::sort(names.begin(), names.end());
  for (const std::string& name : names) {
    if (name.empty() || name[0] == '.') continue;  // a snapshot being written (.partial)
    H5Handle g(check(H5Gopen2(group.get(), name.c_str(), H5P_DEFAULT), "H5Gopen2", file), H5Gclose);
    SnapshotInfo info;
    info.name = name;
    info.time = readScalar<double>(g.get(), "time", H5T_NATIVE_DOUBLE, file);
    info.step =
        static_cast<long>(readScalar<std::int64_t>(g.get(), "step", H5T_NATIVE_INT64, file));
    info.status = readString(g.get(), "status", file);
    if (info.status.empty()) info.status = "complete";  // files written before the attribute
    info.checkpoint = H5Aexists(g.get(), "checkpoint") <= 0 ||
                      readScalar<std::int32_t>(g.get(), "checkpoint", H5T_NATIVE_INT32, file) != 0;
    snapshots_.push_back(info);
  }
}

std::string Hdf5Reader::attribute(const char* name) const {
  ErrorPrintSilencer silencer;
  return readString(file_.get(), name, path_);
}

SnapshotData Hdf5Reader::read(std::size_t index) const {
  ErrorPrintSilencer silencer;
  const SnapshotInfo& info = snapshots_.at(index);
  H5Handle g(check(H5Gopen2(file_.get(), ("snapshots/" + info.name).c_str(), H5P_DEFAULT),
                   "H5Gopen2", path_),
             H5Gclose);
  SnapshotData s;
  s.time = info.time;
  s.step = info.step;
  s.status = info.status;
  s.reason = readString(g.get(), "reason", path_);
  // A snapshot that is no checkpoint holds x, id and its [output] fields: the others are empty.
  auto present = [&](const char* name) {
    return info.checkpoint || H5Lexists(g.get(), name, H5P_DEFAULT) > 0;
  };
  auto doubles = [&](const char* name) {
    return present(name) ? readAll<double>(g.get(), name, H5T_NATIVE_DOUBLE, path_)
                         : std::vector<double>{};
  };
  s.x = doubles("x");
  s.v = doubles("v");
  s.rho = doubles("rho");
  s.e = doubles("e");
  s.p = doubles("p");
  s.c = doubles("c");
  s.h = doubles("h");
  s.m = doubles("m");
  if (present("matter")) {
    s.matter = readAll<std::int32_t>(g.get(), "matter", H5T_NATIVE_INT32, path_);
  }
  s.id = readAll<std::int64_t>(g.get(), "id", H5T_NATIVE_INT64, path_);
  if (H5Lexists(g.get(), "region", H5P_DEFAULT) > 0) {
    s.region = readAll<std::int32_t>(g.get(), "region", H5T_NATIVE_INT32, path_);
  }
  return s;
}

std::vector<HistoryRow> Hdf5Reader::history() const {
  ErrorPrintSilencer silencer;
  H5Handle g(check(H5Gopen2(file_.get(), "history", H5P_DEFAULT), "H5Gopen2", path_), H5Gclose);
  auto column = [&](const char* name) {
    return readAll<double>(g.get(), name, H5T_NATIVE_DOUBLE, path_);
  };
  const auto time = column("time"), mass = column("mass"), momentum = column("momentum"),
             kinetic = column("kinetic"), internal = column("internal"), total = column("total");
  // Files written before the external-energy account have no such column: no sources.
  const auto external = H5Lexists(g.get(), "external", H5P_DEFAULT) > 0
                            ? column("external")
                            : std::vector<double>(time.size(), 0.0);
  std::vector<HistoryRow> rows(time.size());
  const std::size_t d = static_cast<std::size_t>(dimension_);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    rows[k].time = time[k];
    rows[k].mass = mass[k];
    for (std::size_t a = 0; a < d; ++a) rows[k].momentum[a] = momentum[d * k + a];
    rows[k].kinetic = kinetic[k];
    rows[k].internal = internal[k];
    rows[k].total = total[k];
    rows[k].external = external[k];
  }
  return rows;
}

}  // namespace pecm::io
