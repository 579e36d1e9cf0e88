// windborne demos: the configuration of a Monte Carlo ensemble (wb_ensemble), read from a TOML
// file (config_file.h), and the inputs of its flight i.
//
// The keys are wb_flight's options (flight_options.h) with dashes turned into underscores
// (`air_density`, `cells_per_length`); their units and ranges are the options'. A value is fixed
// (`alpha0 = 30`, `model = "qs3d"`, `v0 = [5, 0, 0]`) or a distribution, an inline table with
// one key (distributions.h): `alpha0 = { uniform = [-90, 90] }`, `wind = { normal = [20, 2] }`,
// `mass = { lognormal = [1.1, 0.3] }`, `model = { choice = ["qs3d", "qs2"] }`; a vector's
// components may each be one (`omega0 = [0, 0, { normal = [0, 1] }]`). Integer options take a
// whole number or a choice of whole numbers, `coefficients` a file name, `hinge` true or false.
// Ensemble keys besides the options:
//   density   [kg/m^3], > 0: the mass is density x the body's volume (instead of `mass`);
//   x0, z0    [m]: the release point's along-wind and crosswind position (the wind is uniform,
//             so a flight released at (x0, H, z0) is the flight from (0, H, 0) moved by x0, z0);
//   seed      the ensemble's seed (--seed overrides), flights: how many (--flights overrides).
// Not ensemble keys: `every` (no trajectories are written), the coupled model's outputs
// (`out_dir`, `vtk_every`, `snapshot_every`, `checkpoint_every`, `restart`) and `threads` (each
// coupled flight runs on one thread; the ensemble runs flights side by side).
// Defaults are wb_flight's except model = qs3d. Every distribution's whole support
// (Distribution::lowest..highest) must lie in its option's range, so no sample is ever out of
// range; the cross-option checks (height, step bound) are validateFlightConfig's, per flight.
#ifndef WINDBORNE_DEMOS_ENSEMBLE_CONFIG_H
#define WINDBORNE_DEMOS_ENSEMBLE_CONFIG_H

#include <cstdint>
#include <string>
#include <vector>

#include "config_file.h"
#include "distributions.h"
#include "flight.h"
#include "json.h"

namespace wb {

// One input of the ensemble that is not fixed, or fixed and given in the file.
struct EnsembleVariable {
	std::string key;    // "alpha0", "omega0_wz" (a vector's component: key_component), "density"
	Distribution dist;
	std::string unit;   // SI unit of the value ("deg", "m/s"), "" if none
};

struct EnsembleConfig {
	FlightConfig base;                     // the fixed inputs
	std::vector<EnsembleVariable> inputs;  // every key given in the file, in file order (fixed ones too)
	bool useDensity = false;               // the mass comes from `density`
	long flights = 1000;                   // [1, 1e9]
	std::uint64_t seed = 1;

	// The inputs that vary (the columns of flights.csv), in file order.
	std::vector<const EnsembleVariable*> sampled() const;
	// 16 hex digits: a hash of every input (fixed and distributed), the coefficient file's bytes
	// and the seed; a resumed run refuses records with another one. Not of `flights`.
	std::string fingerprint() const;
};

// The summary's `inputs` block of the fixed flight inputs (flightInputs, flight_options.h) without
// the options that are sampled (and without `mass` when it comes from `density`).
Json fixedFlightInputs(const EnsembleConfig& e);

// Reads the file; every error is an InputError "FILE:LINE: key ...: accepted range".
EnsembleConfig readEnsembleConfig(const std::string& path);
EnsembleConfig parseEnsembleConfig(const config::ConfigNode& root);

// The inputs of flight `index` (0-based).
struct EnsembleFlight {
	FlightConfig config;
	double x0 = 0, z0 = 0;               // release position [m]
	std::vector<std::string> values;     // the sampled() inputs' values as flights.csv spells them
};
// Samples flight `index` and checks it (validateFlightConfig); a sample that breaks a
// cross-option check throws InputError "flight 17: --height = ...".
EnsembleFlight sampleFlight(const EnsembleConfig& e, long index);

}  // namespace wb

#endif
