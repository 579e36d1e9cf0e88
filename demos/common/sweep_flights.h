// windborne demos: the flights of a sweep (wb_sweep's --out folder) as wb_sweep's summary and
// Fig 5 and wb_seedfigs use them.
//
// A sweep folder holds, per flight, flight_a<alpha0>_summary.json (wb_flight's summary with its
// `inputs` block) and flight_a<alpha0>_traj.csv (wb_flight's trajectory CSV, trajectory_csv.h;
// rows with t < 0, if any, are a hold before the release with the body at rest). The statistics
// here follow docs/validation/sweep.md: Kx* at a given Kt* interpolated linearly between the two
// rows that bracket it, the final u/U at the impact state (or the last row of a flight still in
// the air), mean and sample standard deviation (n - 1).
#ifndef WINDBORNE_DEMOS_SWEEP_FLIGHTS_H
#define WINDBORNE_DEMOS_SWEEP_FLIGHTS_H

#include <string>
#include <vector>

#include "flight.h"
#include "json.h"
#include "option_table.h"
#include "windborne/errors.h"

namespace wb {

// One flight: its configuration, its wb_flight summary and its trajectory rows.
struct SweepFlight {
	FlightConfig config;
	Json summary;
	std::vector<FlightRow> rows;  // every row of the trajectory CSV (the hold's included)
	bool reused = false;          // wb_sweep: kept from an earlier run

	double K() const { return summary["K"].asNumber(); }
	bool landed() const { return summary["landed"].asBool(); }
	double flightTime() const { return summary["flight_time"].asNumber(); }  // [s]
	double wind() const { return config.wind; }                               // U [m/s]
};

// The failures of a sweep's flights flown in parallel: each flight records its own in its slot
// (guard), and after the loop throwFirst() raises the first in alpha0 order with wb_sweep's
// message: a broken simulation guard as an InputError naming --dt, bad input as an InputError,
// anything else as a std::runtime_error, each prefixed "flight alpha0 = A deg: ".
class SweepFailures {
public:
	explicit SweepFailures(std::size_t flights) : m_kind(flights, Kind::None), m_what(flights) {}

	// runs fly(); an exception becomes flight i's failure
	template <class F>
	void guard(std::size_t i, F&& fly)
	{
		try {
			fly();
		} catch (const SimulationError& e) {
			record(i, Kind::Simulation, e.what());
		} catch (const InputError& e) {
			record(i, Kind::Input, e.what());
		} catch (const std::exception& e) {
			record(i, Kind::Other, e.what());
		}
	}
	// cs[i] is flight i's configuration (its alpha0 and dt name the flight in the message)
	void throwFirst(const std::vector<FlightConfig>& cs) const;

private:
	enum class Kind : char { None, Simulation, Input, Other };
	void record(std::size_t i, Kind kind, const char* what)
	{
		m_kind[i] = kind;
		m_what[i] = what;
	}
	std::vector<Kind> m_kind;
	std::vector<std::string> m_what;
};

// wb_sweep's options besides the flight table and its --out folder, listed once (option_table.h;
// wb_sweep and windborne.sweep register them): --jobs, the flights flown at the same time (OpenMP
// threads; the caller sets the default, the OpenMP thread count), and --alpha0-list.
struct SweepRunOptions {
	long jobs = 1;             // [1, 1024]
	std::string alpha0_list;   // "A,B,..." [deg]; "" for the seed's 36 angles (sweepAlphas)
};
void visitSweepRunOptions(OptionVisitor& v, SweepRunOptions& s);

// The alpha0 of a sweep [deg], ascending: the seed's -85, -80, ..., 90 for an empty `list`, else
// the subset it names ("30,-85"). Throws InputError naming --alpha0-list for an entry that is not
// one of the seed's angles or is given twice.
std::vector<double> sweepAlphas(const std::string& list);

// "flight_a-85" for alpha0 = -85 deg (the stem of the flight's files).
std::string sweepFlightStem(double alpha0_deg);

// The rows from the release (t >= 0) up to and including the impact state (the row after the
// contact step is left out).
std::vector<const FlightRow*> flightRows(const SweepFlight& f);

// Kx* at Kt* = T by linear interpolation along the flight; false if the flight ended before T.
bool kxAt(const SweepFlight& f, double T, double& kx);

// u/U at the impact state (v_x of the summary's impact record), or at the last row if the flight
// did not land.
double finalUOverU(const SweepFlight& f);
// Kx* at the impact state, or at the last row.
double finalKx(const SweepFlight& f);

// Mean and sample standard deviation (n - 1); both 0 for no value, std 0 for one value.
void meanStd(const std::vector<double>& v, double& mean, double& sd);

// Kx* at Kt* = T across the flights still in the air at T.
struct KxStatistics {
	double Kt_star = 0;
	long n = 0;              // flights in the air at T
	long landedBefore = 0;   // flights that landed before T
	long endedBefore = 0;    // flights whose simulation ended (--duration) before T
	double mean = 0, sd = 0; // of Kx*, valid for n > 0
};
KxStatistics kxStatisticsAt(const std::vector<SweepFlight>& fs, double T);
// {Kt_star, n, landed_before, ended_before, Kx_star_mean, Kx_star_std (null for n = 0), lin2006,
// lin2006_sigma, eq24}: the entries of sweep_summary.json's Kx_star_at_Kt_star.
Json kxStatisticsJson(const KxStatistics& s);

// The spread of the final horizontal speed across the flights (the seed's sigma_u).
struct FinalSpeedStatistics {
	long n = 0;
	double sigma_u = 0;      // sample std of the final u/U
	double mean = 0;         // mean final u/U
	double rmsVsFit = 0;     // rms of final u/U - (1 - exp(-sqrt(1.8 Kx*))) at the final Kx*
};
FinalSpeedStatistics finalSpeedStatistics(const std::vector<SweepFlight>& fs);

// Throws InputError naming the missing or mistyped key unless the summary has the values the
// sweep tools read: K, landed, flight_time, flight_mode, t_star, omega_star_mean,
// coefficients.source and, for a landed flight, impact.x and impact.vx.
void requireSweepSummaryValues(const Json& summary);

// The alpha0 [deg] of every flight_a<alpha0>_summary.json in `dir`, ascending. Throws InputError
// naming `option` and the folder if it is not a readable directory.
std::vector<double> sweepFolderAlphas(const std::string& dir, const std::string& option);

// Reads the flight of `alpha0_deg` from a sweep folder: its summary (requireSweepSummaryValues;
// K > 0, so g > 0), its trajectory, and its configuration rebuilt from the summary's inputs block
// (InputsReader over the flight option table; the keys wind, gravity, height, length, width,
// air_density and alpha0_deg must be there, and alpha0_deg must be the file name's). Throws
// InputError naming the file.
SweepFlight readSweepFlight(const std::string& dir, double alpha0_deg);

}  // namespace wb

#endif
