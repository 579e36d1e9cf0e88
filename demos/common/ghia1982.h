// Ghia, Ghia & Shin (1982) lid-driven cavity reference values: the one copy used by
// wb_fluid cavity and bench_fluid_cavity.
//
// Ghia, U., Ghia, K. N. & Shin, C. T. (1982), J. Comput. Phys. 48, 387-411, Tables I and II,
// (129^2 multigrid solution of the unit cavity, lid
// u = 1 at y = 1). Interior points only: the wall values are trivially 0 and 1. Velocities are in
// units of the lid speed, coordinates in units of the cavity side.
#ifndef WINDBORNE_DEMOS_GHIA1982_H
#define WINDBORNE_DEMOS_GHIA1982_H

namespace wb::ghia1982 {

constexpr int kPoints = 15;

// y of the u samples on the vertical centre line x = 0.5
constexpr double kY[kPoints] = {0.9766, 0.9688, 0.9609, 0.9531, 0.8516, 0.7344, 0.6172, 0.5000, 0.4531, 0.2813,
	0.1719, 0.1016, 0.0703, 0.0625, 0.0547};
// x of the v samples on the horizontal centre line y = 0.5
constexpr double kX[kPoints] = {0.9688, 0.9609, 0.9531, 0.9453, 0.9063, 0.8594, 0.8047, 0.5000, 0.2344, 0.2266,
	0.1563, 0.0938, 0.0781, 0.0703, 0.0625};

// u(0.5, kY[q]) for Re 100, 400, 1000 (rows as tableIndex)
constexpr double kU[3][kPoints] = {
	{0.84123, 0.78871, 0.73722, 0.68717, 0.23151, 0.00332, -0.13641, -0.20581, -0.21090, -0.15662, -0.10150, -0.06434,
		-0.04775, -0.04192, -0.03717},
	{0.75837, 0.68439, 0.61756, 0.55892, 0.29093, 0.16256, 0.02135, -0.11477, -0.17119, -0.32726, -0.24299, -0.14612,
		-0.10338, -0.09266, -0.08186},
	{0.65928, 0.57492, 0.51117, 0.46604, 0.33304, 0.18719, 0.05702, -0.06080, -0.10648, -0.27805, -0.38289, -0.29730,
		-0.22220, -0.20196, -0.18109},
};
// v(kX[q], 0.5) for Re 100, 400, 1000, as printed (see vUsable for the one misprint)
constexpr double kV[3][kPoints] = {
	{-0.05906, -0.07391, -0.08864, -0.10313, -0.16914, -0.22445, -0.24533, 0.05454, 0.17527, 0.17507, 0.16077, 0.12317,
		0.10890, 0.10091, 0.09233},
	{-0.12146, -0.15663, -0.19254, -0.22847, -0.23827, -0.44993, -0.38598, 0.05186, 0.30174, 0.30203, 0.28124, 0.22965,
		0.20920, 0.19713, 0.18360},
	{-0.21388, -0.27669, -0.33714, -0.39188, -0.51550, -0.42665, -0.31966, 0.02526, 0.32235, 0.33075, 0.37095, 0.32627,
		0.30353, 0.29012, 0.27485},
};

// row of kU / kV for a Reynolds number: 0 (Re 100), 1 (400), 2 (1000); -1 when Ghia has no table
inline int tableIndex(double re)
{
	return re == 100.0 ? 0 : (re == 400.0 ? 1 : (re == 1000.0 ? 2 : -1));
}

// false for the table's known inconsistency, Re 400 at x = 0.9063 (a misprint in the published table):
// that point is left out of error measures
inline bool vUsable(int table, int q)
{
	return !(table == 1 && q == 4);
}

}  // namespace wb::ghia1982

#endif
