#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "framework/io/Hdf5Writer.hpp"
#include "framework/io/XdmfWriter.hpp"

namespace {

namespace fs = std::filesystem;
using pecm::io::H5Handle;
using pecm::io::Hdf5Writer;
using pecm::io::HistoryRow;
using pecm::io::RunInfo;
using pecm::io::SnapshotView;
using pecm::io::XdmfWriter;

constexpr std::size_t kParticles = 5;
constexpr int kSnapshots = 3;
// Float64 snapshot datasets; the first two are N x D, the others N.
const char* const kDoubleFields[] = {"x", "v", "rho", "e", "p", "c", "h", "m"};
const char* const kHistoryScalars[] = {"time", "mass", "kinetic", "internal", "total"};

// Unique scratch directory removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    std::random_device random;
    path_ = fs::temp_directory_path() /
            ("pecm_h5_" + std::to_string(::getpid()) + "_" + std::to_string(random()));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// Synthetic snapshot whose values differ per snapshot k, field f, particle i and component d.
struct SnapshotData {
  double time = 0;
  long step = 0;
  std::array<std::vector<double>, std::size(kDoubleFields)> f;
  std::vector<std::int32_t> matter;
  std::vector<std::int64_t> id;

  SnapshotView view() const {
    return {time,        step,          matter.size(), f[0].data(), f[1].data(),
            f[2].data(), f[3].data(),   f[4].data(),   f[5].data(), f[6].data(),
            f[7].data(), matter.data(), id.data(),     "complete",  {}};
  }
};

SnapshotData makeSnapshot(int k, std::size_t n, int dim) {
  SnapshotData s;
  s.time = 0.5 * k + 0.03125;
  s.step = 5'000'000'000L * k + 7;  // exceeds int32 on purpose
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t field = 0; field < s.f.size(); ++field) {
      for (int d = 0; d < (field < 2 ? dim : 1); ++d) {
        const double value = 1000.0 * k + 100.0 * static_cast<double>(field) +
                             10.0 * static_cast<double>(i) + d + 0.125;
        s.f[field].push_back(field == 1 ? -value : value);
      }
    }
    s.matter.push_back(i % 2 == 0 ? 3 : 7);
    s.id.push_back(1'000'000'000'000LL + static_cast<std::int64_t>((i + k) % n));
  }
  return s;
}

HistoryRow makeRow(int k) {
  return HistoryRow{0.5 * k,  2.5 + k,  {0.25 + k, -0.75 - k, 99.0 + k},
                    10.0 + k, 20.0 + k, 30.0 + 2 * k};
}

RunInfo makeInfo(int dim) {
  RunInfo info;
  info.version = "0.3.1-dev";
  info.method = "sph";
  info.dimension = dim;
  info.sceneText = "[scene]\nname = \"shock tube \xc3\xa9\"\n";
  info.matters = {{"air", 3, "IdealGas", "gamma = 1.4"}, {"steel", 7, "Tillotson", "rho0 = 7850"}};
  return info;
}

// Writes the HDF5 and XDMF files of a run the way the driver does.
void writeRun(const fs::path& h5, const fs::path& xdmf, int dim, std::size_t n) {
  Hdf5Writer writer(h5, makeInfo(dim));
  XdmfWriter index(xdmf, h5.filename().string(), dim);
  for (int k = 0; k < kSnapshots; ++k) {
    const SnapshotData s = makeSnapshot(k, n, dim);
    writer.writeSnapshot(s.view());
    if (dim == 1) writer.writeZeros(n);
    index.addSnapshot("00000" + std::to_string(k), s.time, n);
    writer.appendHistory(makeRow(k));
  }
  EXPECT_EQ(writer.snapshotCount(), static_cast<std::size_t>(kSnapshots));
  EXPECT_EQ(writer.path(), h5);
  writer.close();
  writer.close();  // idempotent
}

H5Handle openFile(const fs::path& file) {
  return H5Handle(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
}

template <class T>
struct Dataset {
  std::vector<hsize_t> dims;
  std::vector<T> values;
};

// Reads a whole dataset, checking that it is stored with the expected file type.
template <class T>
Dataset<T> readDataset(hid_t loc, const std::string& path, hid_t fileType, hid_t memType) {
  Dataset<T> out;
  H5Handle dset(H5Dopen2(loc, path.c_str(), H5P_DEFAULT), H5Dclose);
  if (!dset) {
    ADD_FAILURE() << "missing dataset " << path;
    return out;
  }
  H5Handle type(H5Dget_type(dset.get()), H5Tclose);
  EXPECT_GT(H5Tequal(type.get(), fileType), 0) << path;
  H5Handle space(H5Dget_space(dset.get()), H5Sclose);
  out.dims.resize(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space.get())));
  H5Sget_simple_extent_dims(space.get(), out.dims.data(), nullptr);
  out.values.resize(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.get())));
  if (!out.values.empty()) {
    EXPECT_GE(H5Dread(dset.get(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.values.data()), 0);
  }
  return out;
}

Dataset<double> readDoubles(hid_t loc, const std::string& path) {
  return readDataset<double>(loc, path, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE);
}

// Opens a scalar attribute and checks its file type with `typeOk`.
template <class TypeCheck>
H5Handle openAttribute(hid_t object, const char* name, TypeCheck typeOk) {
  H5Handle attr(H5Aopen(object, name, H5P_DEFAULT), H5Aclose);
  if (!attr) {
    ADD_FAILURE() << "missing attribute " << name;
    return attr;
  }
  H5Handle type(H5Aget_type(attr.get()), H5Tclose);
  EXPECT_TRUE(typeOk(type.get())) << name;
  H5Handle space(H5Aget_space(attr.get()), H5Sclose);
  EXPECT_EQ(H5Sget_simple_extent_type(space.get()), H5S_SCALAR) << name;
  return attr;
}

std::string readStringAttribute(hid_t object, const char* name) {
  H5Handle attr = openAttribute(object, name, [](hid_t type) {
    return H5Tget_class(type) == H5T_STRING && H5Tget_cset(type) == H5T_CSET_UTF8;
  });
  H5Handle memType(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(memType.get(), H5T_VARIABLE);
  H5Tset_cset(memType.get(), H5T_CSET_UTF8);
  char* text = nullptr;
  EXPECT_TRUE(!attr || H5Aread(attr.get(), memType.get(), &text) >= 0) << name;
  std::string out = text ? text : "";
  H5free_memory(text);
  return out;
}

template <class T>
T readScalarAttribute(hid_t object, const char* name, hid_t fileType, hid_t memType) {
  T value{};
  H5Handle attr =
      openAttribute(object, name, [&](hid_t type) { return H5Tequal(type, fileType) > 0; });
  EXPECT_TRUE(!attr || H5Aread(attr.get(), memType, &value) >= 0) << name;
  return value;
}

std::vector<std::string> linkNames(hid_t loc, const char* group) {
  std::vector<std::string> names;
  H5Literate_by_name(
      loc, group, H5_INDEX_NAME, H5_ITER_INC, nullptr,
      [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
        static_cast<std::vector<std::string>*>(out)->push_back(name);
        return 0;
      },
      &names, H5P_DEFAULT);
  return names;
}

std::string readText(const fs::path& file) {
  std::ifstream stream(file);
  std::stringstream buffer;
  buffer << stream.rdbuf();
  return buffer.str();
}

std::size_t countOccurrences(const std::string& text, const std::string& needle) {
  std::size_t count = 0;
  for (auto pos = text.find(needle); pos != std::string::npos; pos = text.find(needle, pos + 1)) {
    ++count;
  }
  return count;
}

void expectSnapshot(hid_t file, int k, std::size_t n, int dim) {
  const std::string base = "/snapshots/00000" + std::to_string(k);
  SCOPED_TRACE(base);
  const SnapshotData want = makeSnapshot(k, n, dim);
  H5Handle group(H5Gopen2(file, base.c_str(), H5P_DEFAULT), H5Gclose);
  ASSERT_TRUE(group);
  EXPECT_EQ(readScalarAttribute<double>(group.get(), "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE),
            want.time);
  EXPECT_EQ(readScalarAttribute<std::int64_t>(group.get(), "step", H5T_STD_I64LE, H5T_NATIVE_INT64),
            want.step);
  const std::vector<hsize_t> vectorDims{n, static_cast<hsize_t>(dim)};
  const std::vector<hsize_t> scalarDims{n};
  for (std::size_t field = 0; field < std::size(kDoubleFields); ++field) {
    const auto data = readDoubles(group.get(), kDoubleFields[field]);
    EXPECT_EQ(data.dims, field < 2 ? vectorDims : scalarDims) << kDoubleFields[field];
    EXPECT_EQ(data.values, want.f[field]) << kDoubleFields[field];
  }
  const auto matter =
      readDataset<std::int32_t>(group.get(), "matter", H5T_STD_I32LE, H5T_NATIVE_INT32);
  EXPECT_EQ(matter.dims, scalarDims);
  EXPECT_EQ(matter.values, want.matter);
  const auto id = readDataset<std::int64_t>(group.get(), "id", H5T_STD_I64LE, H5T_NATIVE_INT64);
  EXPECT_EQ(id.dims, scalarDims);
  EXPECT_EQ(id.values, want.id);
}

void expectRootAndMatters(hid_t file, int dim) {
  const RunInfo info = makeInfo(dim);
  EXPECT_EQ(readStringAttribute(file, "pecm_version"), info.version);
  EXPECT_EQ(readStringAttribute(file, "method"), info.method);
  EXPECT_EQ(readStringAttribute(file, "units"), "SI");
  EXPECT_EQ(readStringAttribute(file, "scene"), info.sceneText);
  EXPECT_EQ(readScalarAttribute<std::int32_t>(file, "dimension", H5T_STD_I32LE, H5T_NATIVE_INT32),
            dim);
  EXPECT_EQ(linkNames(file, "/matters"), (std::vector<std::string>{"air", "steel"}));
  for (const auto& matter : info.matters) {
    H5Handle group(H5Gopen2(file, ("/matters/" + matter.name).c_str(), H5P_DEFAULT), H5Gclose);
    ASSERT_TRUE(group) << matter.name;
    EXPECT_EQ(readScalarAttribute<std::int32_t>(group.get(), "id", H5T_STD_I32LE, H5T_NATIVE_INT32),
              matter.id);
    EXPECT_EQ(readStringAttribute(group.get(), "class"), matter.className);
    EXPECT_EQ(readStringAttribute(group.get(), "eos"), matter.eosText);
  }
}

void expectHistory(hid_t file, int rows, int dim) {
  std::array<std::vector<double>, std::size(kHistoryScalars)> want;
  std::vector<double> momentum;
  for (int k = 0; k < rows; ++k) {
    const HistoryRow row = makeRow(k);
    const double values[] = {row.time, row.mass, row.kinetic, row.internal, row.total};
    for (std::size_t c = 0; c < want.size(); ++c) want[c].push_back(values[c]);
    momentum.insert(momentum.end(), row.momentum.begin(), row.momentum.begin() + dim);
  }
  for (std::size_t c = 0; c < want.size(); ++c) {
    const auto data = readDoubles(file, std::string("/history/") + kHistoryScalars[c]);
    EXPECT_EQ(data.dims, std::vector<hsize_t>{static_cast<hsize_t>(rows)}) << kHistoryScalars[c];
    EXPECT_EQ(data.values, want[c]) << kHistoryScalars[c];
  }
  const auto p = readDoubles(file, "/history/momentum");
  EXPECT_EQ(p.dims, (std::vector<hsize_t>{static_cast<hsize_t>(rows), static_cast<hsize_t>(dim)}));
  EXPECT_EQ(p.values, momentum);

  H5Handle dset(H5Dopen2(file, "/history/time", H5P_DEFAULT), H5Dclose);
  H5Handle plist(H5Dget_create_plist(dset.get()), H5Pclose);
  EXPECT_EQ(H5Pget_layout(plist.get()), H5D_CHUNKED);
  H5Handle space(H5Dget_space(dset.get()), H5Sclose);
  hsize_t maxDims[1] = {0};
  H5Sget_simple_extent_dims(space.get(), nullptr, maxDims);
  EXPECT_EQ(maxDims[0], H5S_UNLIMITED);
}

TEST(Hdf5Output, WritesContractLayoutIn2D) {
  TempDir dir;
  const fs::path h5 = dir.path() / "run.h5";
  const fs::path xdmf = dir.path() / "run.xdmf";
  writeRun(h5, xdmf, 2, kParticles);

  H5Handle file = openFile(h5);
  ASSERT_TRUE(file);
  expectRootAndMatters(file.get(), 2);
  EXPECT_EQ(linkNames(file.get(), "/snapshots"),
            (std::vector<std::string>{"000000", "000001", "000002"}));
  EXPECT_EQ(H5Lexists(file.get(), "/snapshots/.partial", H5P_DEFAULT), 0);
  EXPECT_EQ(H5Lexists(file.get(), "/xdmf", H5P_DEFAULT), 0);
  for (int k = 0; k < kSnapshots; ++k) expectSnapshot(file.get(), k, kParticles, 2);
  expectHistory(file.get(), kSnapshots, 2);

  ASSERT_TRUE(fs::exists(xdmf));
  EXPECT_FALSE(fs::exists(dir.path() / "run.xdmf.tmp"));
  const std::string text = readText(xdmf);
  EXPECT_EQ(countOccurrences(text, "<Grid "), 4u);  // temporal collection + one per snapshot
  EXPECT_EQ(countOccurrences(text, "GridType=\"Uniform\""), 3u);
  EXPECT_EQ(countOccurrences(text, "CollectionType=\"Temporal\""), 1u);
  EXPECT_NE(text.find("run.h5:/snapshots/000002/x"), std::string::npos);
  EXPECT_NE(text.find("GeometryType=\"XY\""), std::string::npos);
  EXPECT_NE(text.find("Name=\"v\" AttributeType=\"Vector\""), std::string::npos);
  EXPECT_EQ(text.find("HyperSlab"), std::string::npos);
  EXPECT_EQ(countOccurrences(text, "TopologyType=\"Polyvertex\""), 3u);
  EXPECT_EQ(countOccurrences(text, "<Time Value="), 3u);
  // Every HDF reference in the index points at an existing dataset.
  const std::regex ref("run\\.h5:(/[^<\\s]+)<");
  std::size_t refs = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), ref); it != std::sregex_iterator();
       ++it, ++refs) {
    const std::string path = (*it)[1];
    EXPECT_GT(H5Oexists_by_name(file.get(), path.c_str(), H5P_DEFAULT), 0) << path;
  }
  EXPECT_EQ(refs, 3u * 12u);  // id (connectivity), x, v, 9 scalars per grid (region too)
}

TEST(Hdf5Output, OneDimensionalRunWritesZerosForXdmf) {
  TempDir dir;
  const fs::path h5 = dir.path() / "line.h5";
  const fs::path xdmf = dir.path() / "line.xdmf";
  writeRun(h5, xdmf, 1, kParticles);

  H5Handle file = openFile(h5);
  ASSERT_TRUE(file);
  expectRootAndMatters(file.get(), 1);
  for (int k = 0; k < kSnapshots; ++k) expectSnapshot(file.get(), k, kParticles, 1);
  expectHistory(file.get(), kSnapshots, 1);
  const auto zeros = readDoubles(file.get(), "/xdmf/zeros");
  EXPECT_EQ(zeros.dims, (std::vector<hsize_t>{kParticles, 1}));
  EXPECT_EQ(zeros.values, std::vector<double>(kParticles, 0.0));

  const std::string text = readText(xdmf);
  EXPECT_EQ(countOccurrences(text, "GridType=\"Uniform\""), 3u);
  EXPECT_NE(text.find("GeometryType=\"X_Y_Z\""), std::string::npos);
  EXPECT_EQ(countOccurrences(text, "line.h5:/xdmf/zeros"), 2u * kSnapshots);
}

TEST(Hdf5Output, ZerosOnlyGrow) {
  TempDir dir;
  Hdf5Writer writer(dir.path() / "z.h5", makeInfo(1));
  for (std::size_t n : {3, 7, 4}) writer.writeZeros(n);
  writer.close();
  H5Handle file = openFile(dir.path() / "z.h5");
  const auto zeros = readDoubles(file.get(), "/xdmf/zeros");
  EXPECT_EQ(zeros.dims, (std::vector<hsize_t>{7, 1}));
  EXPECT_EQ(zeros.values, std::vector<double>(7, 0.0));
}

TEST(Hdf5Output, FileIsValidWhenProcessDiesBetweenOutputs) {
  TempDir dir;
  const fs::path h5 = dir.path() / "killed.h5";
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {  // no destructors, no H5Fclose: like a kill after the second output
    Hdf5Writer writer(h5, makeInfo(2));
    for (int k = 0; k < 2; ++k) {
      writer.writeSnapshot(makeSnapshot(k, kParticles, 2).view());
      writer.appendHistory(makeRow(k));
    }
    std::_Exit(0);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);

  H5Handle file = openFile(h5);
  ASSERT_TRUE(file);
  expectRootAndMatters(file.get(), 2);
  EXPECT_EQ(linkNames(file.get(), "/snapshots"), (std::vector<std::string>{"000000", "000001"}));
  for (int k = 0; k < 2; ++k) expectSnapshot(file.get(), k, kParticles, 2);
  expectHistory(file.get(), 2, 2);
}

TEST(Hdf5Output, ErrorsNameTheFileAndTheCall) {
  const fs::path missing = fs::temp_directory_path() / "pecm_no_such_dir_xyz" / "run.h5";
  try {
    Hdf5Writer writer(missing, makeInfo(2));
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(missing.string()), std::string::npos) << message;
    EXPECT_NE(message.find("H5Fcreate"), std::string::npos) << message;
  }
  TempDir dir;
  RunInfo bad = makeInfo(4);
  EXPECT_THROW(Hdf5Writer(dir.path() / "bad.h5", bad), std::runtime_error);
  EXPECT_THROW(XdmfWriter(dir.path() / "bad.xdmf", "bad.h5", 0), std::runtime_error);

  Hdf5Writer writer(dir.path() / "closed.h5", makeInfo(2));
  writer.close();
  EXPECT_THROW(writer.writeSnapshot(makeSnapshot(0, kParticles, 2).view()), std::runtime_error);
  EXPECT_THROW(writer.appendHistory(makeRow(0)), std::runtime_error);
}

bool h5pyAvailable() {
  return std::system("/usr/bin/python3 -c 'import h5py' >/dev/null 2>&1") == 0;
}

// Checked with h5py: strings read as str, shapes, and every XDMF DataItem matches its dataset.
const char* const kH5pyScript = R"PY(
import sys, xml.etree.ElementTree as ET
import h5py
h5, xdmf, dim = sys.argv[1], sys.argv[2], int(sys.argv[3])
with h5py.File(h5, "r") as f:
    for key in ("pecm_version", "method", "units", "scene"):
        assert isinstance(f.attrs[key], str), (key, type(f.attrs[key]))
    assert f.attrs["units"] == "SI" and f.attrs["method"] == "sph"
    assert int(f.attrs["dimension"]) == dim
    assert f["/matters/steel"].attrs["class"] == "Tillotson"
    assert int(f["/matters/steel"].attrs["id"]) == 7
    assert list(f["snapshots"]) == ["000000", "000001", "000002"]
    assert f["snapshots/000001/x"].shape == (5, dim)
    assert f["history/momentum"].shape == (3, dim)
    assert float(f["snapshots/000002"].attrs["time"]) == 1.03125
    for item in ET.parse(xdmf).getroot().iter("DataItem"):
        if item.get("Format") != "HDF":
            continue
        name, path = item.text.strip().split(":", 1)
        assert name == h5.split("/")[-1], name
        dims = tuple(int(t) for t in item.get("Dimensions").split())
        shape = f[path].shape
        assert shape == dims, (path, shape, dims)
print("h5py ok")
)PY";

TEST(Hdf5Output, H5pyReadsTheFile) {
  if (!h5pyAvailable()) GTEST_SKIP() << "python3-h5py is not installed";
  for (int dim : {1, 2, 3}) {
    SCOPED_TRACE(dim);
    TempDir dir;
    const fs::path h5 = dir.path() / "run.h5";
    const fs::path xdmf = dir.path() / "run.xdmf";
    writeRun(h5, xdmf, dim, kParticles);
    const fs::path script = dir.path() / "check.py";
    std::ofstream(script) << kH5pyScript;
    const std::string command = "/usr/bin/python3 '" + script.string() + "' '" + h5.string() +
                                "' '" + xdmf.string() + "' " + std::to_string(dim);
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
  }
}

}  // namespace
