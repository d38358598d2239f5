// Reads a run's snapshots.xdmf with the XDMF reference library (libXdmf, Debian's
// libxdmf-dev), as a reader hlpm did not write: every grid's geometry, topology and
// attributes are read through the XDMF's hyperslabs from snapshots.h5 and must fit together.
// Usage: xdmf_read RUN_DIR/snapshots.xdmf. Exit 0 when everything reads and fits, else 1.
#include <XdmfAttribute.hpp>
#include <XdmfDomain.hpp>
#include <XdmfGeometry.hpp>
#include <XdmfGridCollection.hpp>
#include <XdmfReader.hpp>
#include <XdmfTime.hpp>
#include <XdmfTopology.hpp>
#include <XdmfUnstructuredGrid.hpp>

#include <iostream>
#include <string>

namespace {

int failures = 0;

void check(bool ok, const std::string& what) {
  if (ok) return;
  std::cerr << "xdmf_read: " << what << "\n";
  ++failures;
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
        const auto topology = grid->getTopology();
        topology->read();
        const unsigned per = name == "particles" ? 1 : 2;
        check(topology->getSize() == per * topology->getNumberElements(), where + ": topology size");
        unsigned largest = 0;
        for (unsigned i = 0; i < topology->getSize(); ++i) largest = std::max(largest, topology->getValue<unsigned>(i));
        check(topology->getSize() == 0 || largest < points, where + ": a topology index beyond the points");
        if (name == "particles") check(topology->getNumberElements() == points, where + ": a vertex per point");
        for (unsigned a = 0; a < grid->getNumberAttributes(); ++a) {
          const auto attribute = grid->getAttribute(a);
          attribute->read();
          check(attribute->getSize() == points, where + ": attribute " + attribute->getName() + " is not per point");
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
