// windborne demos: the seed's comparison figures (Kakimpa, Hargreaves & Owen 2012, Figs 5, 8 and
// 9) drawn from several labelled sweeps (wb_sweep folders, any subset of alpha0 each), as
// wb_seedfigs writes them; docs/seed-figures.md describes each figure.
//
// - Fig 5: (a) Kx* against Kt*, (b) u/U against Kx* for every flight of every sweep, one colour
//   per sweep, with the fits of fig5_plot.h and each sweep's sigma_u (the sample std of the final
//   u/U) next to the experiments' 0.0814 and the seed's CFD's 0.162.
// - Fig 8: alpha0 = 90, 55, +30 and -30 deg in columns; rows (a) the signed rotation rate
//   omega*_z = w_z L / V (V = |U e_x - v|, docs/models/static-coefficients.md), (b) the translational speed
//   |v| / U, (c) the trajectory Ky* = K g (y - H) / U^2 against Kx* = K g x / U^2; (a) and (b)
//   against Kt* = K g t / U. The seed's axes are K-scaled: its horizontal axes run 0-16 in every
//   row, which Kt* and Kx* reach (K = 8.3, 1.6 <= t* <= 2.2) and t* = g t / U never would.
// - Fig 9: the phase-averaged C_D, C_L and C_M of the alpha0 = 30 deg flight over its last
//   complete cycles against the effective angle of attack (phase_average.h), one curve per sweep
//   and its cycle mean as a horizontal line ("CFD", "CFDavg", ...).
#ifndef WINDBORNE_DEMOS_SEED_FIGURES_H
#define WINDBORNE_DEMOS_SEED_FIGURES_H

#include <string>
#include <vector>

#include "canvas.h"
#include "json.h"
#include "phase_average.h"
#include "sweep_flights.h"

namespace wb {

// One sweep folder as the figures show it.
struct LabelledSweep {
	std::string label;               // "CFD", "QS1" (legends, JSON keys)
	std::string dir;                 // the folder
	Rgb colour{0, 0, 0};
	std::vector<SweepFlight> flights;  // ascending alpha0
	// the flight of alpha0 [deg], or nullptr
	const SweepFlight* flight(double alpha0_deg) const;
	// the model of its flights ("qs2"; "qs1, qs2" if they differ)
	std::string model() const;
};

// Distinct colours for up to kMaxSweeps sweeps (none of them the fits' orange, black or green).
constexpr int kMaxSweeps = 6;
Rgb sweepColour(int i);

struct SeedFigureOptions {
	int bins = 12;              // Fig 9: bins of alpha over [0, 180) deg
	int cycles = 3;             // Fig 9: the last complete half-turn cycles averaged
	double fig9Alpha0 = 30.0;   // Fig 9: the flight [deg]
};

// The seed's numbers the figures quote: sigma_u of its CFD (section 4.1), its flight times
// 1.6 <= t* <= 2.2 for every alpha0 (section 4.1), and the flight modes of its section 4.3:
// "flutter" at alpha0 = 90 deg, "transition" at 55, "autorotation" at +-30, "" elsewhere.
constexpr double kSigmaUSeedCfd = 0.162;
constexpr double kSeedTStarMin = 1.6, kSeedTStarMax = 2.2;
std::string seedFlightMode(double alpha0_deg);

// The alpha0 [deg] of Fig 8's columns.
const std::vector<double>& fig8Alphas();

// Sets the seed's flight-time band ("seed_t_star_range") and flight modes ("seed_flight_modes",
// by the alpha0 of Fig 8) on a references block.
void setSeedFlightReferences(Json& ref);

// The start of a sweep's JSON entry: its label, folder and model.
Json sweepEntryJson(const LabelledSweep& s);

Canvas seedFig5(const std::vector<LabelledSweep>& sweeps);
Canvas seedFig8(const std::vector<LabelledSweep>& sweeps);
// One phase average per sweep (autorotates false with a reason when the sweep has no such flight).
std::vector<PhaseAverage> fig9Averages(const std::vector<LabelledSweep>& sweeps, const SeedFigureOptions& o);
Canvas seedFig9(const std::vector<LabelledSweep>& sweeps, const std::vector<PhaseAverage>& averages,
                const SeedFigureOptions& o);

// figures.json: per sweep sigma_u, Kx* at Kt* = 2, 4, 6, 8 against Lin's fit, flight times and
// modes; Fig 8's columns; Fig 9's cycle means and bin values; the reference numbers.
Json figuresJson(const std::vector<LabelledSweep>& sweeps, const std::vector<PhaseAverage>& averages,
                 const SeedFigureOptions& o);

}  // namespace wb

#endif
