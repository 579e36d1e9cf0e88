// windborne fluid: checkpoint and restart (bit for bit with the same thread count).
#include "windborne/fluid/io.h"
#include "windborne/fluid/solver.h"

#include "solver_impl.h"

#include <fftw3.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

namespace wb::fluid {

namespace {

constexpr char kMagic[8] = {'W', 'B', 'F', 'L', 'C', 'K', 'P', '1'};
constexpr std::uint32_t kVersion = 1;

template <class T>
void put(std::string& s, const T& v)
{
	s.append(reinterpret_cast<const char*>(&v), sizeof(T));
}

void putString(std::string& s, const std::string& t)
{
	put<std::uint64_t>(s, t.size());
	s += t;
}

void putField(std::string& s, const Field& f)
{
	put<std::uint64_t>(s, f.size());
	s.append(reinterpret_cast<const char*>(f.data()), f.size() * sizeof(double));
}

struct Reader
{
	const std::string& b;
	std::size_t pos = 0;
	std::string path;
	void need(std::size_t n)
	{
		if (pos + n > b.size())
			throw InputError("checkpoint '" + path + "' is truncated or corrupt (needed " + std::to_string(n)
				+ " more bytes at offset " + std::to_string(pos) + ")");
	}
	template <class T>
	T get()
	{
		need(sizeof(T));
		T v;
		std::memcpy(&v, b.data() + pos, sizeof(T));
		pos += sizeof(T);
		return v;
	}
	std::string getString()
	{
		const auto n = get<std::uint64_t>();
		need(n);
		std::string s = b.substr(pos, n);
		pos += n;
		return s;
	}
	void getField(Field& f, const char* name)
	{
		const auto n = get<std::uint64_t>();
		if (n != f.size())
			throw InputError(std::string("checkpoint '") + path + "': field " + name + " has " + std::to_string(n)
				+ " values, this solver expects " + std::to_string(f.size()));
		need(n * sizeof(double));
		std::memcpy(f.data(), b.data() + pos, n * sizeof(double));
		pos += n * sizeof(double);
	}
};

void putVec(std::string& s, const Vec3& v)
{
	put(s, v.x());
	put(s, v.y());
	put(s, v.z());
}

Vec3 getVec(Reader& r)
{
	Vec3 v = Vec3::Zero();
	v.x() = r.get<double>();
	v.y() = r.get<double>();
	v.z() = r.get<double>();
	return v;
}

}  // namespace

std::string Solver::serialize(bool withWisdom) const
{
	const Grid& g = m_grid;
	std::string s(kMagic, 8);
	put(s, kVersion);
	for (int x : {g.dim, g.nx, g.ny, g.nz})
		put<std::int32_t>(s, x);
	for (double x : {g.lx, g.ly, g.lz})
		put(s, x);
	put(s, m_time);
	put<std::int64_t>(s, m_step);
	put(s, m_lastDt);
	putVec(s, m_framePos_W);
	putVec(s, m_frameConst.velocity_W);
	putVec(s, m_frameConst.acceleration_W);
	put(s, m_frameT0);
	put<std::uint8_t>(s, m_def.body_force ? 1 : 0);
	putField(s, m_u);
	putField(s, m_v);
	putField(s, m_w);
	putField(s, m_p);
	putField(s, m_nuT);
	if (m_def.body_force)
	{
		putField(s, m_fx);
		putField(s, m_fy);
		putField(s, m_fz);
	}
	putString(s, withWisdom ? Poisson::exportWisdom() : std::string());
	put<std::uint64_t>(s, m_ckptHooks.size());
	for (const auto& h : m_ckptHooks)
	{
		putString(s, h.name);
		putString(s, h.save ? h.save() : std::string());
	}
	s.append(kMagic, 8);
	return s;
}

void Solver::saveCheckpoint(const std::string& path) const
{
	writeFileAtomically(path, serialize(true));
}

std::string Solver::saveState() const
{
	return serialize(false);
}

void Solver::loadCheckpoint(const std::string& path)
{
	std::ifstream in(path, std::ios::binary);
	if (!in)
		throw InputError("checkpoint '" + path + "' cannot be opened: the file must exist and be readable");
	const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
	deserialize(bytes, "checkpoint '" + path + "'", true);
	m_impl->lastCheckpoint = path + " (loaded at step " + std::to_string(m_step) + ")";
}

void Solver::restoreState(const std::string& bytes, const std::string& what)
{
	deserialize(bytes, what, false);
}

void Solver::deserialize(const std::string& bytes, const std::string& what, bool haveWisdom)
{
	Reader r{bytes, 0, what};
	r.need(8);
	if (std::memcmp(bytes.data(), kMagic, 8) != 0)
		throw InputError(what + " is not a windborne fluid checkpoint (bad magic)");
	r.pos = 8;
	const auto version = r.get<std::uint32_t>();
	if (version != kVersion)
		throw InputError(what + " has version " + std::to_string(version) + ": this build reads version 1");
	const Grid& g = m_grid;
	const int dims[4] = {g.dim, g.nx, g.ny, g.nz};
	const char* dn[4] = {"dim", "nx", "ny", "nz"};
	for (int q = 0; q < 4; ++q)
	{
		const auto x = r.get<std::int32_t>();
		if (x != dims[q])
			throw InputError(what + ": grid." + dn[q] + " = " + std::to_string(x)
				+ " does not match this solver's " + std::to_string(dims[q]));
	}
	const double lens[3] = {g.lx, g.ly, g.lz};
	for (int q = 0; q < 3; ++q)
	{
		const double x = r.get<double>();
		if (x != lens[q])
			throw InputError(what + ": a box length differs from this solver's grid");
	}
	m_time = r.get<double>();
	m_step = r.get<std::int64_t>();
	m_lastDt = r.get<double>();
	m_framePos_W = getVec(r);
	m_frameConst.velocity_W = getVec(r);
	m_frameConst.acceleration_W = getVec(r);
	m_frameT0 = r.get<double>();
	const bool bf = r.get<std::uint8_t>() != 0;
	if (bf != m_def.body_force)
		throw InputError(what + ": body_force differs from this solver's SolverDef::body_force");
	r.getField(m_u, "u");
	r.getField(m_v, "v");
	r.getField(m_w, "w");
	r.getField(m_p, "p");
	r.getField(m_nuT, "nu_t");
	if (bf)
	{
		r.getField(m_fx, "fx");
		r.getField(m_fy, "fy");
		r.getField(m_fz, "fz");
	}
	const std::string wisdom = r.getString();
	const auto nh = r.get<std::uint64_t>();
	std::vector<std::pair<std::string, std::string>> blobs;
	for (std::uint64_t q = 0; q < nh; ++q)
	{
		std::string name = r.getString();
		std::string blob = r.getString();
		blobs.emplace_back(std::move(name), std::move(blob));
	}
	r.need(8);
	if (std::memcmp(bytes.data() + r.pos, kMagic, 8) != 0)
		throw InputError(what + " is corrupt (bad end marker)");
	for (const auto& b : blobs)
	{
		bool found = false;
		for (const auto& h : m_ckptHooks)
			if (h.name == b.first)
			{
				if (h.load)
					h.load(b.second);
				found = true;
			}
		if (!found)
			throw InputError(what + " holds state '" + b.first
				+ "' but no CheckpointHook of that name is registered: register it before loading");
	}
	for (const auto& h : m_ckptHooks)
	{
		bool found = false;
		for (const auto& b : blobs)
			found = found || b.first == h.name;
		if (!found)
			throw InputError(what + " has no state for the registered CheckpointHook '" + h.name + "'");
	}
	// re-plan the FFTs from the saved wisdom so that the same algorithms (and round-off) are used
	if (haveWisdom && !wisdom.empty())
	{
		m_impl->poisson.reset();
		fftw_forget_wisdom();
		Poisson::importWisdom(wisdom);
		const int n[3] = {g.nx, g.ny, g.nz};
		const double h[3] = {g.dx, g.dy, g.dz};
		m_impl->poisson = std::make_unique<Poisson>(g.dim, n, h, m_impl->periodic, m_impl->parallel ? m_threads : 1,
			m_def.fft_measure, m_impl->parallel);
	}
}

}  // namespace wb::fluid
