// windborne fluid: eddy-viscosity subgrid models for LES (Vreman 2004, WALE 1999).
//
// Both models compute nu_t (m^2/s) at the cell centres of the staggered grid from the resolved
// velocity gradient g_ij = du_i/dx_j, evaluated with second-order differences that are exact for
// linear fields (docs/models/les.md):
//   diagonal      du/dx(i,j,k) = (u(i+1,j,k) - u(i,j,k)) / dx
//   off-diagonal  du/dy(i,j,k) = (ubar(i,j+1,k) - ubar(i,j-1,k)) / (2 dy),
//                 ubar(i,j,k) = (u(i,j,k) + u(i+1,j,k)) / 2   (the face value moved to the centre)
// so the ghost cells of u, v, w must be valid (the solver guarantees this inside its hook).
//
// Vreman (2004), Phys. Fluids 16, 3670 (his Eqs. 5-7; numbers from literature, not re-checked),
// with alpha_ij = du_j/dx_i:
//   beta_ij = sum_m Delta_m^2 alpha_mi alpha_mj,
//   B_beta  = beta11 beta22 - beta12^2 + beta11 beta33 - beta13^2 + beta22 beta33 - beta23^2,
//   nu_t    = c sqrt(B_beta / (alpha_ij alpha_ij)),   c = 2.5 Cs^2 ~ 0.07 for Cs = 0.17.
// B_beta is the second invariant of beta >= 0, so nu_t >= 0 and nu_t = 0 exactly when the
// gradient has rank <= 1 (pure shear and every other "one-dimensional" flow).
//
// WALE, Nicoud & Ducros (1999), Flow Turb. Combust. 62, 183 (their Eqs. 10 and 13; from
// literature, not re-checked):
//   Sd_ij = (g_ik g_kj + g_jk g_ki) / 2 - delta_ij g_kl g_lk / 3,
//   nu_t  = (Cw Delta)^2 (Sd:Sd)^(3/2) / ((S:S)^(5/2) + (Sd:Sd)^(5/4)),
//   Delta = (dx dy dz)^(1/3) in 3D, (dx dy)^(1/2) in 2D.
// Sd vanishes for pure shear (g nilpotent), so nu_t = 0 there; it does NOT vanish in solid-body
// rotation (nu_t = (Cw Delta)^2 (2/3)^(1/4) |Omega|). Cw = 0.325 by default, OpenFOAM's value
// (so that our LES and an OpenFOAM WALE run are comparable); Nicoud & Ducros calibrate
// Cw ~ 0.55-0.6 on decaying isotropic turbulence and use 0.5 in channel flow (from literature).
#ifndef WINDBORNE_FLUID_LES_H
#define WINDBORNE_FLUID_LES_H

#include "windborne/fluid/grid.h"
#include "windborne/fluid/solver.h"

#include <array>
#include <string>

namespace wb::fluid {

enum class SgsModel : int
{
	None,    // nu_t = 0 (DNS, or implicit LES through Advection::Quick)
	Vreman,  // Vreman (2004)
	Wale,    // Nicoud & Ducros (1999)
};

// "none", "vreman", "wale" <-> SgsModel; InputError for another name (lists the accepted ones)
SgsModel sgsModelFromName(const std::string& name);
const char* sgsModelName(SgsModel model);

// Definition of the subgrid model (documented defaults; validated by validate()).
struct LesDef
{
	SgsModel model = SgsModel::Vreman;
	double c_vreman = 0.07;   // Vreman's c (-), in [0, 1]; 2.5 Cs^2 with Cs = 0.17 (Vreman 2004)
	double c_wale = 0.325;    // WALE's Cw (-), in [0, 2]; OpenFOAM's default
	void validate() const;    // throws InputError naming the bad parameter
};

// velocity gradient g[i][j] = du_i/dx_j (1/s)
using Gradient3 = std::array<std::array<double, 3>, 3>;

// Vreman's nu_t (m^2/s) for one gradient and the cell sizes (m) per direction. In 2D pass
// dz = 0 (the z row and column of g must then be zero). Round-off floor: B_beta below
// 1e-12 (beta_kk)^2 is taken as 0, so rank-1 gradients give exactly 0.
double vremanViscosity(const Gradient3& g, double dx, double dy, double dz, double c);

// WALE's nu_t (m^2/s) for one gradient and the filter width Delta (m). Returns 0 when both S:S
// and Sd:Sd vanish (the 0/0 of a uniform flow).
double waleViscosity(const Gradient3& g, double delta, double cw);

// Cell-centred gradient of the staggered velocity at interior cell (i, j, k) with the stencil
// above (1/s). In 2D the z row and column are zero. Ghost cells of u, v, w must be valid.
Gradient3 cellGradient(const Grid& grid, const Field& u, const Field& v, const Field& w,
	int i, int j, int k);

// Fill nu_t at every interior cell centre (OpenMP over k, j). Ghost cells of nu_t are not touched.
// SgsModel::None writes zeros.
void computeEddyViscosity(const LesDef& def, const Grid& grid, const Field& u, const Field& v,
	const Field& w, Field& nu_t);

// The solver hook (Solver::setEddyViscosity) that runs computeEddyViscosity at every RK stage.
EddyViscosityFn makeEddyViscosityHook(const LesDef& def);

// Validate def and install the hook on the solver (SgsModel::None installs a zero-filling hook).
void attachLes(Solver& solver, const LesDef& def);

}  // namespace wb::fluid

#endif
