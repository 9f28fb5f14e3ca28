#include "framework/io/XdmfWriter.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace pecm::io {

namespace fs = std::filesystem;

namespace {

std::string escapeXml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char ch : text) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

// Shortest text that reads back as exactly the same double.
std::string formatDouble(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

// Type of one HDF5 dataset as XDMF spells it.
struct NumberFormat {
  const char* numberType;
  int precision;
};
constexpr NumberFormat kFloat64{"Float", 8};
constexpr NumberFormat kInt32{"Int", 4};
constexpr NumberFormat kInt64{"Int", 8};

// Appends XDMF text with indentation, one element per line.
class XmlText {
 public:
  explicit XmlText(std::string& out) : out_(out) {}
  void line(int depth, const std::string& text) {
    out_.append(static_cast<std::size_t>(2 * depth), ' ');
    out_ += text;
    out_ += '\n';
  }

 private:
  std::string& out_;
};

std::string hdfItem(const std::string& dims, NumberFormat format, const std::string& ref) {
  return "<DataItem Dimensions=\"" + dims + "\" NumberType=\"" + format.numberType +
         "\" Precision=\"" + std::to_string(format.precision) + "\" Format=\"HDF\">" + ref +
         "</DataItem>";
}

// Emits a HyperSlab DataItem selecting column `col` (rows 0..n-1) of a rows x cols dataset.
void columnSlab(XmlText& xml, int depth, std::size_t n, std::size_t rows, std::size_t cols,
                std::size_t col, const std::string& ref) {
  const std::string nText = std::to_string(n);
  xml.line(depth, "<DataItem ItemType=\"HyperSlab\" Type=\"HyperSlab\" Dimensions=\"" + nText +
                      " 1\" NumberType=\"Float\" Precision=\"8\">");
  xml.line(depth + 1, "<DataItem Dimensions=\"3 2\" NumberType=\"Int\" Format=\"XML\">0 " +
                          std::to_string(col) + " 1 1 " + nText + " 1</DataItem>");
  xml.line(depth + 1, hdfItem(std::to_string(rows) + " " + std::to_string(cols), kFloat64, ref));
  xml.line(depth, "</DataItem>");
}

}  // namespace

XdmfWriter::XdmfWriter(fs::path xdmfFile, std::string h5FileName, int dimension,
                       std::vector<std::string> matterNames)
    : file_(std::move(xdmfFile)),
      h5FileName_(std::move(h5FileName)),
      dimension_(dimension),
      matterNames_(std::move(matterNames)) {
  if (dimension_ < 1 || dimension_ > 3) {
    throw std::runtime_error("XdmfWriter for '" + file_.string() + "': dimension " +
                             std::to_string(dimension_) + " is not 1, 2 or 3");
  }
}

void XdmfWriter::addSnapshot(const std::string& groupName, double time, std::size_t n,
                             std::vector<std::string> fields) {
  entries_.push_back(Entry{groupName, time, n, std::move(fields)});
  maxN_ = std::max(maxN_, n);
  writeAtomically(render());
}

std::string XdmfWriter::render() const {
  std::string out;
  XmlText xml(out);
  xml.line(0, "<?xml version=\"1.0\" ?>");
  xml.line(0, "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>");
  xml.line(0, "<Xdmf Version=\"3.0\">");
  xml.line(1, "<Domain>");
  if (!matterNames_.empty()) {
    std::string names;
    for (std::size_t k = 0; k < matterNames_.size(); ++k) {
      names += (k ? ", " : "") + std::to_string(k) + " = " + escapeXml(matterNames_[k]);
    }
    xml.line(2, "<Information Name=\"matter\" Value=\"" + names + "\"/>");
    xml.line(2, "<Information Name=\"region\" Value=\"0 = domain, 1 = buffer\"/>");
  }
  xml.line(2, "<Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">");
  for (const Entry& entry : entries_) renderGrid(out, entry);
  xml.line(2, "</Grid>");
  xml.line(1, "</Domain>");
  xml.line(0, "</Xdmf>");
  return out;
}

void XdmfWriter::renderGrid(std::string& out, const Entry& entry) const {
  XmlText xml(out);
  const std::string group = escapeXml(entry.group);
  const std::string prefix = escapeXml(h5FileName_) + ":/snapshots/" + group + "/";
  const std::string n = std::to_string(entry.n);
  const std::string vectorDims = n + " " + std::to_string(dimension_);
  const int d = 4;  // depth of the grid's children

  xml.line(d - 1, "<Grid Name=\"" + group + "\" GridType=\"Uniform\">");
  xml.line(d, "<Time Value=\"" + formatDouble(entry.time) + "\"/>");
  // One vertex cell per particle. ParaView's XDMF 3 reader makes no cells from a Polyvertex
  // topology without connectivity; the particle ids (a permutation of 0 .. N-1) are one.
  xml.line(d, "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" + n +
                  "\" NodesPerElement=\"1\">");
  xml.line(d + 1, hdfItem(n, kInt64, prefix + "id"));
  xml.line(d, "</Topology>");
  if (dimension_ == 1) {
    const std::string zerosRef = escapeXml(h5FileName_) + ":/xdmf/zeros";
    xml.line(d, "<Geometry GeometryType=\"X_Y_Z\">");
    xml.line(d + 1, hdfItem(n + " 1", kFloat64, prefix + "x"));
    for (int axis = 1; axis < 3; ++axis) {
      if (entry.n == maxN_) {
        xml.line(d + 1, hdfItem(n + " 1", kFloat64, zerosRef));
      } else {
        columnSlab(xml, d + 1, entry.n, maxN_, 1, 0, zerosRef);
      }
    }
  } else {
    xml.line(d,
             std::string("<Geometry GeometryType=\"") + (dimension_ == 2 ? "XY" : "XYZ") + "\">");
    xml.line(d + 1, hdfItem(vectorDims, kFloat64, prefix + "x"));
  }
  xml.line(d, "</Geometry>");

  auto holds = [&](const std::string& name) {
    return entry.fields.empty() ||
           std::find(entry.fields.begin(), entry.fields.end(), name) != entry.fields.end();
  };
  auto attribute = [&](const std::string& name, const char* type, auto&& body) {
    if (!holds(name == "v_x" ? "v" : name)) return;  // 1D's v_x is the dataset v
    xml.line(d, "<Attribute Name=\"" + name + "\" AttributeType=\"" + type + "\" Center=\"Node\">");
    body();
    xml.line(d, "</Attribute>");
  };
  // The velocity: a vector of D components in 2D and 3D (ParaView's XDMF 3 reader skips
  // column slabs of the N x D dataset as attributes), the scalar v_x in 1D.
  if (dimension_ == 1) {
    attribute("v_x", "Scalar", [&] { xml.line(d + 1, hdfItem(n + " 1", kFloat64, prefix + "v")); });
  } else {
    attribute("v", "Vector", [&] { xml.line(d + 1, hdfItem(vectorDims, kFloat64, prefix + "v")); });
  }
  const std::pair<const char*, NumberFormat> scalars[] = {
      {"rho", kFloat64}, {"e", kFloat64},    {"p", kFloat64}, {"c", kFloat64},   {"h", kFloat64},
      {"m", kFloat64},   {"matter", kInt32}, {"id", kInt64},  {"region", kInt32}};
  for (const auto& scalar : scalars) {
    const char* name = scalar.first;
    const NumberFormat format = scalar.second;
    attribute(name, "Scalar", [&] { xml.line(d + 1, hdfItem(n, format, prefix + name)); });
  }
  xml.line(d - 1, "</Grid>");
}

void XdmfWriter::writeAtomically(const std::string& text) const {
  fs::path tmp = file_;
  tmp += ".tmp";
  {
    std::ofstream stream(tmp, std::ios::binary | std::ios::trunc);
    if (!stream) throw std::runtime_error("cannot open '" + tmp.string() + "' for writing");
    stream.write(text.data(), static_cast<std::streamsize>(text.size()));
    stream.close();
    if (!stream) throw std::runtime_error("failed writing '" + tmp.string() + "'");
  }
  std::error_code error;
  fs::rename(tmp, file_, error);
  if (error) {
    throw std::runtime_error("cannot rename '" + tmp.string() + "' to '" + file_.string() +
                             "': " + error.message());
  }
}

}  // namespace pecm::io
