#pragma once
#include <cmath>
#include <cstdint>

namespace hlpm {

// One particle's leapfrog update (docs/model.md 2), written once for every stepping path so
// that all give the same bits: the kick v(k+1/2) = v(k-1/2) + kick f/m, the drift
// r(k+1) = r(k) + drift v(k+1/2), and the guard against a runaway state, a velocity that is
// not finite or that carries a particle more than half a spacing in one step (the leapfrog
// has gone unstable long before). The guard is a count, not a branch, so that the loops
// calling this vectorise.
struct KickDrift {
  // The kick spans half the step before and half the step after: dt with a fixed step, dt/2
  // at the first step (Eq. 18), the variable-step leapfrog's mean when the step has changed.
  double kick = 0;   // s
  double drift = 0;  // s, the step
  double vmax = 0;   // cm/s: faster counts as a runaway

  double kicked(double v, double f, double inv_mass) const { return v + kick * f * inv_mass; }
  // One particle from (x, y, vx, vy) under force (fx, fy) into (xn, yn, vxn, vyn), which may be
  // the same variables; 1 when it runs away, else 0.
  std::int64_t operator()(double x, double y, double vx, double vy, double fx, double fy, double imx, double imy,
                          double& xn, double& yn, double& vxn, double& vyn) const {
    const double u = kicked(vx, fx, imx);
    const double w = kicked(vy, fy, imy);
    vxn = u;
    vyn = w;
    xn = x + drift * u;
    yn = y + drift * w;
    return static_cast<std::int64_t>(!(std::abs(u) <= vmax) | !(std::abs(w) <= vmax));
  }
};

}  // namespace hlpm
