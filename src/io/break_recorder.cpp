#include "io/break_recorder.hpp"

#include "core/units.hpp"

namespace hlpm {

const std::vector<std::string>& breaks_columns() {
  static const std::vector<std::string> c = {"time_ms", "x_cm", "y_cm", "compressive"};
  return c;
}

BreakRecorder::BreakRecorder(const std::filesystem::path& dir, const Archive* resume)
    : csv_(open_run_csv(dir / "breaks.csv", breaks_columns(), resume, "breaks/file")) {
  if (resume) restore_fields(*this, *resume, "breaks/");
}

void BreakRecorder::on_breaks(const std::vector<BreakEvent>& breaks, const Simulation& sim) {
  const TriangularLattice& lat = sim.body().lattice;
  for (const BreakEvent& b : breaks) {
    const auto ends = lat.bond_ends(b.slot);
    const auto p = lat.position(ends[0]), q = lat.position(ends[1]);
    csv_.row({b.time / units::s_per_ms, 0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), b.compressive ? 1.0 : 0.0});
  }
}

}  // namespace hlpm
