// windborne fluid: atomic files, CSV tables, probe series.
#include "windborne/fluid/io.h"

#include "windborne/fluid/errors.h"
#include "windborne/fluid/solver.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>

namespace wb::fluid {

void writeFileAtomically(const std::string& path, const std::string& bytes)
{
	const std::string tmp = path + ".tmp." + std::to_string(::getpid());
	{
		std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
		if (!out)
			throw InputError("output file '" + path + "' cannot be created: the directory must exist and be writable");
		out.write(bytes.data(), std::streamsize(bytes.size()));
		out.flush();
		if (!out)
		{
			std::remove(tmp.c_str());
			throw InputError("output file '" + path + "' could not be written (disk full?)");
		}
	}
	if (std::rename(tmp.c_str(), path.c_str()) != 0)
	{
		std::remove(tmp.c_str());
		throw InputError("output file '" + path + "' could not be renamed into place");
	}
}

void writeCsv(const std::string& path, const std::vector<std::string>& header, const std::vector<std::vector<double>>& rows)
{
	std::string s;
	for (std::size_t c = 0; c < header.size(); ++c)
		s += (c ? "," : "") + header[c];
	s += "\n";
	char buf[40];
	for (const auto& r : rows)
	{
		for (std::size_t c = 0; c < r.size(); ++c)
		{
			std::snprintf(buf, sizeof buf, "%s%.17g", c ? "," : "", r[c]);
			s += buf;
		}
		s += "\n";
	}
	writeFileAtomically(path, s);
}

ProbeSeries::ProbeSeries(std::vector<double> points_W, bool moveWithFrame)
	: m_points(std::move(points_W)), m_moveWithFrame(moveWithFrame)
{
	if (m_points.size() % 3 != 0)
		throw InputError("ProbeSeries points: size " + std::to_string(m_points.size()) + " must be a multiple of 3");
}

void ProbeSeries::record(const Solver& solver)
{
	const std::size_t n = m_points.size() / 3;
	std::vector<double> pts = m_points, uvw(3 * n);
	if (m_moveWithFrame)
	{
		// points given at t = 0 relative to the frame origin at that time: keep them in the frame
		const Vec3 x0 = solver.def().frame_position_W, x = solver.framePosition_W();
		for (std::size_t q = 0; q < n; ++q)
		{
			pts[3 * q] += x.x() - x0.x();
			pts[3 * q + 1] += x.y() - x0.y();
			pts[3 * q + 2] += x.z() - x0.z();
		}
	}
	solver.sampleVelocity(pts.data(), uvw.data(), n);
	m_t.push_back(solver.time());
	m_values.insert(m_values.end(), uvw.begin(), uvw.end());
}

void ProbeSeries::writeCsv(const std::string& path) const
{
	const std::size_t n = m_points.size() / 3;
	std::vector<std::string> header{"t"};
	for (std::size_t q = 0; q < n; ++q)
	{
		header.push_back("u_" + std::to_string(q));
		header.push_back("v_" + std::to_string(q));
		header.push_back("w_" + std::to_string(q));
	}
	std::vector<std::vector<double>> rows;
	for (std::size_t s = 0; s < m_t.size(); ++s)
	{
		std::vector<double> r{m_t[s]};
		r.insert(r.end(), m_values.begin() + std::ptrdiff_t(3 * n * s), m_values.begin() + std::ptrdiff_t(3 * n * (s + 1)));
		rows.push_back(std::move(r));
	}
	fluid::writeCsv(path, header, rows);
}

}  // namespace wb::fluid
