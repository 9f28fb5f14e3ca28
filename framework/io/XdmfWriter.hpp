#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace pecm::io {

// Maintains an XDMF 3 index (a temporal collection of particle grids) over an Hdf5Writer file.
// The whole file is rewritten atomically (FILE.tmp then rename) after every addSnapshot.
class XdmfWriter {
 public:
  // matterNames[k]: the name of the matter with id k (an Information element of the Domain, for
  // reading the `matter` attribute's values).
  XdmfWriter(std::filesystem::path xdmfFile, std::string h5FileName /* relative name */,
             int dimension, std::vector<std::string> matterNames = {});

  // For dimension 1 the HDF5 file must hold /xdmf/zeros with exactly as many rows as the largest
  // n passed so far: call Hdf5Writer::writeZeros(n) with the same n before each addSnapshot.
  // `fields`: the attributes the snapshot holds (empty: all, a checkpoint).
  void addSnapshot(const std::string& groupName /* "000003" */, double time, std::size_t n,
                   std::vector<std::string> fields = {});

 private:
  struct Entry {
    std::string group;
    double time = 0;
    std::size_t n = 0;
    std::vector<std::string> fields;  // empty: all
  };

  std::string render() const;
  void renderGrid(std::string& out, const Entry& entry) const;
  void writeAtomically(const std::string& text) const;

  std::filesystem::path file_;
  std::string h5FileName_;
  int dimension_;
  std::vector<std::string> matterNames_;
  std::vector<Entry> entries_;
  std::size_t maxN_ = 0;
};

}  // namespace pecm::io
