#include "ensemble_run.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"
#include "process_clock.h"
#include "windborne/errors.h"

namespace wb {

namespace {

const char* const kRecordsMagic = "wb_ensemble records fingerprint=";

std::vector<std::string> splitCommas(const std::string& line)
{
	std::vector<std::string> f;
	std::size_t start = 0;
	while (true) {
		const std::size_t c = line.find(',', start);
		f.push_back(line.substr(start, c == std::string::npos ? std::string::npos : c - start));
		if (c == std::string::npos) break;
		start = c + 1;
	}
	return f;
}

}  // namespace

EnsembleOutcome flyEnsembleFlight(const EnsembleConfig& e, long index)
{
	const EnsembleFlight f = sampleFlight(e, index);
	const FlightResult r = runFlight(f.config);
	EnsembleOutcome o;
	o.index = index;
	o.inputs = f.values;
	o.flight_time = r.flight_time;
	o.landed = r.landed;
	o.flight_mode = r.flight_mode;
	if (r.landed) {
		o.x = r.impact.x_WP.x() + f.x0;
		o.y = r.impact.x_WP.y();
		o.z = r.impact.x_WP.z() + f.z0;
		o.distance = std::hypot(r.impact.x_WP.x(), r.impact.x_WP.z());
		o.speed = r.impact.speed;
		o.kinetic_energy = r.impact.kinetic_energy;
		o.momentum = r.impact.momentum;
	}
	return o;
}

std::string outcomeHeader(const EnsembleConfig& e)
{
	std::string h = "index";
	for (const EnsembleVariable* v : e.sampled()) h += "," + v->key;
	return h + ",flight_time,landed,x,y,z,distance,impact_speed,kinetic_energy,momentum,flight_mode";
}

std::string outcomeRow(const EnsembleOutcome& o)
{
	std::string s = std::to_string(o.index);
	for (const std::string& v : o.inputs) s += "," + v;
	s += "," + formatNumber(o.flight_time) + (o.landed ? ",1" : ",0");
	for (double v : {o.x, o.y, o.z, o.distance, o.speed, o.kinetic_energy, o.momentum})
		s += "," + (o.landed ? formatNumber(v) : std::string());
	return s + "," + o.flight_mode;
}

bool parseOutcomeRow(const std::string& line, std::size_t inputs, EnsembleOutcome& o)
{
	const std::vector<std::string> f = splitCommas(line);
	if (f.size() != inputs + 11) return false;
	EnsembleOutcome r;
	double index = 0;
	if (!readFiniteNumber(f[0], index) || index < 0 || index != std::floor(index)) return false;
	r.index = long(index);
	r.inputs.assign(f.begin() + 1, f.begin() + 1 + long(inputs));
	std::size_t k = inputs + 1;
	if (!readFiniteNumber(f[k++], r.flight_time)) return false;
	if (f[k] != "0" && f[k] != "1") return false;
	r.landed = f[k++] == "1";
	for (double* v : {&r.x, &r.y, &r.z, &r.distance, &r.speed, &r.kinetic_energy, &r.momentum}) {
		const std::string& t = f[k++];
		if (r.landed ? !readFiniteNumber(t, *v) : !t.empty()) return false;
	}
	r.flight_mode = f[k];
	if (r.flight_mode.empty()) return false;
	o = r;
	return true;
}

EnsembleRecords::EnsembleRecords(const std::string& dir, const EnsembleConfig& e, long flights, std::vector<EnsembleOutcome>& kept)
{
	const std::string path = EnsembleRecords::path(dir);
	const std::string header = kRecordsMagic + e.fingerprint();
	std::ifstream in(path, std::ios::binary);
	std::string text;
	if (in) {
		std::ostringstream ss;
		ss << in.rdbuf();
		text = ss.str();
	}
	in.close();
	// only complete lines count: cut a partial last one
	std::size_t keep = text.rfind('\n');
	keep = keep == std::string::npos ? 0 : keep + 1;
	if (keep > 0) {
		std::istringstream lines(text.substr(0, keep));
		std::string line;
		std::getline(lines, line);
		if (line != header)
			throw InputError("--out = '" + dir + "' holds flights.records of another ensemble (" + line.substr(0, 80) +
			                 "; this one: " + e.fingerprint() + "): use another --out, or remove " + path);
		const std::size_t n = e.sampled().size();
		std::vector<char> seen(std::size_t(flights), 0);
		while (std::getline(lines, line)) {
			EnsembleOutcome o;
			if (!parseOutcomeRow(line, n, o))
				throw InputError("--out = '" + dir + "': " + path + " holds a line that is not a flight row: '" + line.substr(0, 80) + "'");
			if (o.index < flights && !seen[std::size_t(o.index)]) {
				seen[std::size_t(o.index)] = 1;
				kept.push_back(o);
			}
		}
	}
	m_fd = ::open(path.c_str(), O_WRONLY | O_CREAT, 0644);
	if (m_fd < 0) throw InputError("--out = '" + dir + "': cannot write " + path + ": " + std::strerror(errno));
	if (::ftruncate(m_fd, off_t(keep)) != 0 || ::lseek(m_fd, 0, SEEK_END) < 0)
		throw InputError("--out = '" + dir + "': cannot write " + path + ": " + std::strerror(errno));
	if (keep == 0) append(header);
	sync();
}

EnsembleRecords::~EnsembleRecords()
{
	if (m_fd >= 0) {
		::fsync(m_fd);
		::close(m_fd);
	}
}

void EnsembleRecords::append(const std::string& rows)
{
	std::string buf = rows;
	if (buf.empty()) return;
	if (buf.back() != '\n') buf += '\n';
	std::size_t done = 0;
	while (done < buf.size()) {
		const ssize_t w = ::write(m_fd, buf.data() + done, buf.size() - done);
		if (w < 0) {
			if (errno == EINTR) continue;
			throw InputError(std::string("cannot append to flights.records: ") + std::strerror(errno));
		}
		done += std::size_t(w);
	}
	if (wallSeconds() - m_lastSync > 1.0) sync();
}

void EnsembleRecords::sync()
{
	::fsync(m_fd);
	m_lastSync = wallSeconds();
}

}  // namespace wb
