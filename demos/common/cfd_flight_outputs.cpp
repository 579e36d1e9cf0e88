// windborne demos: the outputs of a coupled flight (see cfd_flight_outputs.h).
#include "cfd_flight_outputs.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "vorticity_snapshot.h"
#include "windborne/errors.h"
#include "windborne/fluid/body_surface.h"

namespace wb {

CfdFlightOutputs::CfdFlightOutputs(std::string dir, double vtkEvery, double snapshotEvery, double airDensity)
	: m_dir(std::move(dir)), m_vtkEvery(vtkEvery), m_snapshotEvery(snapshotEvery), m_rho(airDensity)
{
}

void CfdFlightOutputs::ensureDir()
{
	if (m_haveDir) return;
	std::error_code ec;
	std::filesystem::create_directories(m_dir, ec);
	if (ec || !std::filesystem::is_directory(m_dir))
		throw InputError("--out-dir = '" + m_dir + "' cannot be created as a folder: " + ec.message());
	m_haveDir = true;
}

void CfdFlightOutputs::resume(double t)
{
	m_resumeAt = t;
}

void CfdFlightOutputs::setState(double nextVtk, double nextSnapshot, long vtkIndex, long snapshotIndex)
{
	m_nextVtk = nextVtk;
	m_nextSnapshot = nextSnapshot;
	m_vtkIndex = vtkIndex;
	m_snapshotIndex = snapshotIndex;
}

void CfdFlightOutputs::writeVtk(const cfd::CfdAeroModel& model, double t, double tWorld)
{
	ensureDir();
	if (!m_flow)
	{
		// a fresh series, or the one of the run this restart continues (entries after the restart dropped)
		const std::string flow = m_dir + "/flow.pvd", bodies = m_dir + "/bodies.pvd";
		m_flow = std::make_unique<fluid::PvdSeries>(m_resumeAt >= 0 ? fluid::PvdSeries::resume(flow, m_resumeAt) : fluid::PvdSeries(flow));
		m_bodies = std::make_unique<fluid::PvdSeries>(m_resumeAt >= 0 ? fluid::PvdSeries::resume(bodies, m_resumeAt)
		                                                               : fluid::PvdSeries(bodies));
	}
	int part = 0;
	for (const cfd::CfdBox& b : model.boxes())
	{
		const std::string stem = model.boxes().size() > 1 ? "_body" + std::to_string(b.id) : std::string();
		const std::string flowFile = fluid::numberedFileName("flow" + stem, m_vtkIndex, "vti");
		const std::string bodyFile = fluid::numberedFileName("bodies" + stem, m_vtkIndex, "vtp");
		fluid::writeVti(m_dir + "/" + flowFile, *b.solver);
		fluid::writeBodiesVtp(m_dir + "/" + bodyFile, fluid::immersedBodies(*b.ibm), fluid::surfacePlacement(*b.solver), tWorld);
		m_flow->add(t, flowFile, part);
		m_bodies->add(t, bodyFile, part);
		++part;
	}
	++m_vtkIndex;
}

void CfdFlightOutputs::writeSnapshot(const cfd::CfdAeroModel& model, double t)
{
	ensureDir();
	for (const cfd::CfdBox& b : model.boxes())
	{
		const fluid::Solver& s = *b.solver;
		const fluid::SurfacePlacement place = fluid::surfacePlacement(s);
		const fluid::RigidState& st = b.ibm->state(b.ibm_body);
		const double zMid = place.framePosition_W.z() + s.grid().origin_F.z() + 0.5 * s.grid().lz;
		VorticitySnapshotDef d;
		char title[160];
		std::snprintf(title, sizeof title, "coupled flight, body %d: spanwise vorticity at t = %.3f s after the release", b.id, t);
		d.title = title;
		d.outlines.push_back(bodyOutline(b.ibm->shape(b.ibm_body), st, place, s.grid().dim == 3 ? st.p_GB.z() + place.framePosition_W.z() : zMid));
		if (s.grid().dim == 3) d.z_W = st.p_GB.z() + place.framePosition_W.z();
		const std::string stem = model.boxes().size() > 1 ? "vorticity_body" + std::to_string(b.id) : std::string("vorticity");
		writeVorticitySnapshot(m_dir + "/" + fluid::numberedFileName(stem, m_snapshotIndex, "png"), s, d);
	}
	++m_snapshotIndex;
}

void CfdFlightOutputs::afterStep(const cfd::CfdAeroModel& model, double t, double tWorld)
{
	if (t < -1e-12) return;
	const double eps = 1e-9;
	if (m_vtkEvery > 0 && t >= m_nextVtk - eps)
	{
		writeVtk(model, t, tWorld);
		while (m_nextVtk <= t + eps) m_nextVtk += m_vtkEvery;
	}
	if (m_snapshotEvery > 0 && t >= m_nextSnapshot - eps)
	{
		writeSnapshot(model, t);
		while (m_nextSnapshot <= t + eps) m_nextSnapshot += m_snapshotEvery;
	}
}

}  // namespace wb
