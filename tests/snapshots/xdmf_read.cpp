// Reads a run's snapshots.xdmf with the XDMF reference library (libXdmf, Debian's
// libxdmf-dev), as a reader hlpm did not write: every grid's geometry, topology and
// attributes must read, fit together, and hold the values of their snapshot, which this
// program reads from the H5MD series of snapshots.h5 with the HDF5 library directly.
// Usage: xdmf_read RUN_DIR/snapshots.xdmf. Exit 0 when everything reads and fits, else 1.
#include <XdmfAttribute.hpp>
#include <XdmfDomain.hpp>
#include <XdmfGeometry.hpp>
#include <XdmfGridCollection.hpp>
#include <XdmfReader.hpp>
#include <XdmfTime.hpp>
#include <XdmfTopology.hpp>
#include <XdmfUnstructuredGrid.hpp>
#include <hdf5.h>

#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace {

int failures = 0;

void check(bool ok, const std::string& what) {
  if (ok) return;
  std::cerr << "xdmf_read: " << what << "\n";
  ++failures;
}

// A whole dataset of snapshots.h5, as doubles (the series are small in the tests).
std::vector<double> read_all(hid_t file, const std::string& name) {
  const hid_t set = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  if (set < 0) throw std::runtime_error("snapshots.h5 has no " + name);
  const hid_t space = H5Dget_space(set);
  std::vector<double> out(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  const herr_t status = H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  H5Sclose(space);
  H5Dclose(set);
  if (status < 0) throw std::runtime_error("cannot read " + name);
  return out;
}

// Whether an array libXdmf read holds values[first, first + array size).
template <class Array>
bool holds(const Array& array, const std::vector<double>& values, std::size_t first) {
  if (first + array->getSize() > values.size()) return false;
  for (unsigned i = 0; i < array->getSize(); ++i)
    if (array->template getValue<double>(i) != values[first + i]) return false;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: xdmf_read FILE.xdmf\n";
    return 2;
  }
  try {
    const auto domain = shared_dynamic_cast<XdmfDomain>(XdmfReader::New()->read(argv[1]));
    check(domain != nullptr, "no domain");
    if (!domain) return 1;
    const std::string h5 = (std::filesystem::path(argv[1]).parent_path() / "snapshots.h5").string();
    const hid_t file = H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (file < 0) throw std::runtime_error("cannot open " + h5);
    const std::vector<double> position = read_all(file, "/particles/body/position/value");
    const std::vector<double> density = read_all(file, "/particles/body/fracture_density/value");
    const std::vector<double> material = read_all(file, "/particles/body/material/value");
    const std::vector<double> pairs = read_all(file, "/parameters/intact_bond_pairs");
    const std::vector<double> offsets = read_all(file, "/parameters/intact_bond_offset");
    H5Fclose(file);

    check(domain->getNumberGridCollections() == 2, "expected two collections (particles, bonds)");
    std::size_t grids = 0;
    for (unsigned c = 0; c < domain->getNumberGridCollections(); ++c) {
      const auto collection = domain->getGridCollection(c);
      const std::string name = collection->getName();
      for (unsigned g = 0; g < collection->getNumberUnstructuredGrids(); ++g, ++grids) {
        const auto grid = collection->getUnstructuredGrid(g);
        const std::string where = name + " grid " + std::to_string(g);
        check(grid->getTime() != nullptr, where + ": no time");
        const auto geometry = grid->getGeometry();
        geometry->read();
        const unsigned points = geometry->getNumberPoints();
        check(points > 0 && geometry->getSize() == 2 * points, where + ": geometry is not XY points");
        check(holds(geometry, position, std::size_t{g} * 2 * points), where + ": geometry is not its snapshot's");
        const auto topology = grid->getTopology();
        topology->read();
        const unsigned per = name == "particles" ? 1 : 2;
        check(topology->getSize() == per * topology->getNumberElements(), where + ": topology size");
        unsigned largest = 0;
        for (unsigned i = 0; i < topology->getSize(); ++i) largest = std::max(largest, topology->getValue<unsigned>(i));
        check(topology->getSize() == 0 || largest < points, where + ": a topology index beyond the points");
        if (name == "particles") check(topology->getNumberElements() == points, where + ": a vertex per point");
        if (name == "bonds" && g < offsets.size())
          check(holds(topology, pairs, 2 * static_cast<std::size_t>(offsets[g])),
                where + ": bonds are not the snapshot's intact bonds");
        for (unsigned a = 0; a < grid->getNumberAttributes(); ++a) {
          const auto attribute = grid->getAttribute(a);
          attribute->read();
          check(attribute->getSize() == points, where + ": attribute " + attribute->getName() + " is not per point");
          const auto& series = attribute->getName() == "material" ? material : density;
          check(holds(attribute, series, std::size_t{g} * points), where + ": " + attribute->getName() +
                                                                        " is not its snapshot's");
        }
        if (name == "particles") check(grid->getNumberAttributes() == 2, where + ": fracture_density and material");
      }
    }
    check(grids > 0, "no grids");
    std::cout << "xdmf_read: " << grids << " grids read\n";
  } catch (const std::exception& e) {
    std::cerr << "xdmf_read: " << e.what() << "\n";
    return 1;
  }
  return failures == 0 ? 0 : 1;
}
