// windborne fluid: output helpers (atomic files, CSV tables, probe time series).
// fluid/ must not depend on demos/, so this is its own small copy of the temp + rename rule.
#ifndef WINDBORNE_FLUID_IO_H
#define WINDBORNE_FLUID_IO_H

#include "windborne/fluid/grid.h"

#include <string>
#include <vector>

namespace wb::fluid {

class Solver;

// Writes bytes to "<path>.tmp.<pid>" and renames it onto path: the file is complete or absent.
// Throws InputError naming the path when it cannot be written.
void writeFileAtomically(const std::string& path, const std::string& bytes);

// A CSV table: header names and rows of numbers, written atomically with %.17g.
void writeCsv(const std::string& path, const std::vector<std::string>& header,
	const std::vector<std::vector<double>>& rows);

// Velocity time series at fixed WORLD points (or points that move with the frame).
class ProbeSeries
{
public:
	// points_W: 3n doubles; moveWithFrame = true keeps the points fixed in the frame instead
	explicit ProbeSeries(std::vector<double> points_W, bool moveWithFrame = false);
	void record(const Solver& solver);  // appends t and (u, v, w) world air velocity per probe
	// columns: t, then u_<n>, v_<n>, w_<n>, per probe n
	void writeCsv(const std::string& path) const;
	std::size_t samples() const { return m_t.size(); }
	const std::vector<double>& times() const { return m_t; }
	const std::vector<double>& values() const { return m_values; }  // 3 * probes per sample

private:
	std::vector<double> m_points;
	bool m_moveWithFrame;
	std::vector<double> m_t, m_values;
};

}  // namespace wb::fluid

#endif
