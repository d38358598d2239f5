#pragma once
// The axial bond laws (docs/model.md 3.1, 3.2, 3.7). A law is one module, core/<law>_law.*: its
// force, energy, limits and one kernel template for both precisions (core/bond_kernel.hpp); the
// failure test is core/bond_failure.hpp's, for every law. A new law is that module and one
// alternative of BondLaw::Variant below; everything else that depends on the law visits it (or
// the scene's LawSpec) exhaustively, so the compiler names each place still to write.
// docs/developing.md lists them, as measured on the cohesive law.
#include <string>
#include <utility>
#include <variant>

#include "core/cohesive_law.hpp"
#include "core/lennard_jones_law.hpp"
#include "core/linear_brittle_law.hpp"

namespace hlpm {

// One axial law, whichever it is.
class BondLaw {
 public:
  using Variant = std::variant<LennardJonesLaw, LinearBrittleLaw, CohesiveLaw>;

  BondLaw() = default;
  template <class Law>
  BondLaw(Law law) : law_(std::move(law)) {}  // NOLINT: a law is a BondLaw

  template <class F>
  decltype(auto) visit(F&& f) const {
    return std::visit(std::forward<F>(f), law_);
  }
  template <class Law>
  const Law* get_if() const {
    return std::get_if<Law>(&law_);
  }
  template <class Law>
  const Law& get() const {
    return std::get<Law>(law_);
  }

  double rest_length() const { return visit([](const auto& l) { return l.rest_length(); }); }
  // Past it the bond breaks in tension (the failure test's limit; scatter moves it per bond).
  double break_length() const { return visit([](const auto& l) { return l.break_length(); }); }
  // Below it the bond breaks (0 if it never does in compression).
  double compression_break_length() const {
    return visit([](const auto& l) { return l.compression_break_length(); });
  }
  // Where a bond loaded in tension carries its largest force.
  double peak_length() const { return visit([](const auto& l) { return l.peak_length(); }); }
  double force(double r) const { return visit([r](const auto& l) { return l.force(r); }); }
  double energy(double r) const { return visit([r](const auto& l) { return l.energy(r); }); }
  double stiffness_at_rest() const { return visit([](const auto& l) { return l.stiffness_at_rest(); }); }
  // The strain at the break length, and at the peak force.
  double failure_strain() const { return break_length() / rest_length() - 1.0; }
  double peak_strain() const { return peak_length() / rest_length() - 1.0; }
  // The largest positive dF/dr down to r_min, for the stable step (docs/model.md 2).
  double max_stiffness(double r_min) const {
    return visit([r_min](const auto& l) { return l.max_stiffness(r_min); });
  }
  std::string describe() const { return visit([](const auto& l) { return l.describe(); }); }
  // The scene's name of the law and the name of its bond effect.
  const char* kind() const { return visit([](const auto& l) { return l.kind; }); }
  const char* bonds_effect() const { return visit([](const auto& l) { return l.bonds_effect; }); }

 private:
  Variant law_;
};

}  // namespace hlpm
