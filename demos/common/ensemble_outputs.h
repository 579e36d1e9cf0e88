// windborne demos: what wb_ensemble writes from the outcomes of its flights (ensemble_run.h):
// flights.csv, ensemble_summary.json, the impact-density grid (CSV) and the pictures (PNG).
//
// Statistics (summary "statistics"): over the landed flights, the mean, the sample standard
// deviation (n - 1), the minimum, the maximum and the quantiles 5, 25, 50, 75, 95 and 99 %
// (linear interpolation between order statistics: q(p) = x[(n - 1) p], the "type 7" of Hyndman
// & Fan 1996) of flight_time, distance, x, z, impact_speed, kinetic_energy and momentum.
// Exceedance (summary "exceedance", exceedance.png): for each distance d of --distances,
//   P_d(e) = (flights that land at a horizontal distance >= d from their release with an impact
//            kinetic energy > e) / (all flights),
// the probability that a flight reaches at least d and hits harder than e.
// Impact density (impact_density.csv, impact_density.png): the ground y = 0 divided into square
// cells of side --cell [m] aligned on multiples of it (x along-wind, z crosswind), over the cells
// the landings cover; per cell the landings, landings per m^2, and the same for the landings with
// kinetic energy above --energy-threshold [J], and both divided by the number of flights
// (probability per m^2: the quantity a damage model consumes).
#ifndef WINDBORNE_DEMOS_ENSEMBLE_OUTPUTS_H
#define WINDBORNE_DEMOS_ENSEMBLE_OUTPUTS_H

#include <string>
#include <vector>

#include "canvas.h"
#include "ensemble_run.h"
#include "json.h"

namespace wb {

struct EnsembleOutputOptions {
	double cell = 2.0;                 // impact-density cell side [m], > 0
	double energy_threshold = 500.0;   // [J], >= 0
	std::vector<double> distances;     // exceedance distances [m], >= 0; empty: 0 and the 50 and 90 % distance quantiles
};

// Throws InputError naming --cell when the landings would need more than 4e6 cells.
struct ImpactGrid {
	double cell = 0;
	long ix0 = 0, iz0 = 0;  // the first cell's index: it covers [ix0 cell, (ix0 + 1) cell) in x
	long nx = 0, nz = 0;
	std::vector<long> landings, above;  // [ix + nx iz]
};
ImpactGrid impactGrid(const std::vector<EnsembleOutcome>& flights, const EnsembleOutputOptions& opt);
std::string impactGridCsv(const ImpactGrid& g, long flights);

// q(p) of sorted values (type 7); 0 for none.
double quantile(const std::vector<double>& sorted, double p);

// The summary without provenance: counts, the inputs, statistics, exceedance, grid totals.
Json ensembleSummary(const EnsembleConfig& e, const std::vector<EnsembleOutcome>& flights, const EnsembleOutputOptions& opt,
                     const ImpactGrid& grid);

// flights.csv: the header and the rows sorted by index.
std::string flightsCsv(const EnsembleConfig& e, const std::vector<EnsembleOutcome>& flights);

// The pictures.
Canvas footprintPicture(const std::vector<EnsembleOutcome>& flights);
Canvas distributionsPicture(const std::vector<EnsembleOutcome>& flights);
Canvas exceedancePicture(const std::vector<EnsembleOutcome>& flights, const Json& summary);
Canvas impactDensityPicture(const ImpactGrid& g, const EnsembleOutputOptions& opt);

}  // namespace wb

#endif
