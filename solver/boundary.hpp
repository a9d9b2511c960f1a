#pragma once
// Mirror virtual particles (the paper's ref. [24], SPEC.md §3 Boundaries). A ghost is the image of
// a real particle in the bottom line y = 0, the platen line y = y_w(t), and (for the confined
// column only) the lateral lines x = 0 and x = W; corner images combine two mirrors. Ghosts are
// never stored: each neighbour entry carries the image kind and the real partner's index.
#include <cstdint>

#include "solver/params.hpp"

namespace rocksph {

// Image kind = 3 * xm + ym, xm in {none, left, right}, ym in {none, bottom, top}; 0 is real.
enum MirrorX : int { mx_none = 0, mx_left = 1, mx_right = 2 };
enum MirrorY : int { my_none = 0, my_bottom = 1, my_top = 2 };
constexpr int image_kinds = 9;
constexpr int image_kind(int xm, int ym) { return 3 * xm + ym; }

struct Walls {
  double width;            // x of the right wall
  double platen_y;         // y_w(t) = H - v t
  double platen_velocity;  // downward speed v >= 0
  bool bonded;             // bonded platen: no slip (ghost v_x flipped, tau copied)
  bool unilateral_top = false;     // the platen pushes, never pulls (SphSolver::kick_and_drift)
  bool unilateral_bottom = false;  // the bottom roller likewise
};

struct Image {
  double x, y, vx, vy, sxy_sign;
};

// Position, velocity and shear-stress sign of the ghost of a real particle at (x, y), velocity
// (vx, vy). Normal stresses and density are copied unchanged.
inline Image mirror(int kind, double x, double y, double vx, double vy, const Walls& w) {
  const int xm = kind / 3, ym = kind % 3;
  Image g{x, y, vx, vy, 1.0};
  if (xm != mx_none) {  // frictionless lateral wall: normal velocity and shear stress flip
    g.x = xm == mx_left ? -x : 2.0 * w.width - x;
    g.vx = -g.vx;
    g.sxy_sign = -g.sxy_sign;
  }
  if (ym == my_bottom) {  // roller: v_y flips about the fixed line
    g.y = -y;
    g.vy = -g.vy;
    g.sxy_sign = -g.sxy_sign;
  } else if (ym == my_top) {  // platen moving at -v: the wall's mean velocity is -v
    g.y = 2.0 * w.platen_y - y;
    g.vy = -2.0 * w.platen_velocity - g.vy;
    if (w.bonded) {
      g.vx = -g.vx;  // no slip: the wall's tangential velocity is zero
    } else {
      g.sxy_sign = -g.sxy_sign;
    }
  }
  return g;
}

}  // namespace rocksph
