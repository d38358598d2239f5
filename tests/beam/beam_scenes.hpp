#pragma once
#include <string>

// Small beams for the tests: the paper's materials and rules at a coarse spacing.
namespace beam_test {

inline std::string material_beam(const std::string& nu = "0.3333333333333333",
                                 const std::string& calibration = "paper") {
  return "[[material]]\nname = \"beam\"\nlaw = \"linear_brittle\"\nyoungs_modulus_GPa = 3.0\n"
         "tensile_strength_MPa = 60.0\ndensity_g_cm3 = 1.2\npoisson_ratio = " +
         nu + "\ncalibration = \"" + calibration + "\"\n";
}

inline std::string material_layer() {
  return "[[material]]\nname = \"layer\"\nlaw = \"lennard_jones\"\np = 3\nq = 5\nyoungs_modulus_GPa = 15.457\n"
         "density_g_cm3 = 2.0\n";
}

// A 3 cm beam at r0 = 0.1 cm: rows 0-5 of beam, optionally rows 6-7 of layer on top.
inline std::string small_beam(bool layer, bool contact, const std::string& extra = "") {
  std::string s = "name = \"small_beam\"\n[lattice]\nspacing_cm = 0.1\n" + material_beam() +
                  (layer ? material_layer() : "") +
                  "[[region]]\nmaterial = \"beam\"\nx_cm = [0.0, 3.0]\nrows = [0, 5]\n";
  if (layer) s += "[[region]]\nmaterial = \"layer\"\nx_cm = [0.0, 3.0]\nrows = [6, 7]\n";
  s += "[[support]]\nedge = \"bottom\"\nx_cm = [0.0, 0.2]\n[[support]]\nedge = \"bottom\"\nx_cm = [2.8, 3.0]\n"
       "[load]\nedge = \"top\"\nx_cm = [1.4, 1.6]\nvelocity_cm_s = [0.0, -50.0]\n";
  if (contact) s += "[contact]\nenabled = true\n";
  s += "[time]\nend_ms = 1.0\nmax_compression = 0.1\n[crack]\ndirection = [0.0, 1.0]\nmouth_cm = [1.5, 0.0]\n" + extra;
  return s;
}

}  // namespace beam_test
