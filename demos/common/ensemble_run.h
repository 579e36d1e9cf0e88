// windborne demos: the flights of a Monte Carlo ensemble (wb_ensemble): one flight's outcome as a
// row of flights.csv, and the append-only record file that makes a run resumable.
//
// A flight is flown by runFlight (flight.h) with the inputs sampleFlight (ensemble_config.h)
// gives it, so an ensemble whose values are all fixed flies exactly wb_flight's flight. Its row:
//   index, the sampled inputs (ensemble_config.h keys), flight_time [s], landed (1 or 0),
//   x, y, z [m] the centroid at the first ground contact (x0, z0 added), distance [m] the
//   horizontal distance from the release point, impact_speed [m/s],
//   kinetic_energy [J] (translational + rotational), momentum [kg m/s] (|m v|), all at the first
//   contact (AeroPlugin's impact record), flight_mode (windborne/flight_mode.h).
// A flight that did not land within --duration has landed = 0 and empty landing fields.
// Numbers are written with round-trip precision, so a row read back is the same flight bit for bit.
//
// The record file DIR/flights.records starts with the line
//   wb_ensemble records fingerprint=<16 hex digits>
// (EnsembleConfig::fingerprint) followed by one row per finished flight, in the order they
// finished, each appended and flushed to the disk (fsync) at least once a second. A run that is
// stopped (Ctrl-C, a crash, a killed job) and started again with the same configuration and seed
// keeps every complete row and flies only the other flights; a partial last line is cut off.
#ifndef WINDBORNE_DEMOS_ENSEMBLE_RUN_H
#define WINDBORNE_DEMOS_ENSEMBLE_RUN_H

#include <string>
#include <vector>

#include "ensemble_config.h"

namespace wb {

struct EnsembleOutcome {
	long index = -1;
	std::vector<std::string> inputs;  // the sampled inputs, as written
	double flight_time = 0;           // [s]
	bool landed = false;
	double x = 0, y = 0, z = 0;       // landing centroid, world [m]
	double distance = 0;              // from the release point, horizontal [m]
	double speed = 0;                 // impact speed [m/s]
	double kinetic_energy = 0;        // [J]
	double momentum = 0;              // [kg m/s]
	std::string flight_mode;
};

// Flies flight `index` of the ensemble.
EnsembleOutcome flyEnsembleFlight(const EnsembleConfig& e, long index);

// The header of flights.csv (no newline) and one row.
std::string outcomeHeader(const EnsembleConfig& e);
std::string outcomeRow(const EnsembleOutcome& o);
// Reads a row with `inputs` sampled inputs; false if it is not a complete row.
bool parseOutcomeRow(const std::string& line, std::size_t inputs, EnsembleOutcome& o);

// DIR/flights.records, opened for appending.
class EnsembleRecords {
public:
	// Creates the file, or reads an existing one: rows of flights < `flights` go to `kept`. A file
	// of another fingerprint throws InputError naming --out.
	EnsembleRecords(const std::string& dir, const EnsembleConfig& e, long flights, std::vector<EnsembleOutcome>& kept);
	~EnsembleRecords();
	EnsembleRecords(const EnsembleRecords&) = delete;
	EnsembleRecords& operator=(const EnsembleRecords&) = delete;

	// Appends rows (each without its newline); fsync when a second has passed since the last one.
	void append(const std::string& rows);
	// Flushes to the disk.
	void sync();
	static std::string path(const std::string& dir) { return dir + "/flights.records"; }

private:
	int m_fd = -1;
	double m_lastSync = 0;
};

}  // namespace wb

#endif
